// Kinodynamic A*: the hot pieces (OBVP heuristic, one expansion's primitives) and planning time on
// real maps over seeded random start/goal pairs (median, 95th percentile, success rate).
//   ./build/bench_micro --benchmark_filter=Obvp
//   ./build/bench_micro --benchmark_filter=KinodynamicAStarExpansion
//   ./build/bench_micro --benchmark_filter=KinodynamicAStarMaps
//   ./build/bench_micro --benchmark_filter=KinodynamicAStarOmniMaps   (the omni planning model)
// The map runs use makeControlSetup (jueying_mini, default costmap) exactly as `kinonav plan` does;
// KA_PARAMS="key=value,..." sets further planner parameters (e.g. KA_PARAMS=tau=0.6,shot_distance=5);
// KA_VERBOSE=1 prints one line per query (start, goal, status, CPU time, expansions, termination);
// KA_FIRST_ONLY=1 stops an anytime search at its first solution; KA_CPU_LIMIT=1 makes the 1 s limit
// CPU time.
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/TrajectoryMetrics.h"
#include "kinonav/trajectory/HeadingMetrics.h"
#include "kinonav/common/ThreadCpuClock.h"

#include "Quantile.h"

#include <benchmark/benchmark.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>


#include <algorithm>
#include <limits>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <vector>

namespace {

using kinonav::bench::quantile;

/// CPU time of this thread [ms]: on a shared machine wall time also counts other processes.
double threadCpuMs() { return 1e3 * kinonav::threadCpuSeconds(); }

// ---- OBVP (the heuristic of every generated node) ----

void BM_Obvp(benchmark::State& state) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> pos(0.0, 30.0), vel(-0.75, 0.75);
  std::vector<double> cases(4000 * 8);
  for (double& x : cases) x = 0.0;
  for (std::size_t k = 0; k < cases.size(); k += 8) {
    cases[k] = pos(rng), cases[k + 1] = pos(rng), cases[k + 2] = vel(rng), cases[k + 3] = vel(rng);
    cases[k + 4] = pos(rng), cases[k + 5] = pos(rng);
  }
  const bool withMinDuration = state.range(0) != 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const double* c = &cases[k];
    const double dx = c[4] - c[0], dy = c[5] - c[1];
    const double tMin = withMinDuration ? std::sqrt(dx * dx + dy * dy) / 0.75 : 0.0;
    benchmark::DoNotOptimize(kinonav::obvp(c, c + 2, c + 4, c + 6, 2, 1.0, tMin));
    k = (k + 8) % cases.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Obvp)->Arg(0)->Arg(1)->ArgName("min_duration");

// ---- Map fixtures ----

struct MapFixture {
  std::string name;
  std::shared_ptr<kinonav::Costmap> costmap;
  kinonav::RobotModel robot;
  std::vector<std::array<double, 4>> pairs;  // sx, sy, gx, gy
};

/// Cells reachable from (cx, cy) by 4-connected moves through cells the validity checker accepts.
std::vector<int> floodFill(const kinonav::Costmap& c, int cx, int cy) {
  const int w = c.grid().width(), h = c.grid().height();
  std::vector<int> label(static_cast<std::size_t>(w) * h, 0);
  std::queue<std::pair<int, int>> q;
  q.push({cx, cy});
  label[static_cast<std::size_t>(cy) * w + cx] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      auto& l = label[static_cast<std::size_t>(ny) * w + nx];
      if (l || c.cellCost(nx, ny) >= kinonav::costs::kInscribed) continue;
      l = 1;
      q.push({nx, ny});
    }
  }
  return label;
}

/// >= 50 seeded pairs about 30 m apart (straight line; [lo, hi]) that a grid flood fill connects.
std::vector<std::array<double, 4>> makePairs(const kinonav::Costmap& c, double lo, double hi, unsigned seed, int count) {
  const auto& g = c.grid();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> X(0, g.width() - 1), Y(0, g.height() - 1);
  std::vector<std::array<double, 4>> out;
  for (int attempt = 0; attempt < 200000 && static_cast<int>(out.size()) < count; ++attempt) {
    const int sx = X(rng), sy = Y(rng);
    if (c.cellCost(sx, sy) >= kinonav::costs::kInscribed) continue;
    const auto reach = floodFill(c, sx, sy);
    for (int tries = 0; tries < 2000; ++tries) {
      const int gx = X(rng), gy = Y(rng);
      const double d = std::hypot(gx - sx, gy - sy) * g.resolution();
      if (d < lo || d > hi || !reach[static_cast<std::size_t>(gy) * g.width() + gx]) continue;
      const auto s = g.cellCenter(sx, sy), e = g.cellCenter(gx, gy);
      out.push_back({s.x(), s.y(), e.x(), e.y()});
      break;
    }
  }
  return out;
}

const MapFixture* mapFixture(int index) {
  static std::vector<std::unique_ptr<MapFixture>> fixtures(3);
  struct Spec {
    const char* name;
    double lo, hi;
  };
  // depot is 30 m x 15 m: its pairs are 20-30 m apart.
  static const Spec specs[3] = {{"willow-full-0.05", 25.0, 35.0}, {"warehouse", 25.0, 35.0}, {"depot", 20.0, 30.0}};
  auto& f = fixtures[index];
  if (!f) {
    const std::string path = std::string(KINONAV_SHARED_MAPS_DIR) + "/ros/" + specs[index].name + ".yaml";
    if (!std::filesystem::exists(path)) return nullptr;
    f = std::make_unique<MapFixture>();
    f->name = specs[index].name;
    f->robot = kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/jueying_mini.yaml");
    f->costmap = std::make_shared<kinonav::Costmap>(kinonav::loadMap(path), f->robot, kinonav::CostmapParams{});
    f->pairs = makePairs(*f->costmap, specs[index].lo, specs[index].hi, 2024u + index, 50);
  }
  return f.get();
}

/// Extra planner parameters for experiments: KA_PARAMS="key=value,key=value". false (and the
/// benchmark skipped with an error naming the entry) for one the planner does not take.
bool applyExtraParams(kinonav::KinodynamicAStar& planner, benchmark::State& state, const char* variable = "KA_PARAMS") {
  const char* extra = std::getenv(variable);
  if (extra == nullptr) return true;
  const std::string list = extra;
  for (std::size_t pos = 0; pos < list.size();) {
    const std::size_t end = std::min(list.find(',', pos), list.size());
    const std::string kv = list.substr(pos, end - pos);
    const std::size_t eq = kv.find('=');
    if (eq == std::string::npos || !planner.params().setParam(kv.substr(0, eq), kv.substr(eq + 1))) {
      state.SkipWithError(("bad " + std::string(variable) + " entry '" + kv + "'").c_str());
      return false;
    }
    pos = end + 1;
  }
  return true;
}

// ---- Planning time on real maps: each benchmark iteration plans all pairs. ----

/// Plans every pair of a map with the given planning model; omni queries get seeded random start
/// and goal yaws (the isotropic model plans position only).
void planMaps(benchmark::State& state, kinonav::PlanningModel model) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const MapFixture* f = mapFixture(static_cast<int>(state.range(0)));
  if (f == nullptr) {
    state.SkipWithError("../shared/maps not found");
    return;
  }
  const double lambda = state.range(1) / 10.0;
  const double timeLimit = 1.0;
  kinonav::ControlSetupParams params;
  params.model = model;
  const kinonav::ControlSetup setup = kinonav::makeControlSetup(f->costmap, f->robot, params);
  auto planner = std::make_shared<kinonav::KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setLambdaHeuristic(lambda);
  if (!applyExtraParams(*planner, state)) return;
  setup.simple->setPlanner(planner);
  std::vector<double> times, cpuTimes, firstCpuTimes, expansions, durations, costs, turnPerMetre, reversalsPer10m;
  const bool verbose = std::getenv("KA_VERBOSE") != nullptr;
  // KA_FIRST_ONLY=1: an anytime search stops at its first solution (its time to a first solution).
  const bool firstOnly = std::getenv("KA_FIRST_ONLY") != nullptr;
  // KA_CPU_LIMIT=1: the 1 s limit is this thread's CPU time, not wall time (a loaded machine).
  const bool cpuLimit = std::getenv("KA_CPU_LIMIT") != nullptr;
  const auto pdef = setup.simple->getProblemDefinition();
  double c0 = 0.0, firstCpu = std::numeric_limits<double>::infinity();
  pdef->setIntermediateSolutionCallback(
      [&](const ompl::base::Planner*, const std::vector<const ompl::base::State*>&, const ompl::base::Cost) {
        if (!std::isfinite(firstCpu)) firstCpu = threadCpuMs() - c0;
      });
  int solved = 0, exhausted = 0;
  for (auto _ : state) {
    times.clear();
    cpuTimes.clear();
    firstCpuTimes.clear();
    expansions.clear();
    durations.clear();
    costs.clear();
    turnPerMetre.clear();
    reversalsPer10m.clear();
    solved = 0;
    exhausted = 0;
    std::mt19937 yawRng(7);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (const auto& p : f->pairs) {
      kinonav::ControlQuery query;
      query.start_x = p[0], query.start_y = p[1], query.goal_x = p[2], query.goal_y = p[3];
      query.start_yaw = yaw(yawRng);
      query.goal_yaw = yaw(yawRng);
      setup.setQuery(query);
      setup.simple->getProblemDefinition()->clearSolutionPaths();
      planner->clear();
      const auto t0 = std::chrono::steady_clock::now();
      c0 = threadCpuMs();
      firstCpu = std::numeric_limits<double>::infinity();
      const auto deadline = t0 + std::chrono::duration<double>(timeLimit);
      const auto status = setup.simple->solve(ompl::base::PlannerTerminationCondition([&] {
        const bool late = cpuLimit ? threadCpuMs() - c0 >= 1e3 * timeLimit : std::chrono::steady_clock::now() >= deadline;
        return late || (firstOnly && std::isfinite(firstCpu));
      }));
      cpuTimes.push_back(threadCpuMs() - c0);
      firstCpuTimes.push_back(firstCpu);  // inf: no exact solution
      times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3);
      expansions.push_back(static_cast<double>(planner->lastStatistics().expansions));
      if (planner->lastTermination() == kinonav::SearchTermination::OpenListExhausted) ++exhausted;
      if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
        ++solved;
        durations.push_back(setup.simple->getSolutionPath().length());
        costs.push_back(planner->lastStatistics().solutionCost);
        // Straightness (omni: the planned yaw; isotropic: the direction of travel).
        const kinonav::HeadingMetrics hm =
            kinonav::measureHeading(kinonav::controlPathTrajectory(setup.simple->getSolutionPath(), 0.02, query.start_yaw));
        turnPerMetre.push_back(hm.turnPerMetre());
        reversalsPer10m.push_back(10.0 * hm.reversalsPerMetre());
      }
      if (verbose) {
        const std::string statusText = status.asString();
        std::fprintf(stderr, "%s pair %d (%.3f,%.3f,%.3f -> %.3f,%.3f,%.3f): %s, %.1f ms cpu, %d expansions, %s\n",
                     f->name.c_str(), static_cast<int>(&p - f->pairs.data()), p[0], p[1], query.start_yaw, p[2], p[3],
                     query.goal_yaw.value_or(0.0), statusText.c_str(), cpuTimes.back(),
                     static_cast<int>(planner->lastStatistics().expansions), kinonav::toString(planner->lastTermination()));
      }
    }
  }
  state.counters["pairs"] = static_cast<double>(f->pairs.size());
  state.counters["success_%"] = 100.0 * solved / std::max<std::size_t>(1, f->pairs.size());
  state.counters["exhausted"] = exhausted;  // searches that ran dry (not the time limit)
  state.counters["median_ms"] = quantile(times, 0.5);
  state.counters["p95_ms"] = quantile(times, 0.95);
  state.counters["max_ms"] = quantile(times, 1.0);
  state.counters["cpu_median_ms"] = quantile(cpuTimes, 0.5);
  state.counters["cpu_p95_ms"] = quantile(cpuTimes, 0.95);
  // CPU time to the first exact solution (the whole solve for a one-shot search), over all pairs.
  state.counters["first_cpu_median_ms"] = quantile(firstCpuTimes, 0.5);
  state.counters["first_cpu_p95_ms"] = quantile(firstCpuTimes, 0.95);
  state.counters["median_expansions"] = quantile(expansions, 0.5);
  state.counters["median_duration_s"] = quantile(durations, 0.5);
  // g of the solution: effort + rho T + rho_c soft cost (eq. 8, 19), to compare solution quality.
  state.counters["median_cost"] = quantile(costs, 0.5);
  // Snaking: turn travelled per metre and yaw-rate reversals (|wz| > 0.05 rad/s) per 10 m.
  state.counters["median_turn_per_m"] = quantile(turnPerMetre, 0.5);
  state.counters["median_reversals_per_10m"] = quantile(reversalsPer10m, 0.5);
  state.SetLabel(f->name + " lambda " + std::to_string(lambda).substr(0, 3) + " " + kinonav::toString(model));
}

void BM_KinodynamicAStarMaps(benchmark::State& state) { planMaps(state, kinonav::PlanningModel::Isotropic); }
void BM_KinodynamicAStarOmniMaps(benchmark::State& state) { planMaps(state, kinonav::PlanningModel::Omni); }
BENCHMARK(BM_KinodynamicAStarOmniMaps)
    ->ArgsProduct({{0, 1, 2}, {15, 20, 30}})
    ->ArgNames({"map", "lambda_x10"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_KinodynamicAStarMaps)
    ->ArgsProduct({{0, 1, 2}, {15, 20, 30}})
    ->ArgNames({"map", "lambda_x10"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// ---- Anytime (lambda_heuristic, or anytime_initial_lambda, lowered to 1): first solution and cost
// over CPU time against the lambda = 1 optimum (one-shot, max_expansions 3 M, 30 s CPU). Both budgets
// are this thread's CPU time, so that a loaded machine does not cut the searches short. Arguments:
// map, model (0 isotropic, 1 omni, with the planMaps yaws). KA_PAIRS=N uses the first N pairs per
// map (default 10); KA_PARAMS as above (the anytime planner only), KA_REF_PARAMS the same for the
// reference; KA_VERBOSE=1 prints each query's solutions (CPU ms, cost), its rounds and the
// heuristic at the start (h(start), lambda 1) against the optimum; KA_REF_CACHE=file keeps the
// references between runs (see ReferenceCache); KA_ANYTIME_CPU_MS=ms the anytime budget (default 1000). ----

/// The lambda = 1 reference of one query.
struct ReferenceResult {
  bool exact = false;
  double optimum = 0.0;
  std::size_t expansions = 0;
  double h0 = -1.0;  ///< f of the first expansion (h at the start)
};

/// KA_REF_CACHE=file: the references computed before, one line per query (key, then the result),
/// so that runs which change only the anytime planner skip the reference searches (seconds each).
/// The file must be removed when the reference planner itself changes. Costs and ratios are the
/// same with it; first-solution CPU times were not (warehouse pair 2: 52-73 ms with it, 5.5-9.5 ms
/// without, the same search), so the results tables are measured without it.
class ReferenceCache {
public:
  ReferenceCache() {
    const char* path = std::getenv("KA_REF_CACHE");
    if (path == nullptr) return;
    path_ = path;
    std::ifstream in(path_);
    for (std::string line; std::getline(in, line);) {
      const std::size_t bar = line.rfind('|');
      if (bar == std::string::npos) continue;
      ReferenceResult r;
      int exact = 0;
      if (std::sscanf(line.c_str() + bar + 1, "%d %lf %zu %lf", &exact, &r.optimum, &r.expansions, &r.h0) != 4) continue;
      r.exact = exact != 0;
      entries_[line.substr(0, bar)] = r;
    }
  }
  bool find(const std::string& key, ReferenceResult& out) const {
    const auto it = entries_.find(key);
    if (it == entries_.end()) return false;
    out = it->second;
    return true;
  }
  void store(const std::string& key, const ReferenceResult& r) {
    entries_[key] = r;
    if (path_.empty()) return;
    std::ofstream out(path_, std::ios::app);
    char buffer[128];
    std::snprintf(buffer, sizeof buffer, "%d %.17g %zu %.17g", r.exact ? 1 : 0, r.optimum, r.expansions, r.h0);
    out << key << '|' << buffer << '\n';
  }

private:
  std::string path_;
  std::map<std::string, ReferenceResult> entries_;
};

void BM_KinodynamicAStarAnytimeMaps(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  static ReferenceCache referenceCache;
  const MapFixture* f = mapFixture(static_cast<int>(state.range(0)));
  if (f == nullptr) {
    state.SkipWithError("../shared/maps not found");
    return;
  }
  const std::size_t pairCount = std::min<std::size_t>(
      f->pairs.size(), std::getenv("KA_PAIRS") != nullptr ? std::strtoul(std::getenv("KA_PAIRS"), nullptr, 10) : 10);
  const bool omni = state.range(1) != 0;
  kinonav::ControlSetupParams params;
  params.model = omni ? kinonav::PlanningModel::Omni : kinonav::PlanningModel::Isotropic;
  const kinonav::ControlSetup setup = kinonav::makeControlSetup(f->costmap, f->robot, params);
  const bool verbose = std::getenv("KA_VERBOSE") != nullptr;
  const double checkpoints[] = {100.0, 250.0, 1000.0};  // CPU ms
  // KA_ANYTIME_CPU_MS: the anytime search's CPU budget (default 1 s; larger under valgrind, so that
  // a profile with max_expansions fixed does the same work as a run without it).
  const double budgetMs =
      std::getenv("KA_ANYTIME_CPU_MS") != nullptr ? std::strtod(std::getenv("KA_ANYTIME_CPU_MS"), nullptr) : 1000.0;
  std::vector<double> first, ratio[3], within3[3];
  int solved = 0, optimumFound = 0;
  for (auto _ : state) {
    std::mt19937 yawRng(7);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    for (std::size_t k = 0; k < pairCount; ++k) {
      const auto& p = f->pairs[k];
      kinonav::ControlQuery query;
      query.start_x = p[0], query.start_y = p[1], query.goal_x = p[2], query.goal_y = p[3];
      query.start_yaw = yaw(yawRng);
      query.goal_yaw = yaw(yawRng);
      setup.setQuery(query);
      const auto pdef = setup.simple->getProblemDefinition();
      // The reference: lambda = 1 from scratch with the expansion limit raised (or its cached result).
      const std::string cacheKey = f->name + (omni ? " omni " : " isotropic ") + std::to_string(k) + " " +
                                   (std::getenv("KA_REF_PARAMS") != nullptr ? std::getenv("KA_REF_PARAMS") : "-");
      ReferenceResult ref;
      if (!referenceCache.find(cacheKey, ref)) {
        auto reference = std::make_shared<kinonav::KinodynamicAStar>(setup.simple->getSpaceInformation());
        reference->setLambdaHeuristic(1.0);
        reference->setMaxExpansions(3000000);
        if (!applyExtraParams(*reference, state, "KA_REF_PARAMS")) return;
        reference->setProblemDefinition(pdef);
        // h at the start (the first expansion's f at lambda 1): how tight the heuristic is.
        reference->setExpansionCallback([&ref](const double*, double, double f) {
          if (ref.h0 < 0.0) ref.h0 = f;
        });
        pdef->clearSolutionPaths();
        const double r0 = threadCpuMs();
        ref.exact =
            reference->solve(ompl::base::PlannerTerminationCondition([&] { return threadCpuMs() - r0 > 30000.0; })) ==
            ompl::base::PlannerStatus::EXACT_SOLUTION;
        ref.optimum = reference->lastStatistics().solutionCost;
        ref.expansions = reference->lastStatistics().expansions;
        referenceCache.store(cacheKey, ref);
      }
      const bool refSolved = ref.exact;
      const double optimum = ref.optimum;
      const std::size_t refExpansions = ref.expansions;
      const double h0 = ref.h0;
      // Anytime from the default lambda, 1 s CPU; each solution stamped with this thread's CPU time.
      auto planner = std::make_shared<kinonav::KinodynamicAStar>(setup.simple->getSpaceInformation());
      planner->setAnytime(true);
      planner->setMaxExpansions(3000000);
      if (!applyExtraParams(*planner, state)) return;
      planner->setProblemDefinition(pdef);
      pdef->clearSolutionPaths();
      std::vector<std::pair<double, double>> stamps;  // CPU ms, cost
      const double c0 = threadCpuMs();
      pdef->setIntermediateSolutionCallback(
          [&](const ompl::base::Planner*, const std::vector<const ompl::base::State*>&, const ompl::base::Cost cost) {
            stamps.emplace_back(threadCpuMs() - c0, cost.value());
          });
      const auto status =
          planner->solve(ompl::base::PlannerTerminationCondition([&] { return threadCpuMs() - c0 > budgetMs; }));
      pdef->setIntermediateSolutionCallback(nullptr);
      if (status == ompl::base::PlannerStatus::EXACT_SOLUTION && !stamps.empty()) {
        ++solved;
        first.push_back(stamps.front().first);
      } else {
        first.push_back(std::numeric_limits<double>::infinity());
      }
      if (refSolved) ++optimumFound;
      for (int c = 0; c < 3; ++c) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [ms, cost] : stamps)
          if (ms <= checkpoints[c]) best = std::min(best, cost);
        if (refSolved) {
          ratio[c].push_back(best / optimum);
          within3[c].push_back(best <= 1.03 * optimum ? 1.0 : 0.0);
        }
      }
      if (verbose) {
        std::fprintf(stderr, "%s pair %zu: optimum %.3f (%s, %zu expansions, h(start) %.3f); anytime %zu expansions, final lambda %.2f:",
                     f->name.c_str(), k, optimum, refSolved ? "exact" : "not exact", refExpansions, h0,
                     planner->lastStatistics().expansions, planner->lastStatistics().finalLambda);
        for (const auto& [ms, cost] : stamps) std::fprintf(stderr, " %.1f ms %.3f;", ms, cost);
        std::fprintf(stderr, "\n  rounds (lambda, c for a corridor round: open at start, expansions, re-expansions, cost at end / optimum, %s):",
                     "finished or stopped");
        for (const kinonav::AnytimeRound& r : planner->lastRounds())
          std::fprintf(stderr, " %.2f%s: %zu, %zu, %zu, %.3f %s;", r.lambda, r.corridor ? "c" : "", r.open, r.expansions,
                       r.reexpansions, r.endCost / optimum, r.finished ? "f" : "s");
        std::fprintf(stderr, "\n");
      }
    }
  }
  auto mean = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x;
    return v.empty() ? 0.0 : s / v.size();
  };
  state.counters["pairs"] = static_cast<double>(pairCount);
  state.counters["success_%"] = 100.0 * solved / std::max<std::size_t>(1, pairCount);
  state.counters["optimum_found"] = optimumFound;
  state.counters["first_cpu_median_ms"] = quantile(first, 0.5);
  state.counters["first_cpu_p95_ms"] = quantile(first, 0.95);
  state.counters["ratio_0.1s_median"] = quantile(ratio[0], 0.5);
  state.counters["ratio_0.25s_median"] = quantile(ratio[1], 0.5);
  state.counters["ratio_1s_median"] = quantile(ratio[2], 0.5);
  state.counters["within3%_0.25s_%"] = 100.0 * mean(within3[1]);
  state.counters["within3%_1s_%"] = 100.0 * mean(within3[2]);
  state.SetLabel(f->name + (omni ? " omni" : " isotropic") + " anytime");
}
BENCHMARK(BM_KinodynamicAStarAnytimeMaps)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"map", "omni"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

// ---- One expansion's primitives (closed form, soft cost, validity) on willow, mid-corridor. ----

void BM_KinodynamicAStarExpansion(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const MapFixture* f = mapFixture(0);
  if (f == nullptr || f->pairs.empty()) {
    state.SkipWithError("../shared/maps not found");
    return;
  }
  const kinonav::ControlSetup setup = kinonav::makeControlSetup(f->costmap, f->robot, {});
  auto planner = std::make_shared<kinonav::KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setMaxExpansions(static_cast<unsigned int>(state.range(0)));
  planner->setShotDistance(0.0);
  setup.simple->setPlanner(planner);
  const auto& p = f->pairs.front();
  setup.setStartAndGoal(p[0], p[1], 0.0, 0.0, p[2], p[3]);
  std::size_t expansions = 0, generated = 0;
  for (auto _ : state) {
    planner->clear();
    setup.simple->getProblemDefinition()->clearSolutionPaths();
    setup.simple->solve(10.0);
    expansions += planner->lastStatistics().expansions;
    generated += planner->lastStatistics().generated;
  }
  state.counters["expansions/s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["nodes/s"] = benchmark::Counter(static_cast<double>(generated), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_KinodynamicAStarExpansion)->Arg(2000)->ArgName("expansions")->Unit(benchmark::kMillisecond);

}  // namespace
