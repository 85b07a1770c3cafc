// Distance field and costmap construction on real and bundled maps, and point queries per second.
//   ./build/bench_micro --benchmark_filter=BM_Map
// Results and the exact command: benchmarks/results/costmap.md.
#include "kinonav/map/Costmap.h"
#include "kinonav/map/DistanceField.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/robot/RobotModel.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <random>

namespace {

// 0: Nav2's warehouse (1006 x 1674 cells, 0.03 m); 1: the bundled 30 m default (600 x 600, 0.05 m).
std::string mapPath(int which) {
  return which == 0 ? std::string(KINONAV_SHARED_MAPS_DIR) + "/ros/warehouse.yaml"
                    : std::string(KINONAV_SOURCE_DIR) + "/maps/polygon_world_30m.yaml";
}

const kinonav::OccupancyGrid* grid(int which) {
  static std::map<int, std::unique_ptr<kinonav::OccupancyGrid>> cache;
  auto& slot = cache[which];
  if (!slot && std::filesystem::exists(mapPath(which)))
    slot = std::make_unique<kinonav::OccupancyGrid>(kinonav::loadMap(mapPath(which)));
  return slot.get();
}

const kinonav::RobotModel& robot() {
  static const kinonav::RobotModel r =
      kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/jueying_mini.yaml");
  return r;
}

bool setUp(benchmark::State& state, const kinonav::OccupancyGrid*& g) {
  g = grid(static_cast<int>(state.range(0)));
  if (!g) {
    state.SkipWithError(("map not found: " + mapPath(static_cast<int>(state.range(0)))).c_str());
    return false;
  }
  state.SetLabel(std::filesystem::path(mapPath(static_cast<int>(state.range(0)))).stem().string() + " " +
                 std::to_string(g->width()) + "x" + std::to_string(g->height()));
  return true;
}

void BM_MapLoad(benchmark::State& state) {
  const kinonav::OccupancyGrid* g = nullptr;
  if (!setUp(state, g)) return;
  for (auto _ : state) benchmark::DoNotOptimize(kinonav::loadMap(mapPath(static_cast<int>(state.range(0)))));
  state.SetItemsProcessed(state.iterations() * g->width() * g->height());
}

void BM_MapDistanceField(benchmark::State& state) {
  const kinonav::OccupancyGrid* g = nullptr;
  if (!setUp(state, g)) return;
  for (auto _ : state) {
    kinonav::DistanceField f(*g);
    benchmark::DoNotOptimize(f.cellDistance(1, 1));
  }
  state.SetItemsProcessed(state.iterations() * g->width() * g->height());
}

// Everything a planner waits for: grid copy, distance field, Nav2 cell costs.
void BM_MapCostmapBuild(benchmark::State& state) {
  const kinonav::OccupancyGrid* g = nullptr;
  if (!setUp(state, g)) return;
  for (auto _ : state) {
    kinonav::Costmap c(*g, robot());
    benchmark::DoNotOptimize(c.cellCost(1, 1));
  }
  state.SetItemsProcessed(state.iterations() * g->width() * g->height());
}

// Queries at seeded random points over the map's extent (4096 of them, cycled).
template <typename Query>
void runQueries(benchmark::State& state, Query query) {
  const kinonav::OccupancyGrid* g = nullptr;
  if (!setUp(state, g)) return;
  const kinonav::Costmap costmap(*g, robot());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ux(g->originX(), g->originX() + g->widthMeters());
  std::uniform_real_distribution<double> uy(g->originY(), g->originY() + g->heightMeters());
  std::vector<Eigen::Vector2d> points(4096);
  for (auto& p : points) p = {ux(rng), uy(rng)};
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector2d& p = points[i++ & 4095];
    benchmark::DoNotOptimize(query(costmap, p.x(), p.y()));
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_MapSoftCost(benchmark::State& state) {
  runQueries(state, [](const kinonav::Costmap& c, double x, double y) { return c.softCost(x, y); });
}
void BM_MapCost(benchmark::State& state) {
  runQueries(state, [](const kinonav::Costmap& c, double x, double y) { return c.cost(x, y); });
}
void BM_MapDistance(benchmark::State& state) {
  runQueries(state, [](const kinonav::Costmap& c, double x, double y) { return c.distance(x, y); });
}

}  // namespace

BENCHMARK(BM_MapLoad)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapDistanceField)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapCostmapBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MapSoftCost)->Arg(0)->Arg(1);
BENCHMARK(BM_MapCost)->Arg(0)->Arg(1);
BENCHMARK(BM_MapDistance)->Arg(0)->Arg(1);
