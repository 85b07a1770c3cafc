// Validity checks per second on real maps with the Jueying Mini footprint (0.60 m x 0.40 m box):
// the 4-D double-integrator checker (costmap lookup), the SE(2) footprint checker with and without
// the distance-field fast path, signed distances, capped clearances, and building the checker.
//   ./build/bench_micro --benchmark_filter=Collision
// Poses are uniform over the map's explored area (tb3_sandbox: [-3, 3]^2 around the arena;
// willow-full: the whole office) with uniform yaw; counters report the share of valid states
// and the share the fast path decided without FCL.
#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/SE2ValidityChecker.h"
#include "kinonav/map/MapIO.h"

#include <benchmark/benchmark.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace {

namespace ob = ompl::base;

struct Pose {
  double x, y, yaw, vx, vy;
};

struct MapFixture {
  kinonav::RobotModel robot;
  std::shared_ptr<const kinonav::Costmap> costmap;
  std::shared_ptr<const kinonav::FootprintChecker> fast, slow;
  std::vector<Pose> poses;
};

struct MapSpec {
  const char* file;
  double x0, y0, x1, y1;  // sampling box; NaN = the whole map
};

const MapSpec kMaps[] = {{"ros/tb3_sandbox.yaml", -3.0, -3.0, 3.0, 3.0}, {"ros/willow-full-0.05.yaml", NAN, NAN, NAN, NAN}};

const MapFixture* fixture(int index) {
  static std::mutex mutex;
  static std::map<int, std::unique_ptr<MapFixture>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[index];
  if (slot) return slot.get();
  const MapSpec& spec = kMaps[index];
  const std::string path = std::string(KINONAV_SHARED_MAPS_DIR) + "/" + spec.file;
  if (!std::filesystem::exists(path)) return nullptr;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  slot = std::make_unique<MapFixture>();
  MapFixture& f = *slot;
  f.robot = kinonav::RobotModel::fromYaml(std::string(KINONAV_SOURCE_DIR) + "/robots/jueying_mini.yaml");
  f.costmap = std::make_shared<const kinonav::Costmap>(kinonav::loadMap(path), f.robot);
  f.fast = std::make_shared<const kinonav::FootprintChecker>(*f.costmap, f.robot);
  f.slow = std::make_shared<const kinonav::FootprintChecker>(*f.costmap, f.robot,
                                                             kinonav::FootprintCheckerOptions{std::nullopt, false});
  const auto& g = f.costmap->grid();
  const bool whole = std::isnan(spec.x0);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(whole ? g.originX() : spec.x0, whole ? g.originX() + g.widthMeters() : spec.x1);
  std::uniform_real_distribution<double> uy(whole ? g.originY() : spec.y0, whole ? g.originY() + g.heightMeters() : spec.y1);
  std::uniform_real_distribution<double> ua(-M_PI, M_PI), uv(-0.8, 0.8);
  for (int k = 0; k < 8192; ++k) f.poses.push_back({ux(rng), uy(rng), ua(rng), uv(rng), uv(rng)});
  return slot.get();
}

ob::SpaceInformationPtr doubleIntegratorSpace(const kinonav::OccupancyGrid& g) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds b(4);
  b.setLow(0, g.originX());
  b.setHigh(0, g.originX() + g.widthMeters());
  b.setLow(1, g.originY());
  b.setHigh(1, g.originY() + g.heightMeters());
  b.setLow(2, -0.1);
  b.setHigh(2, 0.75);
  b.setLow(3, -0.2);
  b.setHigh(3, 0.2);
  space->setBounds(b);
  // No si->setup(): the checkers only need satisfiesBounds(), which works on the bare space.
  return std::make_shared<ob::SpaceInformation>(space);
}

ob::SpaceInformationPtr se2Space(const kinonav::OccupancyGrid& g) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, g.originX());
  b.setHigh(0, g.originX() + g.widthMeters());
  b.setLow(1, g.originY());
  b.setHigh(1, g.originY() + g.heightMeters());
  space->setBounds(b);
  // No si->setup(): the checkers only need satisfiesBounds(), which works on the bare space.
  return std::make_shared<ob::SpaceInformation>(space);
}

void BM_CollisionDoubleIntegratorValidity(benchmark::State& state) {
  const MapFixture* f = fixture(static_cast<int>(state.range(0)));
  if (!f) return state.SkipWithError("shared maps not found");
  auto si = doubleIntegratorSpace(f->costmap->grid());
  const kinonav::DoubleIntegratorValidityChecker checker(si, f->costmap, {kinonav::costs::kInscribed, 0.75});
  std::vector<ob::State*> states;
  for (const Pose& p : f->poses) {
    ob::State* s = si->allocState();
    double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = p.x, v[1] = p.y, v[2] = 0.5 * p.vx, v[3] = 0.25 * p.vy;
    states.push_back(s);
  }
  std::size_t k = 0, valid = 0, total = 0;
  for (auto _ : state) {
    const bool ok = checker.isValid(states[k]);
    benchmark::DoNotOptimize(ok);
    valid += ok;
    ++total;
    k = (k + 1) % states.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(total));
  state.counters["valid_share"] = total ? double(valid) / total : 0.0;
  for (ob::State* s : states) si->freeState(s);
}

void se2Validity(benchmark::State& state, bool fastPath) {
  const MapFixture* f = fixture(static_cast<int>(state.range(0)));
  if (!f) return state.SkipWithError("shared maps not found");
  auto si = se2Space(f->costmap->grid());
  // Each benchmark thread shares one checker, as planners' threads would.
  const auto& footprint = fastPath ? f->fast : f->slow;
  const kinonav::SE2ValidityChecker checker(si, footprint);
  std::vector<ob::State*> states;
  for (const Pose& p : f->poses) {
    ob::State* s = si->allocState();
    s->as<ob::SE2StateSpace::StateType>()->setXY(p.x, p.y);
    s->as<ob::SE2StateSpace::StateType>()->setYaw(p.yaw);
    states.push_back(s);
  }
  const kinonav::FootprintCheckerStats before = footprint->stats();
  std::size_t k = static_cast<std::size_t>(state.thread_index()) * 997, valid = 0, total = 0;
  for (auto _ : state) {
    const bool ok = checker.isValid(states[k % states.size()]);
    benchmark::DoNotOptimize(ok);
    valid += ok;
    ++total;
    ++k;
  }
  state.SetItemsProcessed(static_cast<int64_t>(total));
  state.counters["valid_share"] = benchmark::Counter(total ? double(valid) / total : 0.0, benchmark::Counter::kAvgThreads);
  if (state.thread_index() == 0) {
    const kinonav::FootprintCheckerStats after = footprint->stats();
    const double queries = double(after.queries - before.queries);
    const double decided = double((after.out_of_map - before.out_of_map) + (after.fast_free - before.fast_free) +
                                  (after.fast_collision - before.fast_collision));
    state.counters["fast_share"] = queries > 0 ? decided / queries : 0.0;
  }
  for (ob::State* s : states) si->freeState(s);
}

void BM_CollisionSE2Validity(benchmark::State& state) { se2Validity(state, true); }
void BM_CollisionSE2ValidityNoFastPath(benchmark::State& state) { se2Validity(state, false); }

void BM_CollisionSignedDistance(benchmark::State& state) {
  const MapFixture* f = fixture(static_cast<int>(state.range(0)));
  if (!f) return state.SkipWithError("shared maps not found");
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose& p = f->poses[k];
    benchmark::DoNotOptimize(f->fast->signedDistance(p.x, p.y, p.yaw));
    k = (k + 1) % f->poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CollisionClearanceCapped(benchmark::State& state) {
  const MapFixture* f = fixture(static_cast<int>(state.range(0)));
  if (!f) return state.SkipWithError("shared maps not found");
  const double cap = state.range(1) / 100.0;
  std::size_t k = 0;
  for (auto _ : state) {
    const Pose& p = f->poses[k];
    benchmark::DoNotOptimize(f->fast->clearance(p.x, p.y, p.yaw, cap));
    k = (k + 1) % f->poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_CollisionBuildChecker(benchmark::State& state) {
  const MapFixture* f = fixture(static_cast<int>(state.range(0)));
  if (!f) return state.SkipWithError("shared maps not found");
  std::size_t boxes = 0;
  for (auto _ : state) {
    kinonav::FootprintChecker checker(*f->costmap, f->robot);
    boxes = checker.obstacleBoxCount();
    benchmark::DoNotOptimize(boxes);
  }
  const auto& g = f->costmap->grid();
  state.counters["boxes"] = double(boxes);
  state.counters["obstacle_cells"] = double(g.count(kinonav::CellState::Occupied) + g.count(kinonav::CellState::Unknown));
}

// Argument 0: tb3_sandbox, 1: willow-full.
BENCHMARK(BM_CollisionDoubleIntegratorValidity)->Arg(0)->Arg(1);
BENCHMARK(BM_CollisionSE2Validity)->Arg(0)->Arg(1);
BENCHMARK(BM_CollisionSE2Validity)->Arg(0)->Threads(2)->UseRealTime();
BENCHMARK(BM_CollisionSE2ValidityNoFastPath)->Arg(0)->Arg(1);
BENCHMARK(BM_CollisionSignedDistance)->Arg(0)->Arg(1);
BENCHMARK(BM_CollisionClearanceCapped)->Args({0, 50})->Args({1, 50});
BENCHMARK(BM_CollisionBuildChecker)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
