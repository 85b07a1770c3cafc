// A test module built for another plugin ABI: the host must refuse it before calling its factory.
#include "kinonav/planning/PluginApi.h"

#include <cstdlib>

namespace {
int otherAbiVersion() { return kinonav::plugin::kAbiVersion + 41; }
kinonav::plugin::PlannerPluginInfo neverCalled() { std::abort(); }
}  // namespace

BOOST_DLL_ALIAS(otherAbiVersion, kinonav_plugin_abi_version)
BOOST_DLL_ALIAS(neverCalled, kinonav_planner_plugin)
