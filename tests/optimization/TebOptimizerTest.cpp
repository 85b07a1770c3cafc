#include "TebTestSupport.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <gtest/gtest.h>

#include <iostream>

namespace kinonav::test {
namespace {

std::vector<Eigen::Vector3d> straightPoses(double x0, double y0, double x1, double y1, double yaw, double step = 0.05) {
  const double L = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(L / step)));
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i <= n; ++i) poses.emplace_back(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n, yaw);
  return poses;
}

TEST(TebOptimizer, StraightLineForward) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  const Trajectory input = timeFeasibly(straightPoses(0, 0, 5, 0, 0), robot);
  const Trajectory out = teb.optimize(input);
  std::cout << teb.report().summary();
  std::cout << "input duration " << input.duration() << "\n";
  EXPECT_LT(teb.report().worstRelativeExcess(), 0.02);
}

TEST(TebOptimizer, SideStepOmni) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  const Trajectory input = timeFeasibly(straightPoses(0, 0, 0, 1, 0), robot);
  const Trajectory out = teb.optimize(input, TebTask{{}, std::nullopt, 0.0, false});
  std::cout << teb.report().summary();
  std::cout << "input duration " << input.duration() << "\n";
  for (const auto& s : out.samples()) std::cout << s.t << " " << s.x << " " << s.y << " " << s.yaw << "\n";
}

}  // namespace
}  // namespace kinonav::test

namespace kinonav::test {
namespace {

struct RandomCase {
  OccupancyGrid grid;
  Trajectory input;
  bool nearObstacles = false;
};

RandomCase makeRandomCase(std::mt19937& rng, const RobotModel& robot, bool nearObstacles, bool diff) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0;; ++attempt) {
    const double length = 1.5 + 6.5 * unit(rng);
    const int mode = diff ? 0 : static_cast<int>(unit(rng) * 3);
    const auto poses = randomSmoothPath(rng, 0.0, 0.0, length, mode);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& p : poses) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    RandomCase c;
    c.grid = freeGrid(hi.x() - lo.x() + 6.0, hi.y() - lo.y() + 6.0, 0.05, lo.x() - 3.0, lo.y() - 3.0);
    c.input = timeFeasibly(poses, robot);
    c.nearObstacles = nearObstacles;
    if (!nearObstacles) return c;
    // Boxes beside the path, kept only where the input's footprint grown by 3 cm still clears them.
    const RobotModel grown = grownRobot(robot, 0.03);
    const Trajectory dense = c.input.resampled(0.02);
    int placed = 0;
    for (int tries = 0; tries < 40 && placed < 6; ++tries) {
      const auto& p = poses[static_cast<std::size_t>(unit(rng) * (poses.size() - 1))];
      const std::size_t j = static_cast<std::size_t>(&p - &poses[0]);
      const Eigen::Vector2d dir = j + 1 < poses.size() ? (poses[j + 1] - p).head<2>().normalized() : (p - poses[j - 1]).head<2>().normalized();
      const Eigen::Vector2d side = (unit(rng) < 0.5 ? 1.0 : -1.0) * Eigen::Vector2d(-dir.y(), dir.x());
      const double size = 0.3 + 0.7 * unit(rng);
      const double gap = 0.03 + 0.35 * unit(rng);
      const Eigen::Vector2d centre = p.head<2>() + side * (robot.circumscribedRadius() * (0.6 + 0.4 * unit(rng)) + gap + 0.5 * size);
      OccupancyGrid trial = c.grid;
      fillBox(trial, centre.x() - 0.5 * size, centre.y() - 0.5 * size, centre.x() + 0.5 * size, centre.y() + 0.5 * size);
      if (collidingSamples(dense, grown, trial) == 0) c.grid = trial, ++placed;
    }
    if (placed >= 2 || attempt > 20) return c;
  }
}

// The property test: seeded random feasible inputs, in free space and near obstacles.
TEST(TebOptimizer, RandomFeasibleInputsRespectLimitsClearObstaclesAndDoNotSlowDown) {
  const RobotModel omni = jueyingMini();
  const RobotModel diffRobot = jueyingMiniDiff();
  std::mt19937 rng(20240611);
  double worstPoses = 0.0, worstFields = 0.0, worstRatio = 0.0, minClearance = 1e9;
  std::string worstName, worstFieldName;
  int cases = 0, fallbacks = 0;
  double totalOut = 0.0, totalMs = 0.0;
  const int only = std::getenv("TEB_CASE") ? std::atoi(std::getenv("TEB_CASE")) : -1;
  for (int k = 0; k < 80; ++k) {
    const bool diff = k >= 60;
    const bool near = k % 2 == 1;
    const RobotModel& robot = diff ? diffRobot : omni;
    RandomCase c = makeRandomCase(rng, robot, near, diff);
    if (only >= 0 && k != only) continue;
    const Costmap costmap(c.grid, robot);
    TebConfig cfg;
    if (const char* e = std::getenv("TEB_OUTER")) cfg.no_outer_iterations = std::atoi(e);
    if (const char* e = std::getenv("TEB_INNER")) cfg.no_inner_iterations = std::atoi(e);
    cfg.time_budget = 0;
    if (const char* e = std::getenv("TEB_NH")) cfg.weight_kinematics_nh = std::atof(e);
    TebOptimizer teb(robot, cfg);
    teb.setCostmap(costmap);
    const Trajectory out = teb.optimize(c.input);
    const TebReport& rep = teb.report();
    SCOPED_TRACE("case " + std::to_string(k) + (near ? " near obstacles" : " free") + (diff ? " diff" : " omni") +
                 "\n" + rep.summary());
    ++cases;
    // 1. Limits, measured independently at the band poses and on the dense output's fields.
    std::string name, fieldName;
    const double excessPoses = worstExcess(peaksAtPoses(out), robot, &name, diff);
    const double excessFields = worstExcess(peaksOfFields(teb.resampled(0.05)), robot, &fieldName, diff);
    EXPECT_LE(excessPoses, 0.02) << name;
    EXPECT_LE(excessFields, 0.02) << fieldName;
    if (excessPoses > worstPoses) worstPoses = excessPoses, worstName = name;
    if (excessFields > worstFields) worstFields = excessFields, worstFieldName = fieldName;
    // 2. Footprint: exact polygon vs occupied cells every 2 cm of time.
    EXPECT_EQ(collidingSamples(densePoses(out, 0.02), robot, c.grid), 0);
    EXPECT_TRUE(rep.clearance.collisionFree());
    minClearance = std::min(minClearance, rep.clearance.min_clearance);
    // 3. Duration: gamma_t * T_out <= R(B_0) (every other term is >= 0 and the result never costs more
    //    than the initial band), and in practice no longer than the (feasible) input.
    EXPECT_LE(teb.config().weight_optimaltime * out.duration(), rep.initial_cost + 1e-9);
    EXPECT_LE(out.duration(), c.input.duration() * 1.02);
    worstRatio = std::max(worstRatio, out.duration() / c.input.duration());
    totalOut += out.duration();
    totalMs += rep.solve_time * 1e3;
    fallbacks += rep.fell_back_to_initial ? 1 : 0;
    if (std::getenv("TEB_VERBOSE"))
      std::cout << "case " << k << (diff ? " diff" : " omni") << (near ? " near" : " free") << " excess " << excessPoses << " ("
                << name << ") ratio " << out.duration() / c.input.duration() << " in " << c.input.duration() << " headings "
                << (rep.leg_headings.empty() ? "" : rep.leg_headings[0]) << " stretched " << rep.stretched_intervals
                << (rep.fell_back_to_initial ? " FELLBACK" : "") << " it " << rep.solver_iterations << " ms " << rep.solve_time * 1e3 << "\n";
  }
  std::cout << "[ random TEB ] " << cases << " cases: worst limit excess at poses " << 100 * worstPoses << "% ("
            << worstName << "), on dense fields " << 100 * worstFields << "% (" << worstFieldName
            << "); worst duration out/in " << worstRatio << "; min clearance " << minClearance << " m; " << fallbacks
            << " kept the initial band; total duration " << totalOut << " s, total solve " << totalMs << " ms\n";
}

}  // namespace
}  // namespace kinonav::test
