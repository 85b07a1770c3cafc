// Grid A* throughput on the Nav2 planner benchmark map 100by100_10 (2000 x 2000 cells, 0.05 m):
// corner-to-corner queries, reported as expansions per second.
//   ./build/bench_micro --benchmark_filter=GridAStar
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/planning/GridAStar.h"

#include <benchmark/benchmark.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <memory>

namespace {

namespace ob = ompl::base;

struct Fixture {
  std::shared_ptr<kinonav::Costmap> costmap;
  ob::SpaceInformationPtr si;
  Eigen::Vector2d start, goal;
};

/// Nearest traversable cell centre to (x, y) by a growing square search.
Eigen::Vector2d freeNear(const kinonav::Costmap& c, double x, double y) {
  const auto& g = c.grid();
  int cx = 0, cy = 0;
  g.worldToCell(x, y, cx, cy);
  for (int r = 0; r < 200; ++r)
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (c.cellCost(cx + dx, cy + dy) < kinonav::costs::kInscribed) return g.cellCenter(cx + dx, cy + dy);
  return g.cellCenter(cx, cy);
}

const Fixture* fixture() {
  static std::unique_ptr<Fixture> f = [] {
    const std::string map = std::string(KINONAV_SHARED_MAPS_DIR) + "/ros/100by100_10.yaml";
    if (!std::filesystem::exists(map)) return std::unique_ptr<Fixture>();
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto out = std::make_unique<Fixture>();
    const kinonav::RobotModel robot = kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/point.yaml");
    kinonav::CostmapParams params;
    params.inflation_radius = 0.5;
    out->costmap = std::make_shared<kinonav::Costmap>(kinonav::loadMap(map), robot, params);
    const auto& g = out->costmap->grid();
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds b(2);
    b.setLow(0, g.originX());
    b.setLow(1, g.originY());
    b.setHigh(0, g.originX() + g.widthMeters());
    b.setHigh(1, g.originY() + g.heightMeters());
    space->setBounds(b);
    out->si = std::make_shared<ob::SpaceInformation>(space);
    const kinonav::Costmap* cm = out->costmap.get();
    out->si->setStateValidityChecker([cm](const ob::State* s) {
      const auto* se = s->as<ob::SE2StateSpace::StateType>();
      return cm->cost(se->getX(), se->getY()) < kinonav::costs::kInscribed;
    });
    out->si->setup();
    out->start = freeNear(*cm, g.originX() + 0.5, g.originY() + 0.5);
    out->goal = freeNear(*cm, g.originX() + g.widthMeters() - 0.5, g.originY() + g.heightMeters() - 0.5);
    return out;
  }();
  return f.get();
}

/// mode 0: costmap fast path; 1: the SpaceInformation's validity checker; 2: fast path, cost_weight 3.
void GridAStarCornerToCorner(benchmark::State& state) {
  const Fixture* f = fixture();
  if (!f) {
    state.SkipWithError("../shared/maps/ros/100by100_10.yaml not found");
    return;
  }
  const int mode = static_cast<int>(state.range(0));
  kinonav::GridAStar planner(f->si);
  if (mode != 1) planner.setCostmap(f->costmap);
  else planner.setResolution(f->costmap->resolution());
  if (mode == 2) planner.setCostWeight(3.0);
  auto pdef = std::make_shared<ob::ProblemDefinition>(f->si);
  ob::ScopedState<> start(f->si), goal(f->si);
  start[0] = f->start.x();
  start[1] = f->start.y();
  goal[0] = f->goal.x();
  goal[1] = f->goal.y();
  pdef->setStartAndGoalStates(start, goal);
  planner.setProblemDefinition(pdef);
  std::uint64_t expansions = 0;
  double length = 0.0;
  for (auto _ : state) {
    planner.clear();  // also drops the validity cache: every iteration pays for its checks
    pdef->clearSolutionPaths();
    const auto status = planner.solve(ob::PlannerTerminationCondition([] { return false; }));
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      state.SkipWithError("no path");
      return;
    }
    expansions += planner.expansions();
    length = pdef->getSolutionPath()->length();
  }
  state.counters["expansions/s"] = benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
  state.counters["expansions"] = static_cast<double>(expansions) / static_cast<double>(state.iterations());
  state.counters["path_m"] = length;
}
BENCHMARK(GridAStarCornerToCorner)->Arg(0)->Arg(1)->Arg(2)->ArgName("mode")->Unit(benchmark::kMillisecond);

}  // namespace
