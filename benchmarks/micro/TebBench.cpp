// TEB post-optimizer (paper §IV): time per call on Kinodynamic A* plans, for a 10 m horizon (the
// local planner's case) and for whole ~30 m paths (post-optimising a global plan).
//   ./build/bench_micro --benchmark_filter=Teb
// Plans: jueying_mini on the bundled 30 m polygon map (paper §V.B) and the shared warehouse map,
// 12 seeded start/goal pairs 25-35 m apart per map, planned once by Kinodynamic A* exactly as
// `kinonav plan` does (it checks the footprint's centre only, so its paths often graze obstacles
// with the 0.6 m x 0.4 m footprint; plans that start in collision, or end where no heading fits, are
// skipped). Each benchmark iteration optimises every plan once; per-call times are this
// thread's CPU time (the machine is shared) and wall time. TEB_PARAMS="key=value,..." sets TEB
// parameters for experiments (e.g. TEB_PARAMS=no_inner_iterations=10); TEB_BENCH_PLAN_TIME=<s> sets
// the front end's time limit (2 s; raised under valgrind, the plans are the same in every run).
#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/optimization/BandCheck.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/common/ThreadCpuClock.h"

#include "Quantile.h"

#include <benchmark/benchmark.h>

#include <ompl/util/Console.h>


#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <queue>
#include <random>
#include <string>
#include <vector>

namespace {

double threadCpuMs() { return 1e3 * kinonav::threadCpuSeconds(); }

using kinonav::bench::quantile;

struct TebFixture {
  std::string name;
  std::shared_ptr<kinonav::Costmap> costmap;
  kinonav::RobotModel robot;
  std::vector<kinonav::Trajectory> plans;     // whole paths
  std::vector<kinonav::Trajectory> horizons;  // their first 10 m
};

// Cells 4-connected to (cx, cy) through cells below the inscribed cost.
std::vector<char> reachable(const kinonav::Costmap& c, int cx, int cy) {
  const int w = c.grid().width(), h = c.grid().height();
  std::vector<char> seen(static_cast<std::size_t>(w) * h, 0);
  std::queue<std::pair<int, int>> q;
  q.push({cx, cy});
  seen[static_cast<std::size_t>(cy) * w + cx] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      auto& s = seen[static_cast<std::size_t>(ny) * w + nx];
      if (s || c.cellCost(nx, ny) >= kinonav::costs::kInscribed) continue;
      s = 1;
      q.push({nx, ny});
    }
  }
  return seen;
}

// The part of a trajectory within the first `length` metres of path.
kinonav::Trajectory firstMetres(const kinonav::Trajectory& t, double length) {
  kinonav::Trajectory out;
  double s = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0) s += std::hypot(t.samples()[i].x - t.samples()[i - 1].x, t.samples()[i].y - t.samples()[i - 1].y);
    out.append(t.samples()[i]);
    if (s >= length) break;
  }
  return out;
}

const TebFixture* fixture(int index) {
  static std::vector<std::unique_ptr<TebFixture>> fixtures(2);
  auto& f = fixtures[static_cast<std::size_t>(index)];
  if (f) return f.get();
  const std::string path = index == 0 ? std::string(KINONAV_SOURCE_DIR) + "/maps/polygon_world_30m.yaml"
                                      : std::string(KINONAV_SHARED_MAPS_DIR) + "/ros/warehouse.yaml";
  if (!std::filesystem::exists(path)) return nullptr;
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  f = std::make_unique<TebFixture>();
  f->name = std::filesystem::path(path).stem().string();
  f->robot = kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/jueying_mini.yaml");
  f->costmap = std::make_shared<kinonav::Costmap>(kinonav::loadMap(path), f->robot, kinonav::CostmapParams{});
  const kinonav::ControlSetup setup = kinonav::makeControlSetup(f->costmap, f->robot, {});
  auto planner = std::make_shared<kinonav::KinodynamicAStar>(setup.simple->getSpaceInformation());
  setup.simple->setPlanner(planner);
  const auto& g = f->costmap->grid();
  const kinonav::FootprintChecker checker(*f->costmap, f->robot);
  // TEB_BENCH_PLAN_TIME=<s>: the front end's time limit (2 s, as `kinonav plan`); raise it under
  // valgrind, where the limit would otherwise cut plans short differently from run to run.
  const char* planTimeText = std::getenv("TEB_BENCH_PLAN_TIME");
  const double planTime = planTimeText ? std::atof(planTimeText) : 2.0;
  std::mt19937 rng(4242u + static_cast<unsigned>(index));
  std::uniform_int_distribution<int> X(0, g.width() - 1), Y(0, g.height() - 1);
  for (int attempt = 0; attempt < 4000 && f->plans.size() < 12; ++attempt) {
    const int sx = X(rng), sy = Y(rng);
    if (f->costmap->cellCost(sx, sy) >= kinonav::costs::kInscribed) continue;
    const auto seen = reachable(*f->costmap, sx, sy);
    for (int tries = 0; tries < 2000; ++tries) {
      const int gx = X(rng), gy = Y(rng);
      const double d = std::hypot(gx - sx, gy - sy) * g.resolution();
      if (d < 25.0 || d > 35.0 || !seen[static_cast<std::size_t>(gy) * g.width() + gx]) continue;
      const auto s = g.cellCenter(sx, sy), e = g.cellCenter(gx, gy);
      setup.setStartAndGoal(s.x(), s.y(), 0.0, 0.0, e.x(), e.y());
      setup.simple->getProblemDefinition()->clearSolutionPaths();
      planner->clear();
      const kinonav::PlanReport report = kinonav::solveAndReport(setup, planTime);
      // The front end checks the centre only: keep plans whose start footprint (a pose TEB cannot
      // move) is clear, so a collision in the result is TEB's own.
      const auto& s0 = report.trajectory.front();
      const auto& s1 = report.trajectory.back();
      bool goalFits = false;  // the goal heading is free: some heading must fit
      for (int k = 0; k < 36 && !goalFits; ++k) goalFits = !checker.inCollision(s1.x, s1.y, k * M_PI / 18);
      if (report.status == kinonav::PlanStatus::Exact && goalFits && !checker.inCollision(s0.x, s0.y, s0.yaw)) {
        f->plans.push_back(report.trajectory);
        f->horizons.push_back(firstMetres(report.trajectory, 10.0));
      }
      break;
    }
  }
  return f.get();
}

kinonav::TebConfig benchConfig(int solver) {
  kinonav::TebConfig config;
  config.time_budget = 0.0;  // measure the full work
  // 0: the default (BandSolver); 1: Ceres with SPARSE_NORMAL_CHOLESKY, 2: with DENSE_SCHUR.
  if (solver > 0) config.solver = kinonav::TebSolver::Ceres;
  if (solver == 2) config.linear_solver = kinonav::TebLinearSolver::DenseSchur;
  if (const char* extra = std::getenv("TEB_PARAMS")) {
    std::string list = extra;
    for (std::size_t pos = 0; pos < list.size();) {
      const std::size_t end = std::min(list.find(',', pos), list.size());
      const std::string kv = list.substr(pos, end - pos);
      const std::size_t eq = kv.find('=');
      if (eq != std::string::npos) config.set(kv.substr(0, eq), kv.substr(eq + 1), "TEB_PARAMS");
      pos = end + 1;
    }
  }
  return config;
}

void runTeb(benchmark::State& state, bool horizon) {
  const TebFixture* f = fixture(static_cast<int>(state.range(0)));
  if (f == nullptr || f->plans.empty()) {
    state.SkipWithError("map not found or nothing planned");
    return;
  }
  kinonav::TebOptimizer teb(f->robot, benchConfig(static_cast<int>(state.range(1))));
  // TEB_NO_MAP=1: no obstacle term (to separate what clearance costs in time from the rest).
  const bool withMap = std::getenv("TEB_NO_MAP") == nullptr;
  if (withMap) teb.setCostmap(*f->costmap);
  const auto& inputs = horizon ? f->horizons : f->plans;
  std::vector<double> cpu, wall, ratio, poses, iterations, inputExcess;
  double worstExcess = 0.0, length = 0.0;
  int collisions = 0;
  for (auto _ : state) {
    for (const auto& input : inputs) {
      const auto t0 = std::chrono::steady_clock::now();
      const double c0 = threadCpuMs();
      kinonav::TebTask task;
      task.free_goal_velocity = horizon;  // a horizon ends moving: no goal velocity imposed
      const kinonav::Trajectory out = teb.optimize(input, task);
      cpu.push_back(threadCpuMs() - c0);
      wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() * 1e3);
      ratio.push_back(out.duration() / input.duration());
      poses.push_back(teb.report().poses);
      iterations.push_back(teb.report().solver_iterations);
      worstExcess = std::max(worstExcess, teb.report().worstRelativeExcess());
      collisions += teb.report().clearance.collisionFree() ? 0 : 1;
      length += input.length();
      // The input against the same limits, in the same measure (its samples as a band).
      kinonav::TimedElasticBand band;
      band.start({input.front().x, input.front().y, input.front().yaw});
      double yaw = input.front().yaw;
      for (std::size_t i = 1; i < input.size(); ++i) {
        const auto& q = input.samples()[i];
        yaw += std::remainder(q.yaw - yaw, 2.0 * M_PI);
        band.append({q.x, q.y, yaw}, q.t - input.samples()[i - 1].t);
      }
      kinonav::TebReport r;
      r.limits = kinonav::checkLimits(kinonav::BandProfile(band, {}, {}), f->robot, kinonav::TebModel::Omni);
      inputExcess.push_back(100.0 * r.worstRelativeExcess());
      if (withMap && std::getenv("TEB_BENCH_VERBOSE")) {
        const kinonav::FootprintChecker& checker = *teb.footprintChecker();
        double inClear = 1e9;
        for (const auto& q : input.samples()) inClear = std::min(inClear, checker.clearance(q.x, q.y, q.yaw, 1.0));
        int atPoses = 0;
        for (std::size_t i = 0; i < teb.band().poseCount(); ++i)
          atPoses += checker.inCollision(teb.band().pose(i)[0], teb.band().pose(i)[1], teb.band().pose(i)[2]) ? 1 : 0;
        std::fprintf(stderr, "input %.2f s %.1f m clearance %.3f (start %.3f); colliding band poses %d; -> %s",
                     input.duration(), input.length(), inClear,
                     checker.clearance(input.front().x, input.front().y, input.front().yaw, 1.0), atPoses,
                     teb.report().summary().c_str());
      }
    }
  }
  state.counters["calls"] = static_cast<double>(cpu.size());
  state.counters["mean_path_m"] = length / std::max<std::size_t>(1, cpu.size());
  state.counters["cpu_median_ms"] = quantile(cpu, 0.5);
  state.counters["cpu_p95_ms"] = quantile(cpu, 0.95);
  state.counters["wall_median_ms"] = quantile(wall, 0.5);
  state.counters["median_poses"] = quantile(poses, 0.5);
  state.counters["median_iterations"] = quantile(iterations, 0.5);
  state.counters["median_T_out/in"] = quantile(ratio, 0.5);
  state.counters["worst_limit_excess_%"] = 100.0 * worstExcess;
  state.counters["input_median_limit_excess_%"] = quantile(inputExcess, 0.5);
  state.counters["colliding_results"] = collisions;
  state.SetLabel(f->name);
}

void BM_TebHorizon10m(benchmark::State& state) { runTeb(state, true); }
void BM_TebWholePath(benchmark::State& state) { runTeb(state, false); }
BENCHMARK(BM_TebHorizon10m)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"map", "solver"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_TebWholePath)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"map", "solver"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
