// The per-cycle sensing work of the navigation loop on the bundled 30 m polygon world
// (600 x 600 cells, 0.05 m): a 360-beam lidar sweep, folding it into the belief, and the full
// costmap rebuild (distance field + Nav2 costs) the planners read at every local cycle (10 Hz).
//   ./build/bench_micro --benchmark_filter=Navigation
#include "kinonav/map/MapIO.h"
#include "kinonav/navigation/CostmapUpdater.h"
#include "kinonav/navigation/LidarSensor.h"
#include "kinonav/robot/RobotModel.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace {

struct Fixture {
  kinonav::OccupancyGrid known;
  kinonav::SimWorld world;
  kinonav::RobotModel robot;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.known = kinonav::loadMap(std::string(KINONAV_SOURCE_DIR) + "/maps/polygon_world_30m.yaml");
    x.world = kinonav::SimWorld(x.known);
    x.world.addObstacle(kinonav::Shape::box({12.0, 12.5}, 1.2, 1.2, 0.4));
    x.robot = kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/jueying_mini.yaml");
    return x;
  }();
  return f;
}

void BM_NavigationLidarScan(benchmark::State& state) {
  const Fixture& f = fixture();
  kinonav::LidarParams p;
  p.beams = static_cast<int>(state.range(0));
  kinonav::LidarSensor lidar(p, 1);
  double x = 2.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lidar.scan(f.world, x, 2.0, 0.7, 0.0));
    x = x > 10.0 ? 2.0 : x + 0.05;
  }
}
BENCHMARK(BM_NavigationLidarScan)->Arg(360)->Arg(720)->Unit(benchmark::kMicrosecond);

void BM_NavigationIntegrateAndRebuild(benchmark::State& state) {
  const Fixture& f = fixture();
  kinonav::LidarSensor lidar;
  kinonav::CostmapUpdater updater(f.known, f.robot);
  const kinonav::LaserScan scan = lidar.scan(f.world, 10.0, 11.0, 0.0, 0.0);
  for (auto _ : state) {
    updater.integrate(scan);
    benchmark::DoNotOptimize(updater.costmap());
  }
  state.counters["rebuild_ms"] = 1e3 * updater.lastRebuildSeconds();
}
BENCHMARK(BM_NavigationIntegrateAndRebuild)->Unit(benchmark::kMillisecond);

// One loop cycle's sensing with a walker crossing in front of the robot (10 Hz scans, the walker
// 0.5 m/s): fold the scan in and bring the costmap up to date. Arg 0: every costmap built from
// scratch (distance_horizon infinite); Arg 1: from the previous one around what changed (default).
void BM_NavigationWalkerCycle(benchmark::State& state) {
  const Fixture& f = fixture();
  kinonav::SimWorld world = f.world;
  world.addMovingObstacle(kinonav::MovingObstacle::constantVelocity("walker", kinonav::Shape::disc({0, 0}, 0.3),
                                                                    {8.0, 6.0}, {0.0, 0.5}));
  kinonav::LidarSensor lidar;
  std::vector<kinonav::LaserScan> scans;
  for (int k = 0; k < 100; ++k) scans.push_back(lidar.scan(world, 6.0, 9.0, 0.0, 0.1 * k));
  kinonav::CostmapUpdaterParams params;
  if (state.range(0) == 0) params.distance_horizon = std::numeric_limits<double>::infinity();
  kinonav::CostmapUpdater updater(f.known, f.robot, params);
  std::size_t k = 0;
  for (auto _ : state) {
    updater.integrate(scans[k]);
    benchmark::DoNotOptimize(updater.costmap());
    k = (k + 1) % scans.size();
  }
  // Cycles whose scan changed the belief (the walker was seen to move): the ones that rebuild.
  state.counters["rebuilt_share"] =
      static_cast<double>(updater.rebuilds() - 1) / static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
}
BENCHMARK(BM_NavigationWalkerCycle)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
