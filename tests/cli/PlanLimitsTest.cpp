// `kinonav plan` (omni planning model, the default) on the real maps: every trajectory.csv keeps
// the robot file's body-frame limits to 1 %. The check reads ONLY the CSV and the robot file
// (columns and finite differences), not the planner's own notion of the limits.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/robot/RobotModel.h"

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace kinonav {
namespace {

struct Row {
  double t, x, y, yaw, vx, vy, wz, ax, ay;
};

std::vector<Row> readCsv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,x,y,yaw,vx,vy,wz,ax,ay");
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r{};
    char c = 0;
    std::istringstream s(line);
    s >> r.t >> c >> r.x >> c >> r.y >> c >> r.yaw >> c >> r.vx >> c >> r.vy >> c >> r.wz >> c >> r.ax >> c >> r.ay;
    if (s) rows.push_back(r);
  }
  return rows;
}

struct Limits {
  double vx, vxBack, vy, w, ax, ay, aw;
};

Limits readRobot(const std::string& path) {
  const YAML::Node n = YAML::LoadFile(path);
  return {n["max_vel_x"].as<double>(),   n["max_vel_x_backwards"].as<double>(), n["max_vel_y"].as<double>(),
          n["max_vel_theta"].as<double>(), n["acc_lim_x"].as<double>(), n["acc_lim_y"].as<double>(),
          n["acc_lim_theta"].as<double>()};
}

double wrap(double a) { return std::remainder(a, 2.0 * M_PI); }

/// Every sample and every pair of neighbouring samples within the limits (1 % and float noise).
void expectWithinLimits(const std::vector<Row>& rows, const Limits& l, const std::string& what) {
  const double k = 1.01, noise = 1e-5;
  ASSERT_GE(rows.size(), 2u) << what;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    const double bx = std::cos(r.yaw) * r.vx + std::sin(r.yaw) * r.vy;
    const double by = -std::sin(r.yaw) * r.vx + std::cos(r.yaw) * r.vy;
    ASSERT_LE(bx, k * l.vx + noise) << what << " forward at t " << r.t;
    ASSERT_LE(-bx, k * l.vxBack + noise) << what << " backward at t " << r.t;
    ASSERT_LE(std::fabs(by), k * l.vy + noise) << what << " lateral at t " << r.t;
    ASSERT_LE(std::fabs(r.wz), k * l.w + noise) << what << " yaw rate at t " << r.t;
    if (i == 0) continue;
    const Row& p = rows[i - 1];
    const double dt = r.t - p.t;
    ASSERT_GT(dt, 0.0) << what;
    if (dt < 1e-3) continue;  // the end sample may sit right after the last regular one
    const double pbx = std::cos(p.yaw) * p.vx + std::sin(p.yaw) * p.vy;
    const double pby = -std::sin(p.yaw) * p.vx + std::cos(p.yaw) * p.vy;
    ASSERT_LE(std::fabs(bx - pbx) / dt, k * l.ax + noise / dt) << what << " body x acceleration at t " << r.t;
    ASSERT_LE(std::fabs(by - pby) / dt, k * l.ay + noise / dt) << what << " body y acceleration at t " << r.t;
    ASSERT_LE(std::fabs(r.wz - p.wz) / dt, k * l.aw + noise / dt) << what << " yaw acceleration at t " << r.t;
    ASSERT_LE(std::fabs(wrap(r.yaw - p.yaw)) / dt, k * l.w + noise / dt) << what << " yaw change at t " << r.t;
    // Positions move as the velocity columns say (trapezoid between samples).
    ASSERT_NEAR(r.x - p.x, 0.5 * (r.vx + p.vx) * dt, 0.01 * dt + 1e-4) << what << " x at t " << r.t;
    ASSERT_NEAR(r.y - p.y, 0.5 * (r.vy + p.vy) * dt, 0.01 * dt + 1e-4) << what << " y at t " << r.t;
  }
}

TEST(PlanLimits, OmniTrajectoriesOnTheRealMapsKeepTheRobotFilesLimits) {
  if (test::sharedMapsDir().empty()) GTEST_SKIP() << "../shared/maps not found";
  const std::string robotPath = test::sourcePath("robots/jueying_mini.yaml");
  const Limits limits = readRobot(robotPath);
  const RobotModel robot = RobotModel::fromYaml(robotPath);
  int solved = 0, total = 0;
  for (const char* name : {"warehouse", "willow-full-0.05", "depot"}) {
    const std::string map = test::sharedMapsDir() + "/ros/" + name + ".yaml";
    // Seeded queries between free cells well clear of obstacles, 6-25 m apart.
    const Costmap costmap(loadMap(map), robot, CostmapParams{});
    const OccupancyGrid& g = costmap.grid();
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> X(g.originX(), g.originX() + g.widthMeters()),
        Y(g.originY(), g.originY() + g.heightMeters()), A(-M_PI, M_PI);
    auto freePoint = [&](double& x, double& y) {
      for (int tries = 0; tries < 100000; ++tries) {
        x = X(rng), y = Y(rng);
        if (costmap.distance(x, y) > 0.8) return true;
      }
      return false;
    };
    for (int q = 0; q < 4; ++q) {
      double sx = 0, sy = 0, gx = 0, gy = 0;
      ASSERT_TRUE(freePoint(sx, sy));
      do ASSERT_TRUE(freePoint(gx, gy));
      while (std::hypot(gx - sx, gy - sy) < 6.0 || std::hypot(gx - sx, gy - sy) > 25.0);
      char args[512];
      std::snprintf(args, sizeof args, "--start %.3f,%.3f,%.3f --goal %.3f,%.3f,%.3f", sx, sy, A(rng), gx, gy, A(rng));
      test::TempDir dir("plan-limits");
      const test::ProgramResult r =
          test::runKinonav("plan --map " + map + " --robot " + robotPath + " " + args + " --out " + dir.path());
      ++total;
      if (r.exitCode == 3) continue;  // no route between the two (separate rooms): nothing to check
      ASSERT_EQ(r.exitCode, 0) << name << " " << args << "\n" << r.output();
      ++solved;
      expectWithinLimits(readCsv(dir.file("trajectory.csv")), limits, std::string(name) + " " + args);
    }
  }
  EXPECT_GE(solved, total / 2) << "too few queries were solved to say much";
}

}  // namespace
}  // namespace kinonav
