// A broken test module: it exports the kinonav ABI version but no planner factory.
#include "kinonav/planning/PluginApi.h"

namespace {
int abiVersion() { return kinonav::plugin::kAbiVersion; }
}  // namespace

BOOST_DLL_ALIAS(abiVersion, kinonav_plugin_abi_version)
