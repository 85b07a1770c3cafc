// Randomized property tests of the planners we ship, on the real maps of ../shared/maps.
//
// Seeded start/goal queries (same component of the traversable cells), planned the way the CLI and
// the benchmark harness plan them (registry allocation, makeControlSetup / makeGeometricSetup,
// trapezoidal time parameterization for geometric paths). Every returned trajectory is checked,
// sample by sample at most a quarter cell apart, independently of the planners' own checks:
//   - the hard constraint of the front end: the centre's cell cost is below 253 ("inscribed");
//   - an exact FCL check (FootprintChecker) of the disc the hard constraint guarantees: a centre
//     in a cell of cost < 253 is farther than l1 - sqrt(2) res from every obstacle square
//     (FootprintChecker.h: D(p) >= d(c) - e - h), less half the planner's unchecked spacing and,
//     for timed geometric paths, the corner blend's deviation;
//   - the robot's limits: |v| <= max_vel_x, per-axis |a| <= acc_lim_x (control) or total
//     |a| <= acc_lim_x (time parameterization at acc_lim_x / sqrt(2) tangential and lateral);
//   - start and goal: the first sample is the start, the last is within the goal tolerances;
//   - continuity: no jump larger than the speed limit allows between consecutive samples.
// Planning under a time limit returns within the limit plus a bound (worst overshoot recorded),
// and the same seed gives the same trajectory.
//
// Default run: a few queries per map (well under a minute). KINONAV_PROPERTY_SWEEP=1 (the CTest
// entry planning.property_sweep, label 'long') runs more maps and queries.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryMetrics.h"
#include "kinonav/robot/RobotModel.h"

#include "TestSupport.h"

#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kinonav {
namespace {

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

#if defined(__SANITIZE_ADDRESS__)
constexpr int kSanitizerDivisor = 3;  // the same properties on fewer queries under ASan
#else
constexpr int kSanitizerDivisor = 1;
#endif

bool sweep() {
  const char* v = std::getenv("KINONAV_PROPERTY_SWEEP");
  return v != nullptr && std::string(v) != "" && std::string(v) != "0";
}

/// Queries per map: the default count, more in the sweep, fewer under a sanitizer (at least 1).
int queries(int normal, int inSweep) { return std::max(1, (sweep() ? inSweep : normal) / kSanitizerDivisor); }

std::vector<std::string> mapFiles() {
  std::vector<std::string> maps = {"ros/tb3_sandbox.yaml", "ros/map_circular.yaml", "ros/smoothers_world.yaml",
                                   "ros/depot.yaml", "ros/willow-full-0.05.yaml"};
  if (sweep()) {
    maps.push_back("ros/warehouse.yaml");
    maps.push_back("ros/lse_arena.yaml");
    maps.push_back("ros/100by100_10.yaml");
  }
  return maps;
}

const RobotModel& robot() {
  static const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  return r;
}

constexpr double kGoalTolerance = 0.1;          // ControlSetup / GeometricSetup default [m]
constexpr double kVelocityTolerance = 0.1;      // [m/s]
constexpr double kCornerDeviation = 0.05;       // TimeParameterizationOptions default [m]
constexpr double kEps = 1e-9;

/// A real map with its costmap, an exact disc checker per disc radius, the real footprint's
/// checker, and the 4-connected components of its traversable cells (cost < 253).
struct RealMap {
  std::string name;
  std::shared_ptr<const Costmap> costmap;
  std::unique_ptr<FootprintChecker> footprint;
  std::vector<int> labels;
  std::vector<std::size_t> componentSize;
  mutable std::map<double, std::unique_ptr<FootprintChecker>> discs;

  double resolution() const { return costmap->resolution(); }
  int label(int cx, int cy) const {
    const auto& g = costmap->grid();
    if (cx < 0 || cy < 0 || cx >= g.width() || cy >= g.height()) return -1;
    return labels[static_cast<std::size_t>(cy) * g.width() + cx];
  }
  const FootprintChecker& disc(double radius) const {
    auto& c = discs[radius];
    if (!c) {
      RobotModel r = robot();
      r.footprint.clear();
      r.footprint_radius = radius;
      c = std::make_unique<FootprintChecker>(*costmap, r);
    }
    return *c;
  }
};

std::unique_ptr<RealMap> loadRealMap(const std::string& file) {
  auto m = std::make_unique<RealMap>();
  m->name = file;
  m->costmap = std::make_shared<Costmap>(loadMap(test::sharedMapsDir() + "/" + file), robot(), CostmapParams{});
  m->footprint = std::make_unique<FootprintChecker>(*m->costmap, robot());
  const auto& g = m->costmap->grid();
  m->labels.assign(static_cast<std::size_t>(g.width()) * g.height(), -1);
  int next = 0;
  std::deque<std::pair<int, int>> queue;
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) {
      if (m->label(cx, cy) != -1 || m->costmap->cellCost(cx, cy) >= costs::kInscribed) continue;
      std::size_t size = 0;
      m->labels[static_cast<std::size_t>(cy) * g.width() + cx] = next;
      queue.emplace_back(cx, cy);
      while (!queue.empty()) {
        const auto [x, y] = queue.front();
        queue.pop_front();
        ++size;
        const int nx[4] = {x + 1, x - 1, x, x};
        const int ny[4] = {y, y, y + 1, y - 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < 0 || ny[k] < 0 || nx[k] >= g.width() || ny[k] >= g.height()) continue;
          int& l = m->labels[static_cast<std::size_t>(ny[k]) * g.width() + nx[k]];
          if (l != -1 || m->costmap->cellCost(nx[k], ny[k]) >= costs::kInscribed) continue;
          l = next;
          queue.emplace_back(nx[k], ny[k]);
        }
      }
      m->componentSize.push_back(size);
      ++next;
    }
  return m;
}

/// Maps are loaded once per process (the costmap of willow takes a moment).
const RealMap& realMap(const std::string& file) {
  static std::map<std::string, std::unique_ptr<RealMap>> cache;
  auto& m = cache[file];
  if (!m) m = loadRealMap(file);
  return *m;
}

struct Query {
  double sx = 0, sy = 0, gx = 0, gy = 0;
  std::string describe(const std::string& map) const {
    std::ostringstream s;
    s << map << " (" << sx << ", " << sy << ") -> (" << gx << ", " << gy << ")";
    return s.str();
  }
};

/// \p count queries with the seed: start and goal at cell centres of one component, each at least
/// 0.3 m from the nearest obstacle, [minDistance, maxDistance] apart. Cells are drawn uniformly, so
/// large components get most queries.
std::vector<Query> sampleQueries(const RealMap& m, std::uint64_t seed, int count, double minDistance,
                                 double maxDistance) {
  std::mt19937_64 rng(seed);
  const auto& g = m.costmap->grid();
  std::uniform_int_distribution<int> ux(0, g.width() - 1), uy(0, g.height() - 1);
  const auto drawCell = [&](int component, int& cx, int& cy) {
    for (int attempt = 0; attempt < 200000; ++attempt) {
      cx = ux(rng);
      cy = uy(rng);
      const int l = m.label(cx, cy);
      if (l < 0 || (component >= 0 && l != component)) continue;
      if (m.costmap->distanceField().distance(g.cellCenter(cx, cy).x(), g.cellCenter(cx, cy).y()) < 0.3) continue;
      return true;
    }
    return false;
  };
  std::vector<Query> out;
  for (int attempt = 0; static_cast<int>(out.size()) < count && attempt < 20 * count; ++attempt) {
    int ax, ay;
    if (!drawCell(-1, ax, ay)) break;
    const Eigen::Vector2d a = g.cellCenter(ax, ay);
    for (int inner = 0; inner < 200; ++inner) {
      int bx, by;
      if (!drawCell(m.label(ax, ay), bx, by)) break;
      const Eigen::Vector2d b = g.cellCenter(bx, by);
      const double d = (b - a).norm();
      if (d < minDistance || d > maxDistance) continue;
      out.push_back({a.x(), a.y(), b.x(), b.y()});
      break;
    }
  }
  return out;
}

/// What a planner's trajectory must satisfy, and what it may deviate by.
struct Expectations {
  bool centreConstraint = true;  ///< every sample's cell cost < 253 (the hard constraint, strictly)
  /// Unchecked travel of the planner between two of its own collision checks, in cells and in
  /// metres, and the geometric deviation added after planning (corner blends) [m]: they shrink
  /// the exact disc.
  double uncheckedCells = 1.0;
  double uncheckedMeters = 0.0;
  double addedDeviation = 0.0;
  bool perAxisAcceleration = true;  ///< control: per-axis |a| <= acc_lim_x; timed: total |a| <= acc_lim_x
};

/// Tallies over all trajectories of one planner, printed at the end of each test.
struct Tally {
  int queries = 0, exact = 0, approximate = 0;
  long checks = 0;
  long footprintContacts = 0;  ///< real (rectangular) footprint facing the sample's yaw: reported only
  int trajectoriesWithFootprintContact = 0;
  double worstSpeedMargin = -1e9, worstAccelerationMargin = -1e9;  ///< max(value - limit)
  double leastDiscRadius = 1e9;
  std::string summary(const std::string& planner) const {
    std::ostringstream s;
    s << "[ property ] " << planner << ": " << queries << " queries, " << exact << " exact, " << approximate
      << " approximate, " << checks << " pose checks; worst |v| - limit " << worstSpeedMargin << ", worst |a| - limit "
      << worstAccelerationMargin << "; exact disc r >= " << leastDiscRadius << " m; real footprint touched in "
      << trajectoriesWithFootprintContact << " trajectories (" << footprintContacts << " poses, not a front-end guarantee)";
    return s.str();
  }
};

void checkTrajectory(const Trajectory& t, const RealMap& m, const Query& q, const Expectations& e, Tally& tally,
                     const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_GE(t.size(), 2u);
  const RobotModel& r = robot();
  const double vmax = r.max_vel_x, amax = r.acc_lim_x;
  const double res = m.resolution();
  const double discRadius = m.costmap->l1() - std::sqrt(2.0) * res - 0.5 * (e.uncheckedCells * res + e.uncheckedMeters) - e.addedDeviation;
  ASSERT_GT(discRadius, 0.0) << "map too coarse for the exact disc check";
  tally.leastDiscRadius = std::min(tally.leastDiscRadius, discRadius);
  const FootprintChecker& disc = m.disc(discRadius);

  const TrajectorySample& first = t.front();
  EXPECT_NEAR(first.x, q.sx, 1e-6);
  EXPECT_NEAR(first.y, q.sy, 1e-6);
  const TrajectorySample& last = t.back();
  EXPECT_LE(std::hypot(last.x - q.gx, last.y - q.gy), kGoalTolerance + 1e-6);
  EXPECT_LE(std::hypot(last.vx, last.vy), kVelocityTolerance + 1e-6);

  double sinceCheck = 1e9;  // check the first sample
  long contacts = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const TrajectorySample& s = t.samples()[i];
    ASSERT_TRUE(std::isfinite(s.x) && std::isfinite(s.y) && std::isfinite(s.vx) && std::isfinite(s.vy) &&
                std::isfinite(s.ax) && std::isfinite(s.ay) && std::isfinite(s.yaw))
        << "sample " << i;
    const double speed = std::hypot(s.vx, s.vy);
    const double accel = e.perAxisAcceleration ? std::max(std::fabs(s.ax), std::fabs(s.ay)) : std::hypot(s.ax, s.ay);
    tally.worstSpeedMargin = std::max(tally.worstSpeedMargin, speed - vmax);
    tally.worstAccelerationMargin = std::max(tally.worstAccelerationMargin, accel - amax);
    ASSERT_LE(speed, vmax + 1e-9) << "speed at t = " << s.t;
    ASSERT_LE(accel, amax + 1e-9) << "acceleration at t = " << s.t;
    if (i > 0) {
      const TrajectorySample& p = t.samples()[i - 1];
      ASSERT_GT(s.t, p.t);
      const double step = std::hypot(s.x - p.x, s.y - p.y);
      ASSERT_LE(step, vmax * (s.t - p.t) + 1e-9) << "jump at t = " << s.t;
      sinceCheck += step;
    }
    if (sinceCheck < 0.25 * res && i + 1 < t.size()) continue;
    sinceCheck = 0.0;
    ++tally.checks;
    if (e.centreConstraint) {
      ASSERT_LT(m.costmap->cost(s.x, s.y), costs::kInscribed) << "centre in an inscribed cell at t = " << s.t << " ("
                                                             << s.x << ", " << s.y << ")";
    }
    ASSERT_FALSE(disc.inCollision(s.x, s.y, 0.0))
        << "disc of " << discRadius << " m collides at t = " << s.t << " (" << s.x << ", " << s.y << ")";
    if (m.footprint->inCollision(s.x, s.y, s.yaw)) ++contacts;
  }
  tally.footprintContacts += contacts;
  if (contacts > 0) ++tally.trajectoriesWithFootprintContact;
}

SpeedLimits timedLimits() {
  // As the benchmark harness: tangential and lateral at acc_lim_x / sqrt(2), so |a| <= acc_lim_x.
  SpeedLimits l;
  l.max_speed = robot().max_vel_x;
  l.max_acceleration = robot().acc_lim_x / std::sqrt(2.0);
  l.max_lateral_acceleration = robot().acc_lim_x / std::sqrt(2.0);
  return l;
}

/// One planning run's outcome.
struct Outcome {
  ob::PlannerStatus status;
  double seconds = 0.0;
  Trajectory trajectory;  ///< executed trajectory when exact
};

/// A control planner from the registry on makeControlSetup's problem (the CLI's `plan`).
Outcome planControl(const RealMap& m, const Query& q, const std::string& planner, const ob::PlannerTerminationCondition& ptc,
                    const ControlSetupParams& params = {}) {
  const ControlSetup setup = makeControlSetup(m.costmap, robot(), params);
  setup.setStartAndGoal(q.sx, q.sy, 0.0, 0.0, q.gx, q.gy, kGoalTolerance, kVelocityTolerance);
  ob::PlannerPtr p = PlannerRegistry::instance().allocate(planner, setup.simple->getSpaceInformation());
  setup.simple->setPlanner(p);
  Outcome o;
  const auto t0 = Clock::now();
  o.status = setup.simple->solve(ptc);
  o.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (setup.simple->haveExactSolutionPath()) o.trajectory = controlPathTrajectory(setup.simple->getSolutionPath(), 1e-3);
  return o;
}

/// A geometric planner from the registry in the plane, its path timed (the benchmark harness).
Outcome planGeometric(const RealMap& m, const Query& q, const std::string& planner,
                      const ob::PlannerTerminationCondition& ptc) {
  const GeometricSetup setup = makeGeometricSetup(m.costmap, robot());
  setup.setStartAndGoal(q.sx, q.sy, 0.0, q.gx, q.gy, 0.0, kGoalTolerance);
  ob::PlannerPtr p = PlannerRegistry::instance().allocate(planner, setup.simple->getSpaceInformation());
  setup.simple->setPlanner(p);
  Outcome o;
  const auto t0 = Clock::now();
  o.status = setup.simple->solve(ptc);
  o.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (setup.simple->haveExactSolutionPath()) {
    TimeParameterizationOptions tpo;
    tpo.max_corner_deviation = kCornerDeviation;
    tpo.sample_period = 1e-3;
    o.trajectory = geometricPathTrajectory(setup.simple->getSolutionPath(), timedLimits(), tpo);
  }
  return o;
}

bool sameTrajectory(const Trajectory& a, const Trajectory& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const TrajectorySample &x = a.samples()[i], &y = b.samples()[i];
    if (x.t != y.t || x.x != y.x || x.y != y.y || x.vx != y.vx || x.vy != y.vy || x.ax != y.ax || x.ay != y.ay)
      return false;
  }
  return true;
}

class PlannerProperties : public ::testing::Test {
protected:
  void SetUp() override {
    KINONAV_REQUIRE_SHARED_MAPS();
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  }
  void TearDown() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }

  /// Plans every query with \p plan and checks what comes back; the same query is planned twice
  /// for the first \p repeat queries of each map (determinism). Returns the tally.
  template <typename Plan>
  Tally runQueries(const std::string& planner, int perMap, double minDistance, double maxDistance, std::uint64_t seed,
                   const Expectations& e, int repeat, const Plan& plan, int& deterministicRepeats) {
    Tally tally;
    for (const std::string& file : mapFiles()) {
      const RealMap& m = realMap(file);
      const std::vector<Query> qs = sampleQueries(m, seed, perMap, minDistance, maxDistance);
      EXPECT_EQ(static_cast<int>(qs.size()), perMap) << file << ": not enough reachable pairs";
      // The sampler itself is seeded: the same seed, the same queries.
      const std::vector<Query> again = sampleQueries(m, seed, perMap, minDistance, maxDistance);
      for (std::size_t k = 0; k < qs.size() && k < again.size(); ++k)
        EXPECT_TRUE(qs[k].sx == again[k].sx && qs[k].sy == again[k].sy && qs[k].gx == again[k].gx &&
                    qs[k].gy == again[k].gy);
      for (std::size_t k = 0; k < qs.size(); ++k) {
        const std::string what = planner + " on " + qs[k].describe(file);
        const Outcome o = plan(m, qs[k], static_cast<unsigned>(k));
        ++tally.queries;
        if (ob::PlannerStatus::StatusType(o.status) == ob::PlannerStatus::EXACT_SOLUTION) {
          ++tally.exact;
          checkTrajectory(o.trajectory, m, qs[k], e, tally, what);
          if (static_cast<int>(k) < repeat) {
            const Outcome o2 = plan(m, qs[k], static_cast<unsigned>(k));
            EXPECT_EQ(ob::PlannerStatus::StatusType(o2.status), ob::PlannerStatus::StatusType(o.status)) << what;
            EXPECT_TRUE(sameTrajectory(o.trajectory, o2.trajectory)) << what << ": a second run differs";
            ++deterministicRepeats;
          }
        } else if (ob::PlannerStatus::StatusType(o.status) == ob::PlannerStatus::APPROXIMATE_SOLUTION) {
          ++tally.approximate;
          std::cout << "[ property ] " << what << ": approximate after " << o.seconds << " s\n";
        }
        if (HasFatalFailure()) return tally;
      }
    }
    std::cout << tally.summary(planner) << "\n";
    RecordProperty(planner + "_queries", tally.queries);
    RecordProperty(planner + "_exact", tally.exact);
    return tally;
  }
};

TEST_F(PlannerProperties, KinodynamicAStarTrajectoriesAreValidAndDeterministic) {
  Expectations e;  // collision checks every costmap cell of travel (the problem's collision resolution)
  // Checks at most one cell apart (the condition after eq. 14) do not stop the chord between two
  // of them from clipping an inscribed cell's corner; the exact disc check covers that travel.
  e.centreConstraint = false;
  int repeats = 0;
  const Tally tally = runQueries(
      "kinodynamic_astar", queries(8, 40), 1.0, 15.0, 11, e, 2,
      [&](const RealMap& m, const Query& q, unsigned) {
        return planControl(m, q, "kinodynamic_astar", ob::timedPlannerTerminationCondition(10.0));
      },
      repeats);
  // The queries are reachable and short: Kinodynamic A* solves (nearly) all of them.
  EXPECT_GE(tally.exact, tally.queries * 9 / 10);
  EXPECT_GT(repeats, 0);
}

TEST_F(PlannerProperties, GridAStarTimedTrajectoriesAreValidAndDeterministic) {
  Expectations e;
  e.perAxisAcceleration = false;
  int repeats = 0;
  const Tally tally = runQueries(
      "grid_astar", queries(8, 40), 1.0, 25.0, 12, e, 2,
      [&](const RealMap& m, const Query& q, unsigned) {
        // Segments between cell centres stay in traversable cells and the blends in their corner's
        // cell (TimeParameterization), so the strict centre constraint holds at any sampling.
        return planGeometric(m, q, "grid_astar", ob::timedPlannerTerminationCondition(10.0));
      },
      repeats);
  EXPECT_EQ(tally.exact, tally.queries);  // complete: every reachable query is solved
  EXPECT_GT(repeats, 0);
}

TEST_F(PlannerProperties, OmplSstThroughTheRegistryIsValidAndSeeded) {
  // OMPL's SST as `kinonav plan --planner sst` runs it (ControlSetupParams defaults). It checks
  // validity at each propagation step: max_vel_x * propagation_step of unchecked travel.
  const ControlSetupParams params;
  Expectations e;
  e.centreConstraint = false;  // between two propagation steps the centre may clip an inscribed cell
  e.uncheckedCells = 0.0;
  e.uncheckedMeters = robot().max_vel_x * params.propagation_step;
  int repeats = 0;
  const Tally tally = runQueries(
      "sst", queries(2, 8), 1.0, 4.0, 13, e, 1,
      [&](const RealMap& m, const Query& q, unsigned k) {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // setSeed complains that sampling has started
        ompl::RNG::setSeed(1000 + k);
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ob::IterationTerminationCondition iterations(20000);
        return planControl(m, q, "sst", iterations, params);
      },
      repeats);
  EXPECT_GT(tally.exact, 0);
  EXPECT_GT(repeats, 0);
}

TEST_F(PlannerProperties, OmplRrtStarThroughTheRegistryIsValidAndSeeded) {
  Expectations e;
  e.centreConstraint = false;  // the blended corners of the timed path may clip inscribed cells
  e.addedDeviation = kCornerDeviation;  // makeGeometricSetup: longest unchecked segment = one cell
  e.perAxisAcceleration = false;
  int repeats = 0;
  const Tally tally = runQueries(
      "rrtstar", queries(3, 12), 1.0, 8.0, 14, e, 1,
      [&](const RealMap& m, const Query& q, unsigned k) {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(2000 + k);
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        ob::IterationTerminationCondition iterations(3000);
        return planGeometric(m, q, "rrtstar", iterations);
      },
      repeats);
  EXPECT_GT(tally.exact, 0);
  EXPECT_GT(repeats, 0);
}

/// A start and a goal that cannot reach each other (the clearest cells of the two largest
/// components, when the second has at least 100 cells), else the farthest pair found.
Query hardQuery(const RealMap& m) {
  const auto& g = m.costmap->grid();
  std::vector<int> order(m.componentSize.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return m.componentSize[a] > m.componentSize[b]; });
  const auto clearestCell = [&](int component, double& x, double& y) {
    double best = -1.0;
    for (int cy = 0; cy < g.height(); ++cy)
      for (int cx = 0; cx < g.width(); ++cx) {
        if (m.label(cx, cy) != component) continue;
        const Eigen::Vector2d c = g.cellCenter(cx, cy);
        const double d = m.costmap->distanceField().distance(c.x(), c.y());
        if (d > best) best = d, x = c.x(), y = c.y();
      }
  };
  Query q;
  if (order.size() > 1 && m.componentSize[order[1]] >= 100) {
    clearestCell(order[0], q.sx, q.sy);
    clearestCell(order[1], q.gx, q.gy);
  } else {
    double farthest = -1.0;
    for (const Query& c : sampleQueries(m, 99, 50, 0.0, 1e9))
      if (std::hypot(c.gx - c.sx, c.gy - c.sy) > farthest) farthest = std::hypot(c.gx - c.sx, c.gy - c.sy), q = c;
  }
  return q;
}

TEST_F(PlannerProperties, TimeLimitsAreHonouredWithinABound) {
  // Hard queries (unreachable goal, else far apart) with short limits: solve() returns within the
  // limit plus a bound. The bound is generous (machines are shared and sanitizers slow); the worst
  // overshoot is printed and recorded.
  const double bound = 1.0;
  double worst = -1.0;
  std::string worstWhat;
  int runs = 0;
  for (const std::string& file : mapFiles()) {
    const RealMap& m = realMap(file);
    const Query q = hardQuery(m);
    ASSERT_LT(m.costmap->cost(q.sx, q.sy), costs::kInscribed) << q.describe(file);
    ASSERT_LT(m.costmap->cost(q.gx, q.gy), costs::kInscribed) << q.describe(file);
    for (double limit : {0.02, 0.2}) {
      for (const char* planner : {"kinodynamic_astar", "sst"}) {
        const Outcome o = planControl(m, q, planner, ob::timedPlannerTerminationCondition(limit));
        const double over = o.seconds - limit;
        if (over > worst) worst = over, worstWhat = std::string(planner) + " on " + q.describe(file);
        EXPECT_LE(o.seconds, limit + bound) << planner << " on " << q.describe(file) << " limit " << limit;
        ++runs;
      }
      for (const char* planner : {"grid_astar", "rrtstar"}) {
        const Outcome o = planGeometric(m, q, planner, ob::timedPlannerTerminationCondition(limit));
        const double over = o.seconds - limit;
        if (over > worst) worst = over, worstWhat = std::string(planner) + " on " + q.describe(file);
        EXPECT_LE(o.seconds, limit + bound) << planner << " on " << q.describe(file) << " limit " << limit;
        ++runs;
      }
    }
  }
  std::cout << "[ property ] time limits: " << runs << " runs, worst overshoot " << worst * 1e3 << " ms (" << worstWhat
            << ")\n";
  RecordProperty("worst_overshoot_ms", static_cast<int>(std::lround(worst * 1e3)));
}

TEST_F(PlannerProperties, KinodynamicAStarHeuristicAtTheStartIsBelowTheLambdaOneCost) {
  // Admissibility on the real maps, both planning models: with lambda = 1 the first expansion's f
  // is h(start) (the obstacle-aware grids, the OBVP and the omni bounds together) and no solution
  // found costs less than it; short queries, so that the lambda = 1 search ends.
  int exact = 0, queriesRun = 0;
  std::mt19937 yawRng(3);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  for (const PlanningModel model : {PlanningModel::Isotropic, PlanningModel::Omni})
    for (const std::string& file : mapFiles()) {
      const RealMap& m = realMap(file);
      ControlSetupParams params;
      params.model = model;
      const ControlSetup setup = makeControlSetup(m.costmap, robot(), params);
      for (const Query& q : sampleQueries(m, 29, queries(2, 10), 3.0, 9.0)) {
        ControlQuery cq;
        cq.start_x = q.sx, cq.start_y = q.sy, cq.goal_x = q.gx, cq.goal_y = q.gy;
        cq.start_yaw = yaw(yawRng), cq.goal_yaw = yaw(yawRng);
        setup.setQuery(cq);
        auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
        planner->setLambdaHeuristic(1.0);
        planner->setMaxExpansions(400000);
        double h0 = -1.0;
        planner->setExpansionCallback([&h0](const double*, double, double f) {
          if (h0 < 0.0) h0 = f;
        });
        planner->setProblemDefinition(setup.simple->getProblemDefinition());
        ++queriesRun;
        if (planner->solve(ob::timedPlannerTerminationCondition(20.0)) != ob::PlannerStatus::EXACT_SOLUTION) continue;
        ++exact;
        const double cost = planner->lastStatistics().solutionCost;
        EXPECT_GT(h0, 0.0);
        EXPECT_LE(h0, cost + 1e-9) << (model == PlanningModel::Omni ? "omni " : "isotropic ") << q.describe(file)
                                   << ": h(start) " << h0 << ", lambda = 1 cost " << cost;
      }
    }
  EXPECT_GE(exact, queriesRun * 3 / 4);
}

}  // namespace
}  // namespace kinonav
