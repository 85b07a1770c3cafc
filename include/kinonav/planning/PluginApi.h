#pragma once
/// \file
/// The interface of a kinonav planner plugin module (Boost.DLL).
///
/// A module exports two symbols through `KINONAV_PLANNER_PLUGIN(factory)`:
/// - `kinonav_plugin_abi_version`: `int()` returning kinonav::plugin::kAbiVersion of the kinonav it
///   was built against. The host reads it first (a plain int survives any layout change) and refuses
///   the module when it differs from its own.
/// - `kinonav_planner_plugin`: `PlannerPluginInfo()`, the planner's name, version, description,
///   parameters and allocator.
///
/// Example (one source file in `ompl_plugins/<name>/`):
/// \code
///   kinonav::plugin::PlannerPluginInfo myPlugin() {
///     kinonav::plugin::PlannerPluginInfo info;
///     info.name = "my_planner";
///     info.version = "1.0";
///     info.kind = kinonav::PlannerKind::Geometric;
///     info.description = "...";
///     info.parameters = {{"range", "maximum step [m]", "0.:1.:10."}};
///     info.allocate = [](const ompl::base::SpaceInformationPtr& si) { return std::make_shared<MyPlanner>(si); };
///     return info;
///   }
///   KINONAV_PLANNER_PLUGIN(myPlugin)
/// \endcode

#include "kinonav/planning/PlannerRegistry.h"

#include <boost/dll/alias.hpp>

#include <string>
#include <vector>

namespace kinonav::plugin {

/// Bumped whenever PlannerPluginInfo, PlannerKind, the allocator signatures or the OMPL major version
/// change.
constexpr int kAbiVersion = 1;

/// Exported symbol names.
constexpr const char* kAbiVersionSymbol = "kinonav_plugin_abi_version";
constexpr const char* kFactorySymbol = "kinonav_planner_plugin";

/// One of the planner's ParamSet parameters, for listings.
struct ParameterInfo {
  std::string name;
  std::string description;
  std::string range;  ///< OMPL range suggestion, e.g. "0.:1.:100."
};

/// What a plugin's factory returns.
struct PlannerPluginInfo {
  std::string name;     ///< registry name: lower case letters, digits and '_'
  std::string version;  ///< the plugin's own version
  std::string description;
  PlannerKind kind = PlannerKind::Geometric;
  std::vector<ParameterInfo> parameters;
  PlannerAllocator allocate;       ///< required
  PlannerRequirement requirement;  ///< optional check of the SpaceInformation
};

using AbiVersionFunction = int();
using FactoryFunction = PlannerPluginInfo();

}  // namespace kinonav::plugin

/// Exports \p factory (a function `kinonav::plugin::PlannerPluginInfo()`) and the ABI version from a
/// plugin module. Use once per module, at global namespace scope.
#define KINONAV_PLANNER_PLUGIN(factory)                                                       \
  namespace kinonav_plugin_detail {                                                          \
  inline int abiVersion() { return ::kinonav::plugin::kAbiVersion; }                         \
  }                                                                                          \
  BOOST_DLL_ALIAS(kinonav_plugin_detail::abiVersion, kinonav_plugin_abi_version)            \
  BOOST_DLL_ALIAS(factory, kinonav_planner_plugin)
