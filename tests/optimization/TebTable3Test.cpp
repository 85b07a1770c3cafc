// Paper Table III / Fig. 7: three parallel via points along a wall; at each the robot faces the
// object in front of it and holds still for 2 s. Total time with the omnidirectional model against
// the non-omnidirectional (diff-drive) model. Prints the table (benchmarks/results/teb_table3.md):
//   ./build/tests/test_optimization --gtest_filter='TebTable3*'

#include "TebTestSupport.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>

namespace kinonav::test {
namespace {

// The scene: a 7 m x 5 m room (0.05 m cells) whose top wall carries three 0.4 m x 0.4 m objects,
// 1.4 m apart. The via points stand 0.5 m in front of them, facing them (+y): the robot's front is
// then 0.2 m from the object.
struct Scene {
  OccupancyGrid grid = freeGrid(7.0, 5.0);
  std::vector<ViaPoint> via;
  double sx = 0.8, sy = 1.0, syaw = 0.0;
  Scene() {
    fillBox(grid, 0.0, 4.6, 7.0, 5.0);  // the wall
    for (int k = 0; k < 3; ++k) {
      const double x = 2.0 + 1.4 * k;
      fillBox(grid, x - 0.2, 4.2, x + 0.2, 4.6);  // an object against it
      ViaPoint v;
      v.x = x, v.y = 3.7, v.yaw = M_PI / 2, v.dwell = 2.0;
      via.push_back(v);
    }
  }
};

struct Legs {
  std::vector<double> arrive, leave;  // per via point
  double total = 0.0;
};

// When the band reaches each via point and when it leaves it (after the dwell).
Legs legsOf(const TimedElasticBand& band, const std::vector<ViaPoint>& via) {
  Legs legs;
  const auto t = band.times();
  for (std::size_t k = 0; k < via.size(); ++k) {
    double arrive = -1.0, leave = -1.0;
    for (std::size_t i = 0; i < band.poseCount(); ++i)
      if (band.viaIndex(i) == static_cast<int>(k)) {
        if (arrive < 0.0) arrive = t[i];
        leave = t[i];
      }
    legs.arrive.push_back(arrive);
    legs.leave.push_back(leave);
  }
  legs.total = band.duration();
  return legs;
}

TEST(TebTable3, OmnidirectionalAgainstNonOmnidirectional) {
  const Scene scene;
  const RobotModel robot = jueyingMini();
  const Costmap costmap(scene.grid, robot);
  // The global path: straight lines from the start through the three via points (untimed, as a
  // geometric planner gives it).
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 7.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([](const ompl::base::State*) { return true; });
  si->setup();
  ompl::geometric::PathGeometric path(si);
  ompl::base::ScopedState<> s(space);
  s[0] = scene.sx, s[1] = scene.sy;
  path.append(s.get());
  for (const auto& v : scene.via) {
    s[0] = v.x, s[1] = v.y;
    path.append(s.get());
  }
  TebTask task;
  task.via_points = scene.via;
  task.start_yaw = scene.syaw;

  TebConfig config;
  config.time_budget = 0.0;  // offline post-optimisation: no deadline
  config.no_outer_iterations = 6;
  config.no_inner_iterations = 15;
  // The paper's yaw energy term (sec. IV), weighted for this experiment: turning away from the wall
  // and back on the way to the next point lets the band use the faster forward axis (0.75 against
  // 0.2 m/s), and at the default weight (0.1) a converged band does (0.9 rad, 25.0 s). Only the
  // solver's damping kept it side-stepping before (benchmarks/results/teb_table3.md).
  config.weight_yaw_change = 5.0;
  Legs result[2];
  double maxYawChangeBetween[2] = {0.0, 0.0};
  for (int m = 0; m < 2; ++m) {
    config.model = m == 0 ? TebModel::Omni : TebModel::Diff;
    TebOptimizer teb(robot, config);
    teb.setCostmap(costmap);
    teb.optimize(path, task);
    const TebReport& rep = teb.report();
    SCOPED_TRACE(rep.summary());
    std::cout << (m == 0 ? "omni: " : "diff: ") << rep.summary();
    result[m] = legsOf(teb.band(), scene.via);
    // Every limit, the footprint, and each dwell held at its via pose. (The diff model's lateral
    // slip, against a limit of 0, is soft: its weight keeps it below 1 % of max_vel_x.)
    for (const LimitCheck& l : rep.limits) {
      if (l.name == "diff_lateral") {
        EXPECT_LE(l.peak, 0.01 * robot.max_vel_x);
      } else {
        EXPECT_LE(l.relativeExcess(), 1e-6) << l.name;
      }
    }
    EXPECT_TRUE(rep.clearance.collisionFree());
    for (std::size_t k = 0; k < scene.via.size(); ++k) {
      EXPECT_GE(result[m].leave[k] - result[m].arrive[k], 2.0 - 1e-9) << "via " << k;
    }
    // Between the via points: how far the heading swings away from facing the wall.
    const Trajectory dense = teb.resampled(0.05);
    for (const auto& q : dense.samples())
      if (q.t > result[m].leave[0] && q.t < result[m].arrive[2])
        maxYawChangeBetween[m] = std::max(maxYawChangeBetween[m], std::fabs(angleDifference(q.yaw, M_PI / 2)));
  }

  std::printf("\n| | Omnidirectional | Non-omnidirectional |\n|---|---|---|\n");
  const char* rows[3] = {"To first via point", "To second via point", "To third via point"};
  for (int k = 0; k < 3; ++k) {
    const double o = result[0].leave[k] - (k == 0 ? 0.0 : result[0].leave[k - 1]);
    const double d = result[1].leave[k] - (k == 0 ? 0.0 : result[1].leave[k - 1]);
    std::printf("| %s | %.1f s | %.1f s |\n", rows[k], o, d);
  }
  std::printf("| Total time | %.1f s | %.1f s |\n", result[0].leave[2], result[1].leave[2]);
  std::printf("| Max heading change between the via points | %.2f rad | %.2f rad |\n\n", maxYawChangeBetween[0],
              maxYawChangeBetween[1]);
  // The paper's finding: side-shifting between the parallel points makes the omni model faster.
  EXPECT_LT(result[0].leave[2], result[1].leave[2]);
  EXPECT_LT(maxYawChangeBetween[0], 0.2);  // strafes, keeps facing the wall
  EXPECT_GT(maxYawChangeBetween[1], 1.2);  // turns to drive along the wall
}

}  // namespace
}  // namespace kinonav::test
