#include "kinonav/planning/PlannerRegistry.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PluginApi.h"

#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/config.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <utility>

namespace kinonav {

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace {

template <class P>
PlannerAllocator allocatorFor() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr { return std::make_shared<P>(si); };
}

/// OMPL's control planners take a control::SpaceInformationPtr.
template <class P>
PlannerAllocator controlAllocatorFor() {
  return [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
    return std::make_shared<P>(std::dynamic_pointer_cast<oc::SpaceInformation>(si));
  };
}

/// KPIECE, PDST, SBL, ProjEST and STRIDE discretise a projection of the state space.
std::string needsProjection(const ob::SpaceInformationPtr& si) {
  const ob::StateSpacePtr& space = si->getStateSpace();
  if (!space->hasDefaultProjection())
    return "needs a state space with a default projection; state space '" + space->getName() +
           "' has none (register one with registerDefaultProjection())";
#if OMPL_VERSION_VALUE < 1006000
  // OMPL 1.5's identity projection (the default of RealVectorStateSpace with dimension <= 2) maps
  // dimension * sizeof(double) values and aborts on an Eigen assertion at the first projection.
  if (dynamic_cast<const ob::RealVectorIdentityProjectionEvaluator*>(space->getDefaultProjection().get()))
    return "cannot use the default projection of state space '" + space->getName() +
           "': OMPL 1.5's RealVectorIdentityProjectionEvaluator (the default for RealVectorStateSpace of "
           "dimension <= 2) is broken; register another one with registerDefaultProjection()";
#endif
  return "";
}

/// KinodynamicAStar: RealVectorStateSpace of dimension 2n and RealVectorControlSpace of dimension n.
std::string doubleIntegratorRequirement(const ob::SpaceInformationPtr& si) {
  try {
    doubleIntegratorDimension(dynamic_cast<const oc::SpaceInformation&>(*si));
  } catch (const std::exception& e) {
    return std::string("needs a double-integrator problem: ") + e.what();
  }
  return "";
}

std::string quoteList(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "'" : ", '") + s + "'";
  return out;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// The whole of \p s is one finite number.
bool parseNumber(const std::string& s, double& out) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return false;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(out);
}

/// The first number of an OMPL range suggestion ("8:1000", "[0.:1.:10.]", "0,1"), if any.
bool suggestedLowerBound(const std::string& range, std::string& text, double& value) {
  const std::size_t begin = range.find_first_not_of("[( ");
  if (begin == std::string::npos) return false;
  const std::size_t end = range.find_first_of(":,", begin);
  text = range.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  return parseNumber(text, value);
}

std::string describeParameters(const ob::Planner& planner) {
  std::vector<std::string> items;
  for (const auto& [name, param] : planner.params().getParams()) {
    const std::string& range = param->getRangeSuggestion();
    items.push_back(range.empty() ? name : name + " [" + range + "]");
  }
  return items.empty() ? "(none)" : join(items);
}

bool isControlSpaceInformation(const ob::SpaceInformationPtr& si) {
  return dynamic_cast<const oc::SpaceInformation*>(si.get()) != nullptr;
}

/// A loaded plugin module and what its factory returned. `library` is declared first so that it is
/// destroyed last: the std::functions in `info` run code from the module.
struct PluginModule {
  std::shared_ptr<boost::dll::shared_library> library;
  plugin::PlannerPluginInfo info;
  std::string path;
  ~PluginModule() { info = plugin::PlannerPluginInfo(); }
};

}  // namespace

const char* toString(PlannerKind kind) { return kind == PlannerKind::Control ? "control" : "geometric"; }

namespace {

// Built-in planners that upper layers add (addBuiltinRegistrar), by key, in the order added.
struct BuiltinRegistrars {
  std::mutex mutex;
  std::vector<std::pair<std::string, PlannerRegistry::BuiltinRegistrar>> list;
};

BuiltinRegistrars& builtinRegistrars() {
  static BuiltinRegistrars registrars;
  return registrars;
}

}  // namespace

PlannerRegistry& PlannerRegistry::instance() {
  static PlannerRegistry registry(true);
  return registry;
}

PlannerRegistry::PlannerRegistry(bool withBuiltins) {
  if (withBuiltins) {
    addBuiltins();
    BuiltinRegistrars& r = builtinRegistrars();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& keyed : r.list) addBuiltinEntries(keyed.second());
  }
}

void PlannerRegistry::addBuiltinRegistrar(const std::string& key, BuiltinRegistrar registrar) {
  if (!registrar) throw InputError("PlannerRegistry: builtin registrar '" + key + "' has no function");
  {
    BuiltinRegistrars& r = builtinRegistrars();
    std::lock_guard<std::mutex> lock(r.mutex);
    for (const auto& keyed : r.list)
      if (keyed.first == key) return;
    r.list.emplace_back(key, registrar);
  }
  // The process-wide registry may exist already (a registry made later gets them in its constructor).
  instance().addBuiltinEntries(registrar());
}

void PlannerRegistry::addBuiltinEntries(std::vector<PlannerEntry> entries) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (PlannerEntry& e : entries) {
    e.origin = "built-in";
    // A plugin loaded earlier under the same name stays active, as it shadows a built-in.
    if (entries_.count(e.name) == 0) entries_[e.name] = std::move(e);
  }
}

PlannerRegistry::~PlannerRegistry() = default;

void PlannerRegistry::addBuiltins() {
  const auto add = [this](const std::string& name, PlannerKind kind, const std::string& description,
                          PlannerAllocator allocate, PlannerRequirement requirement = nullptr) {
    PlannerEntry e;
    e.name = name;
    e.kind = kind;
    e.description = description;
    e.allocate = std::move(allocate);
    e.requirement = std::move(requirement);
    e.origin = "built-in";
    entries_[name] = std::move(e);
  };
  using K = PlannerKind;

  add("grid_astar", K::Geometric,
      "kinonav: 8-connected grid A* (octile heuristic, no corner cutting, optional costmap weighting) on SE(2) or R^2",
      allocatorFor<GridAStar>(), [](const ob::SpaceInformationPtr& si) {
        std::string why;
        return GridAStar::supports(si, &why) ? std::string() : why;
      });

  add("kinodynamic_astar", K::Control,
      "kinonav: Kinodynamic A* over a double integrator (paper section III): constant-acceleration "
      "primitives, OBVP heuristic (eq. 9-11), soft collision cost (eq. 13-19)",
      controlAllocatorFor<KinodynamicAStar>(), doubleIntegratorRequirement);

  // OMPL control planners (the unprefixed names).
  add("sst", K::Control, "OMPL control::SST: stable sparse RRT, asymptotically near-optimal",
      controlAllocatorFor<oc::SST>());
  add("rrt", K::Control, "OMPL control::RRT: kinodynamic RRT with random controls", controlAllocatorFor<oc::RRT>());
  add("kpiece", K::Control, "OMPL control::KPIECE1: projection-based cell exploration",
      controlAllocatorFor<oc::KPIECE1>(), needsProjection);
  add("pdst", K::Control, "OMPL control::PDST: path-directed subdivision tree", controlAllocatorFor<oc::PDST>(),
      needsProjection);
  add("est", K::Control, "OMPL control::EST: expansive space trees with controls", controlAllocatorFor<oc::EST>());

  // OMPL geometric planners.
  add("rrtstar", K::Geometric, "OMPL RRT*: asymptotically optimal RRT", allocatorFor<og::RRTstar>());
  add("informed_rrtstar", K::Geometric, "OMPL Informed RRT*: RRT* sampling the informed set",
      allocatorFor<og::InformedRRTstar>());
  add("sorrtstar", K::Geometric, "OMPL SORRT*: sorted informed RRT*", allocatorFor<og::SORRTstar>());
  add("rrtsharp", K::Geometric, "OMPL RRT#: asymptotically optimal RRT with replanning", allocatorFor<og::RRTsharp>());
  add("rrtxstatic", K::Geometric, "OMPL RRTX (static): asymptotically optimal RRT with rewiring cascades",
      allocatorFor<og::RRTXstatic>());
  add("rrtconnect", K::Geometric, "OMPL RRT-Connect: bidirectional RRT", allocatorFor<og::RRTConnect>());
  add("geometric_rrt", K::Geometric, "OMPL geometric RRT", allocatorFor<og::RRT>());
  add("lazyrrt", K::Geometric, "OMPL Lazy RRT: RRT checking edges only on candidate paths", allocatorFor<og::LazyRRT>());
  add("trrt", K::Geometric, "OMPL T-RRT: transition-based RRT over a cost map", allocatorFor<og::TRRT>());
  add("bitrrt", K::Geometric, "OMPL BiT-RRT: bidirectional T-RRT", allocatorFor<og::BiTRRT>());
  add("lbtrrt", K::Geometric, "OMPL LBT-RRT: lower-bound tree RRT, asymptotically near-optimal",
      allocatorFor<og::LBTRRT>());
  add("prm", K::Geometric, "OMPL PRM: probabilistic roadmap", allocatorFor<og::PRM>());
  add("prmstar", K::Geometric, "OMPL PRM*: asymptotically optimal PRM", allocatorFor<og::PRMstar>());
  add("lazyprm", K::Geometric, "OMPL Lazy PRM: roadmap with lazy collision checks", allocatorFor<og::LazyPRM>());
  add("lazyprmstar", K::Geometric, "OMPL Lazy PRM*: asymptotically optimal lazy PRM", allocatorFor<og::LazyPRMstar>());
  add("spars", K::Geometric, "OMPL SPARS: sparse roadmap spanner", allocatorFor<og::SPARS>());
  add("spars2", K::Geometric, "OMPL SPARS2: sparse roadmap spanner without a dense graph", allocatorFor<og::SPARStwo>());
  add("fmt", K::Geometric, "OMPL FMT*: fast marching tree", allocatorFor<og::FMT>());
  add("bfmt", K::Geometric, "OMPL BFMT*: bidirectional fast marching tree", allocatorFor<og::BFMT>());
  add("bitstar", K::Geometric, "OMPL BIT*: batch informed trees", allocatorFor<og::BITstar>());
  add("abitstar", K::Geometric, "OMPL ABIT*: advanced batch informed trees", allocatorFor<og::ABITstar>());
  add("aitstar", K::Geometric, "OMPL AIT*: adaptively informed trees", allocatorFor<og::AITstar>());
  add("geometric_est", K::Geometric, "OMPL geometric EST: expansive space trees", allocatorFor<og::EST>());
  add("biest", K::Geometric, "OMPL BiEST: bidirectional EST", allocatorFor<og::BiEST>());
  add("projest", K::Geometric, "OMPL ProjEST: EST over a projection", allocatorFor<og::ProjEST>(), needsProjection);
  add("sbl", K::Geometric, "OMPL SBL: single-query bidirectional lazy planner", allocatorFor<og::SBL>(),
      needsProjection);
  add("geometric_kpiece", K::Geometric, "OMPL geometric KPIECE1", allocatorFor<og::KPIECE1>(), needsProjection);
  add("bkpiece", K::Geometric, "OMPL BKPIECE1: bidirectional KPIECE", allocatorFor<og::BKPIECE1>(), needsProjection);
  add("lbkpiece", K::Geometric, "OMPL LBKPIECE1: lazy bidirectional KPIECE", allocatorFor<og::LBKPIECE1>(),
      needsProjection);
  add("geometric_pdst", K::Geometric, "OMPL geometric PDST", allocatorFor<og::PDST>(), needsProjection);
  add("stride", K::Geometric, "OMPL STRIDE: EST guided by a geometric near-neighbour tree", allocatorFor<og::STRIDE>(),
      needsProjection);
  add("geometric_sst", K::Geometric, "OMPL geometric SST: stable sparse RRT", allocatorFor<og::SST>());
}

std::vector<std::string> PlannerRegistry::names() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& kv : entries_) out.push_back(kv.first);
  return out;
}

bool PlannerRegistry::has(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return entries_.count(name) > 0;
}

PlannerEntry PlannerRegistry::entry(const std::string& name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::vector<std::string> known;
    for (const auto& kv : entries_) known.push_back(kv.first);
    throw InputError("planner registry", "planner",
                     "unknown planner '" + name + "'; known planners: " + (known.empty() ? "(none)" : join(known)));
  }
  return it->second;
}

void PlannerRegistry::add(PlannerEntry entry, bool replace) {
  if (entry.name.empty()) throw InputError("planner registry", "name", "a planner needs a name");
  if (!entry.allocate) throw InputError("planner registry", entry.name, "a planner needs an allocator");
  if (entry.origin.empty() || entry.origin == "built-in") entry.origin = "user";
  std::lock_guard<std::mutex> lock(mutex_);
  if (!replace && entries_.count(entry.name))
    throw InputError("planner registry", entry.name,
                     "a planner of this name is already registered (" + entries_.at(entry.name).origin + ")");
  entries_[entry.name] = std::move(entry);
}

ob::PlannerPtr PlannerRegistry::allocate(const std::string& name, const ob::SpaceInformationPtr& si,
                                         const std::map<std::string, std::string>& params) const {
  const PlannerEntry e = entry(name);
  const std::string source = "planner '" + name + "'";
  if (!si) throw InputError(source, "", "no SpaceInformation given");
  const bool control = isControlSpaceInformation(si);
  if (e.kind == PlannerKind::Control && !control)
    throw InputError(source, "",
                     "is a control planner and needs an ompl::control::SpaceInformation (state propagator and "
                     "control space); got a geometric ompl::base::SpaceInformation");
  if (e.kind == PlannerKind::Geometric && control)
    throw InputError(source, "",
                     "is a geometric planner but got an ompl::control::SpaceInformation; use a control planner "
                     "(sst, rrt, kpiece, pdst, est, kinodynamic_astar) or a geometric SpaceInformation");
  if (e.requirement) {
    const std::string why = e.requirement(si);
    if (!why.empty()) throw InputError(source, "", why);
  }
  ob::PlannerPtr planner = e.allocate(si);
  if (!planner) throw InputError(source, "", "its allocator returned no planner");
  applyParameters(*planner, params, name);
  return planner;
}

void PlannerRegistry::applyParameters(ob::Planner& planner, const std::map<std::string, std::string>& params,
                                      const std::string& plannerName) {
  const std::string source = "planner '" + plannerName + "'";
  // Keys are applied in order and each is looked up when its turn comes, so that a parameter may
  // declare others (TebRefinePlanner's "inner" declares "inner.NAME", which sorts after it).
  std::vector<std::string> unknown;
  for (const auto& [key, raw] : params) {
    if (!planner.params().hasParam(key)) {
      unknown.push_back(key);
      continue;
    }
    const std::string value = trim(raw);
    const std::string range = planner.params().getParam(key)->getRangeSuggestion();
    const std::string hint = range.empty() ? "" : " (suggested range " + range + ")";
    const std::string bad = "bad value '" + raw + "'";
    // A negative number for a parameter whose suggested range starts at >= 0 is refused before
    // OMPL sees it: OMPL wraps "-1" to 4294967295 for an unsigned and may act on it at once (PRM's
    // max_nearest_neighbors reserves 4294967295 neighbours, 32 GB, in the setter).
    double asNumber = 0.0, lowest = 0.0;
    std::string lowestText;
    if (parseNumber(value, asNumber) && asNumber < 0.0 && suggestedLowerBound(range, lowestText, lowest) && lowest >= 0.0)
      throw InputError(source, key, bad + ": must be >= " + lowestText + hint);
    bool ok = false;
    try {
      ok = planner.params().setParam(key, value);
    } catch (const std::exception& e) {
      throw InputError(source, key, bad + ": " + e.what() + hint);
    }
    if (!ok) throw InputError(source, key, bad + hint);

    // OMPL converts leniently ("3.7" -> 3 for an int, "abc" -> true for a bool, "-1" -> 4294967295 for
    // an unsigned): read the value back and insist that it is the one given.
    std::string now;
    if (!planner.params().getParam(key, now) || now.empty()) continue;  // write-only parameter
    double given = 0.0, stored = 0.0;
    const bool storedNumeric = parseNumber(now, stored);
    if (value == "true" || value == "false") {
      if (now != (value == "true" ? "1" : "0"))
        throw InputError(source, key, bad + ": this parameter is not a boolean" + hint);
    } else if (parseNumber(value, given)) {
      if (!storedNumeric || std::abs(stored - given) > 1e-9 * std::max(1.0, std::abs(given)))
        throw InputError(source, key,
                         bad + ": the planner stores it as '" + now + "'" +
                             (storedNumeric ? " (the parameter takes integers, booleans 0/1 or non-negative values)"
                                            : "") +
                             hint);
    } else if (storedNumeric) {
      throw InputError(source, key, bad + ": a number is expected" + hint);
    }
  }
  if (!unknown.empty())
    throw InputError(source, unknown.size() == 1 ? unknown.front() : join(unknown),
                     std::string(unknown.size() == 1 ? "unknown parameter " : "unknown parameters ") +
                         quoteList(unknown) + "; valid parameters: " + describeParameters(planner));
}

std::vector<std::string> PlannerRegistry::pluginSearchPath() const {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("KINONAV_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string dir;
    while (std::getline(ss, dir, ':'))
      if (!dir.empty()) dirs.push_back(dir);
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    dirs.insert(dirs.end(), extraPluginDirs_.begin(), extraPluginDirs_.end());
  }
  boost::dll::fs::error_code ec;
  const auto program = boost::dll::program_location(ec);
  if (!ec) dirs.push_back((program.parent_path() / ".." / "lib" / "kinonav" / "plugins").lexically_normal().string());
#ifdef KINONAV_INSTALL_PLUGIN_DIR
  dirs.push_back(KINONAV_INSTALL_PLUGIN_DIR);
#endif
  return dirs;
}

void PlannerRegistry::addPluginDirectory(const std::string& dir) {
  std::lock_guard<std::mutex> lock(mutex_);
  extraPluginDirs_.push_back(dir);
}

std::string PlannerRegistry::resolvePluginPath(const std::string& pathOrName) const {
  namespace fs = std::filesystem;
  if (pathOrName.empty()) throw InputError("planner plugin", "", "empty plugin name");
  if (pathOrName.find('/') != std::string::npos) {
    if (!isRegularFile(pathOrName))
      throw InputError(pathOrName, "", "planner plugin module not found (no such file)");
    return fs::canonical(pathOrName).string();
  }
  const std::vector<std::string> dirs = pluginSearchPath();
  for (const auto& dir : dirs)
    for (const std::string& file : {pathOrName, "kinonav_" + pathOrName + ".so", pathOrName + ".so"}) {
      const fs::path candidate = fs::path(dir) / file;
      std::error_code ec;
      if (fs::is_regular_file(candidate, ec)) return fs::canonical(candidate).string();
    }
  throw InputError("planner plugin '" + pathOrName + "'", "",
                   "module not found; searched " + (dirs.empty() ? std::string("no directories") : join(dirs)) +
                       " for '" + pathOrName + "', 'kinonav_" + pathOrName + ".so' and '" + pathOrName +
                       ".so' (set KINONAV_PLUGIN_PATH or give a path)");
}

std::string PlannerRegistry::loadPlugin(const std::string& pathOrName) {
  const std::string path = resolvePluginPath(pathOrName);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& kv : entries_)
      if (kv.second.origin == path) return kv.first;  // already loaded
  }

  auto module = std::make_shared<PluginModule>();
  module->path = path;
  module->library = std::make_shared<boost::dll::shared_library>();
  try {
    module->library->load(path);
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("cannot load planner plugin module: ") + e.what());
  }
  boost::dll::shared_library& lib = *module->library;
  if (!lib.has(plugin::kAbiVersionSymbol))
    throw InputError(path, "",
                     std::string("not a kinonav planner plugin: it exports no '") + plugin::kAbiVersionSymbol +
                         "' (build it with KINONAV_PLANNER_PLUGIN from kinonav/planning/PluginApi.h)");
  const int abi = lib.get_alias<plugin::AbiVersionFunction>(plugin::kAbiVersionSymbol)();
  if (abi != plugin::kAbiVersion)
    throw InputError(path, "",
                     "planner plugin built for kinonav plugin ABI version " + std::to_string(abi) +
                         ", this kinonav uses version " + std::to_string(plugin::kAbiVersion) +
                         "; rebuild the plugin against this kinonav");
  if (!lib.has(plugin::kFactorySymbol))
    throw InputError(path, "",
                     std::string("planner plugin exports no factory '") + plugin::kFactorySymbol +
                         "' (declare it with KINONAV_PLANNER_PLUGIN)");
  try {
    module->info = lib.get_alias<plugin::FactoryFunction>(plugin::kFactorySymbol)();
  } catch (const std::exception& e) {
    throw InputError(path, "", std::string("the plugin's factory failed: ") + e.what());
  }
  const plugin::PlannerPluginInfo& info = module->info;
  const bool goodName = !info.name.empty() && std::all_of(info.name.begin(), info.name.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_';
  });
  if (!goodName)
    throw InputError(path, "name", "plugin planner name '" + info.name + "' must be lower case letters, digits and '_'");
  if (!info.allocate) throw InputError(path, "allocate", "plugin '" + info.name + "' gives no allocator");

  PlannerEntry e;
  e.name = info.name;
  e.kind = info.kind;
  e.description = info.description;
  e.version = info.version;
  e.origin = path;
  // The planner keeps the module loaded: its deleter holds the module and first destroys the planner
  // (whose code lives in the module), then lets the module go.
  e.allocate = [module](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr {
    ob::PlannerPtr inner = module->info.allocate(si);
    if (!inner) return nullptr;
    ob::Planner* raw = inner.get();
    return ob::PlannerPtr(raw, [inner, module](ob::Planner*) mutable { inner.reset(); });
  };
  if (info.requirement)
    e.requirement = [module](const ob::SpaceInformationPtr& si) { return module->info.requirement(si); };

  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = entries_.find(e.name);
  if (it != entries_.end() && it->second.origin != "built-in")
    throw InputError(path, "name",
                     "planner '" + e.name + "' is already registered from " + it->second.origin);
  const std::string name = e.name;
  entries_[name] = std::move(e);
  return name;
}

}  // namespace kinonav
