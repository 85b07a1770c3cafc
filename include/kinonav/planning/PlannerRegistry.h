#pragma once
/// \file
/// Planners by name: kinonav's own, OMPL's, and planner plugins loaded with Boost.DLL.

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace kinonav {

/// Which SpaceInformation a planner needs: a plain `ompl::base::SpaceInformation` (geometric) or an
/// `ompl::control::SpaceInformation` (control, with a propagator and a control space).
enum class PlannerKind { Geometric, Control };
/// "geometric" or "control".
const char* toString(PlannerKind kind);

/// Makes a planner for a SpaceInformation.
using PlannerAllocator = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr&)>;
/// Checks a SpaceInformation beyond its kind: "" when the planner can work on it, else the reason.
using PlannerRequirement = std::function<std::string(const ompl::base::SpaceInformationPtr&)>;

/// One registered planner.
struct PlannerEntry {
  std::string name;
  PlannerKind kind = PlannerKind::Geometric;
  std::string description;
  PlannerAllocator allocate;
  PlannerRequirement requirement;  ///< optional
  std::string origin = "built-in";  ///< "built-in", "user", or the plugin module's path
  std::string version;              ///< plugin version ("" for built-ins)
};

/// Registry of planners by name, in the style of MoveIt's planner-id → allocator map.
///
/// Built in (`instance()`): kinonav's `kinodynamic_astar` (control) and `grid_astar` (geometric); OMPL's control planners
/// `sst`, `rrt`, `kpiece`, `pdst`, `est`; OMPL's geometric planners `rrtstar`, `prmstar`, `bitstar`,
/// `rrtconnect`, `lazyprmstar`, `informed_rrtstar`, `fmt`, `prm`, `lazyprm`, `bfmt`, `abitstar`,
/// `aitstar`, `sorrtstar`, `rrtsharp`, `rrtxstatic`, `lbtrrt`, `trrt`, `bitrrt`, `lazyrrt`, `biest`,
/// `projest`, `sbl`, `bkpiece`, `lbkpiece`, `stride`, `spars`, `spars2`.
/// Names are unambiguous: `rrt`, `kpiece`, `est`, `sst` and `pdst` are the **control** planners; their
/// geometric namesakes are `geometric_rrt`, `geometric_kpiece`, `geometric_est`, `geometric_sst` and
/// `geometric_pdst`. Layers above planning add built-ins with addBuiltinRegistrar(): the pipeline layer's
/// `teb_refine` and `geometric_teb_refine` (kinonav::registerPipelinePlanners()).
///
/// Plugins: loadPlugin() opens a module built with `KINONAV_PLANNER_PLUGIN` (see PluginApi.h) and
/// registers its planner. A plugin planner shadows a built-in of the same name (entry().origin tells
/// which one is active); two different modules with the same planner name are an error. A module
/// stays loaded while the registry entry or any planner allocated from it lives. Objects a plugin's
/// code creates and hands out (solution paths, planner data) must not outlive both; with instance()
/// the registry lives until the process exits.
///
/// Thread-safe.
class PlannerRegistry {
public:
  /// The process-wide registry with the built-in planners.
  static PlannerRegistry& instance();
  /// A separate registry, with or without the built-ins (for tests and embedding).
  explicit PlannerRegistry(bool withBuiltins = true);

  /// Makes the entries of built-in planners that a layer above planning provides.
  using BuiltinRegistrar = std::function<std::vector<PlannerEntry>()>;
  /// Adds \p registrar's planners to the built-ins (origin "built-in"): to instance() now (created if
  /// needed; a name a plugin already took keeps the plugin) and to every registry constructed with
  /// built-ins from now on. A \p key already added is a no-op, so layers may call this from every
  /// entry point (e.g. kinonav::registerPipelinePlanners()).
  static void addBuiltinRegistrar(const std::string& key, BuiltinRegistrar registrar);
  ~PlannerRegistry();
  PlannerRegistry(const PlannerRegistry&) = delete;
  PlannerRegistry& operator=(const PlannerRegistry&) = delete;

  /// Registered names, sorted.
  std::vector<std::string> names() const;
  bool has(const std::string& name) const;
  /// A copy of the entry; InputError naming the planner (and listing the known ones) when unknown.
  PlannerEntry entry(const std::string& name) const;
  /// Registers \p entry (origin "user" unless set). Throws InputError when the name is empty, taken,
  /// or the allocator is missing; \p replace allows replacing an existing entry.
  void add(PlannerEntry entry, bool replace = false);

  /// Allocates planner \p name for \p si and applies \p params through the planner's ParamSet.
  /// InputError (message names the planner, parameter and value) when: the name is unknown; the
  /// SpaceInformation has the wrong kind (a control planner needs an ompl::control::SpaceInformation,
  /// a geometric one refuses it) or fails the planner's requirement; a parameter is unknown (all unknown
  /// keys are named, with the planner's valid parameters); a value is rejected (setParam() returns
  /// false or throws) or is not a whole number where the parameter is numeric.
  ompl::base::PlannerPtr allocate(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                  const std::map<std::string, std::string>& params = {}) const;

  /// Applies \p params to \p planner as allocate() does; \p plannerName is used in messages.
  static void applyParameters(ompl::base::Planner& planner, const std::map<std::string, std::string>& params,
                              const std::string& plannerName);

  /// Loads a planner plugin module and registers its planner; returns the planner's name.
  /// \p pathOrName is a path (it contains '/') or a bare name searched in pluginSearchPath() as
  /// `<dir>/<name>`, `<dir>/kinonav_<name>.so`, `<dir>/<name>.so`. Loading the same module twice is a
  /// no-op. InputError (never a crash) when the module is missing or cannot be loaded, exports no
  /// kinonav ABI version or no factory, has another ABI version, or its factory fails.
  std::string loadPlugin(const std::string& pathOrName);

  /// Directories searched for bare plugin names, in order: KINONAV_PLUGIN_PATH (colon-separated),
  /// addPluginDirectory() directories, `<directory of the running program>/../lib/kinonav/plugins`,
  /// and the install plugin directory `<prefix>/lib/kinonav/plugins`.
  std::vector<std::string> pluginSearchPath() const;
  void addPluginDirectory(const std::string& dir);

private:
  void addBuiltins();
  void addBuiltinEntries(std::vector<PlannerEntry> entries);
  std::string resolvePluginPath(const std::string& pathOrName) const;

  mutable std::mutex mutex_;
  std::map<std::string, PlannerEntry> entries_;
  std::vector<std::string> extraPluginDirs_;
};

}  // namespace kinonav
