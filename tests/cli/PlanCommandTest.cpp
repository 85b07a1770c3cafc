// kinonav plan, run as a program: outputs are complete and consistent, the trajectory respects
// the robot's limits and the map, no-solution cases exit 3 with their reason, bad input exits 2.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include "ProgramRun.h"
#include "TestSupport.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kinonav {
namespace {

namespace fs = std::filesystem;

/// A 12 m x 8 m room map with a wall and a closed box, saved as ROS YAML + PGM.
std::string roomMap(const test::TempDir& dir) {
  OccupancyGrid g(240, 160, 0.05);
  auto fill = [&](int x0, int y0, int x1, int y1) {
    test::occupyCells(g, x0, y0, x1, y1);
  };
  fill(100, 0, 108, 110);   // wall at x = 5 m with a gap above y = 5.5 m
  fill(170, 40, 230, 46);   // box around (10, 3.5): x 8.5..11.5, y 2..5
  fill(170, 100, 230, 106);
  fill(170, 40, 176, 106);
  fill(224, 40, 230, 106);
  const std::string path = dir.file("room.yaml");
  saveRosMap(g, path);
  return path;
}

std::string robotFile() { return test::sourcePath("robots/jueying_mini.yaml"); }

TEST(PlanCommandTest, BareRunPlansTheDemoAndWritesEveryOutput) {
  test::TempDir dir("cli-plan");
  const test::ProgramResult r = test::runKinonav("plan --out " + dir.path());
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("exact"), std::string::npos) << r.out;
  for (const char* f : {"trajectory.csv", "plan.json", "plan.png", "plan.svg"})
    EXPECT_TRUE(fs::exists(dir.file(f)) && fs::file_size(dir.file(f)) > 0) << f;
  std::ifstream in(dir.file("plan.json"));
  const auto j = nlohmann::json::parse(in);
  for (const char* key : {"status", "planner", "planning_time_s", "duration_s", "effort", "cost", "length_m",
                          "min_clearance_m", "expansions", "samples"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "exact");
  EXPECT_EQ(j["planner"], "kinodynamic_astar");
  EXPECT_EQ(j["model"], "omni");  // the default planning model for a robot file
  EXPECT_GT(j["expansions"].get<int>(), 0);
  EXPECT_GT(j["samples"].get<int>(), j["expansions"].get<int>());

  // The CSV: every 0.05 s from start to goal, within the robot's limits, on free cells, and its
  // integrals agree with the JSON.
  const Trajectory traj = Trajectory::readCsv(dir.file("trajectory.csv"));
  ASSERT_GT(traj.size(), 100u);
  EXPECT_NEAR(traj.front().x, 2.2, 1e-9);
  EXPECT_NEAR(traj.front().y, 2.2, 1e-9);
  EXPECT_NEAR(traj.back().x, 27.8, 0.1);
  EXPECT_NEAR(traj.back().y, 27.8, 0.1);
  EXPECT_NEAR(std::hypot(traj.back().vx, traj.back().vy), 0.0, 0.1);
  EXPECT_NEAR(traj.duration(), j["duration_s"].get<double>(), 1e-6);
  const RobotModel robot = RobotModel::fromYaml(robotFile());
  const Costmap costmap(loadMap(test::sourcePath("maps/polygon_world_30m.yaml")), robot);
  for (std::size_t i = 0; i < traj.size(); ++i) {
    const auto& s = traj.samples()[i];
    if (i + 2 < traj.size()) EXPECT_NEAR(traj.samples()[i + 1].t - s.t, 0.05, 1e-6);  // the last step is shorter
    if (i + 2 == traj.size()) EXPECT_LE(traj.samples()[i + 1].t - s.t, 0.05 + 1e-6);
    EXPECT_LE(std::hypot(s.vx, s.vy), robot.max_vel_x + 1e-6) << "t " << s.t;
    // The omni model's limits are in the body frame (PlanLimitsTest checks them all from the CSV).
    const BodyVelocity b = toBodyFrame(s);
    EXPECT_LE(std::fabs(b.vy), 1.01 * robot.max_vel_y) << "t " << s.t;
    EXPECT_GE(b.vx, -1.01 * robot.max_vel_x_backwards - 1e-6) << "t " << s.t;
    EXPECT_LE(std::fabs(s.wz), 1.01 * robot.max_vel_theta) << "t " << s.t;
    EXPECT_LT(costmap.cost(s.x, s.y), costs::kInscribed) << "t " << s.t;
  }
  EXPECT_NEAR(traj.length(), j["length_m"].get<double>(), 0.02 * j["length_m"].get<double>());
  // Yaw starts along the first motion, so the yaw rate has no start-up spike.
  EXPECT_LE(std::fabs(traj.samples()[1].wz), 2.0);
}

TEST(PlanCommandTest, JsonGoesToStdout) {
  test::TempDir dir("cli-plan-json");
  const std::string map = roomMap(dir);
  const test::ProgramResult r = test::runKinonav("plan --map " + map + " --robot " + robotFile() + " --start 1,1 --goal 3,6.5 --json");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "exact");
  EXPECT_GT(j["duration_s"].get<double>(), 0.0);
  EXPECT_FALSE(j.contains("reason"));
}

TEST(PlanCommandTest, AnytimeImprovesOnTheOneShotPlan) {
  test::TempDir dir("cli-plan-anytime");
  const std::string map = roomMap(dir);
  const std::string base = "plan --map " + map + " --robot " + robotFile() +
                           " --start 1,1 --goal 3,6.5 --model isotropic --json --time-limit 1";
  const test::ProgramResult once = test::runKinonav(base);
  const test::ProgramResult anytime = test::runKinonav(base + " --anytime --param max_expansions=300000");
  ASSERT_EQ(once.exitCode, 0) << once.err;
  ASSERT_EQ(anytime.exitCode, 0) << anytime.err;
  const auto a = nlohmann::json::parse(anytime.out), o = nlohmann::json::parse(once.out);
  EXPECT_EQ(a["status"], "exact");
  EXPECT_LE(a["cost"].get<double>(), o["cost"].get<double>() + 1e-9);
  EXPECT_GE(a["expansions"].get<double>(), o["expansions"].get<double>());
  // Only Kinodynamic A* has it.
  const test::ProgramResult bad = test::runKinonav(base + " --anytime --planner sst");
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("--anytime"), std::string::npos) << bad.err;
}

TEST(PlanCommandTest, MovingStartWithYaw) {
  test::TempDir dir("cli-plan-moving");
  const std::string map = roomMap(dir);
  const test::ProgramResult r = test::runKinonav("plan --map " + map + " --robot " + robotFile() +
                          " --start 1,1,0.5,0.3,0.2 --goal 3,6.5,1.57 --out " + dir.path() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const Trajectory traj = Trajectory::readCsv(dir.file("trajectory.csv"));
  EXPECT_NEAR(traj.front().vx, 0.3, 1e-9);
  EXPECT_NEAR(traj.front().vy, 0.2, 1e-9);
  // The omni model (the default) starts from the given yaw and ends on the goal yaw.
  EXPECT_NEAR(traj.front().yaw, 0.5, 1e-9);
  EXPECT_LT(std::fabs(std::remainder(traj.back().yaw - 1.57, 2 * M_PI)), 0.1 + 1e-6);
  // The isotropic model plans position only: yaw is the direction of travel wherever the robot moves.
  const test::ProgramResult iso = test::runKinonav("plan --map " + map + " --robot " + robotFile() +
                                  " --start 1,1,0.5,0.3,0.2 --goal 3,6.5,1.57 --model isotropic --out " + dir.path());
  ASSERT_EQ(iso.exitCode, 0) << iso.out << iso.err;
  const Trajectory isoTraj = Trajectory::readCsv(dir.file("trajectory.csv"));
  EXPECT_NEAR(isoTraj.front().yaw, std::atan2(0.2, 0.3), 1e-9);
  std::ifstream in(dir.file("plan.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["model"], "isotropic");
}

TEST(PlanCommandTest, NoSolutionExitsThreeWithTheReason) {
  test::TempDir dir("cli-plan-none");
  const std::string map = roomMap(dir);
  const std::string base = "plan --map " + map + " --robot " + robotFile();
  test::ProgramResult r = test::runKinonav(base + " --start 5.2,2 --goal 3,6.5 --out " + dir.file("a"));
  EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("start in collision"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("a/plan.json")));
  r = test::runKinonav(base + " --start 1,1 --goal 5.2,2");
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_NE(r.err.find("goal in collision"), std::string::npos) << r.err;
  // Inside the closed box: the search runs dry; the approximate path is still written.
  r = test::runKinonav(base + " --start 1,1 --goal 10,3.5 --time-limit 30 --out " + dir.file("b"));
  EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("goal unreachable"), std::string::npos) << r.err;
  ASSERT_TRUE(fs::exists(dir.file("b/plan.json")));
  std::ifstream in(dir.file("b/plan.json"));
  EXPECT_EQ(nlohmann::json::parse(in)["status"], "approximate");
}

TEST(PlanCommandTest, TimeLimitIsReported) {
  KINONAV_REQUIRE_SHARED_MAPS();
  // An admissible, slow configuration across a large office with a 5 ms budget.
  const test::ProgramResult r = test::runKinonav("plan --map " + test::sharedMapsDir() + "/ros/willow-full-0.05.yaml --robot " + robotFile() +
                          " --start 12,20 --goal 48,12 --time-limit 0.005 --param lambda_heuristic=1"
                          " --param obstacle_heuristic=0 --json");
  EXPECT_EQ(r.exitCode, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("time limit"), std::string::npos) << r.err;
}

// --optimize teb: the refined trajectory replaces the front end's in every output; it passes the
// via point, keeps the limits and the footprint clear, and the JSON carries the TEB report.
TEST(PlanCommandTest, TebRefinesThePlanThroughAViaPoint) {
  test::TempDir dir("cli-plan-teb");
  const std::string map = roomMap(dir);
  const test::ProgramResult r = test::runKinonav("plan --map " + map + " --robot " + robotFile() +
                          " --start 1,1,0 --goal 3,6.5 --optimize teb --via 2.5,4,1.57,1 --out " + dir.path() + " --json");
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("teb"));
  EXPECT_EQ(j["teb"]["model"], "omni");
  EXPECT_TRUE(j["teb"]["collision_free"].get<bool>());
  EXPECT_LE(j["teb"]["worst_limit_excess"].get<double>(), 1e-6) << j["teb"].dump(1);
  for (const char* f : {"trajectory.csv", "plan.json", "plan.png", "plan.svg"})
    EXPECT_TRUE(fs::exists(dir.file(f)) && fs::file_size(dir.file(f)) > 0) << f;
  const Trajectory traj = Trajectory::readCsv(dir.file("trajectory.csv"));
  EXPECT_NEAR(traj.front().x, 1.0, 1e-9);
  // The band ends where the front end ended: the omni model's shot tracks its cubic to within a
  // fraction of a millimetre of the goal (the isotropic shot ends exactly on it).
  EXPECT_NEAR(traj.back().x, 3.0, 1e-3);
  EXPECT_NEAR(traj.back().y, 6.5, 1e-3);
  EXPECT_NEAR(traj.duration(), j["duration_s"].get<double>(), 1e-6);
  double closest = 1e9, held = 0.0;
  for (const auto& s : traj.samples()) {
    const double d = std::hypot(s.x - 2.5, s.y - 4.0);
    closest = std::min(closest, d);
    if (d < 1e-6) held += 0.05;
  }
  EXPECT_LT(closest, 1e-6);   // the dwell puts samples exactly on the via point
  EXPECT_GE(held, 0.9);       // for its 1 s
}

/// One line of a MovingAI scenario file.
struct ScenarioLine {
  int height = 0, sx = 0, sy = 0, gx = 0, gy = 0;
  double optimal = 0.0;
};

std::vector<ScenarioLine> readScenario(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // "version 1"
  std::vector<ScenarioLine> out;
  while (std::getline(in, line)) {
    std::istringstream ss(line);
    ScenarioLine l;
    int bucket = 0, width = 0;
    std::string map;
    if (ss >> bucket >> map >> width >> l.height >> l.sx >> l.sy >> l.gx >> l.gy >> l.optimal) out.push_back(l);
  }
  return out;
}

/// The world point of MovingAI cell (x, y): 1 m cells, row 0 at the top.
std::string cellCentre(int x, int y, int height) {
  std::ostringstream s;
  s.precision(17);
  s << x + 0.5 << "," << height - y - 0.5;
  return s.str();
}

TEST(PlanCommandTest, GridAStarFromTheCliMatchesMovingAiOptimalLengths) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string dir = test::sharedMapsDir() + "/movingai/";
  const std::vector<ScenarioLine> lines = readScenario(dir + "random-32-32-10-random-1.scen");
  ASSERT_EQ(lines.size(), 461u);
  const RobotModel point = RobotModel::fromYaml(test::sourcePath("robots/point.yaml"));
  const OccupancyGrid grid = loadMap(dir + "random-32-32-10.map");
  // Eight lines spread over the file (short to long), and the file's last one.
  std::vector<std::size_t> picks;
  for (std::size_t k = 0; k < lines.size(); k += 57) picks.push_back(k);
  picks.push_back(lines.size() - 1);
  for (const std::size_t k : picks) {
    const ScenarioLine& l = lines[k];
    test::TempDir out("cli-plan-grid");
    const std::string start = cellCentre(l.sx, l.sy, l.height), goal = cellCentre(l.gx, l.gy, l.height);
    const test::ProgramResult r =
        test::runKinonav("plan --planner grid_astar --robot " + test::sourcePath("robots/point.yaml") + " --map " + dir +
                         "random-32-32-10.map --start " + start + " --goal " + goal + " --out " + out.path());
    ASSERT_EQ(r.exitCode, 0) << "line " << k + 2 << ": " << r.out << r.err;
    for (const char* f : {"trajectory.csv", "plan.json", "plan.png", "plan.svg"})
      EXPECT_TRUE(fs::exists(out.file(f)) && fs::file_size(out.file(f)) > 0) << f;
    std::ifstream in(out.file("plan.json"));
    const auto j = nlohmann::json::parse(in);
    EXPECT_EQ(j["status"], "exact");
    EXPECT_EQ(j["planner"], "grid_astar");
    EXPECT_NEAR(j["length_m"].get<double>(), l.optimal, 1e-6 * l.optimal) << "line " << k + 2 << ": " << start << " -> " << goal;
    EXPECT_GT(j["expansions"].get<int>(), 0);
    // The timed trajectory: from the start to the goal at rest, within the point robot's limits
    // (heading along the path: speed <= max_vel_x, yaw rate <= max_vel_theta), on free cells; its
    // blended corners make it at most as long as the grid path.
    const Trajectory traj = Trajectory::readCsv(out.file("trajectory.csv"));
    ASSERT_GE(traj.size(), 2u);
    EXPECT_NEAR(traj.front().x, l.sx + 0.5, 1e-9);
    EXPECT_NEAR(traj.front().y, l.height - l.sy - 0.5, 1e-9);
    EXPECT_NEAR(traj.back().x, l.gx + 0.5, 1e-9);
    EXPECT_NEAR(traj.back().y, l.height - l.gy - 0.5, 1e-9);
    EXPECT_NEAR(std::hypot(traj.back().vx, traj.back().vy), 0.0, 1e-9);
    EXPECT_NEAR(traj.duration(), j["duration_s"].get<double>(), 1e-6);
    EXPECT_LE(j["trajectory_length_m"].get<double>(), j["length_m"].get<double>() + 1e-9);
    EXPECT_NEAR(traj.length(), j["trajectory_length_m"].get<double>(), 1e-6 * l.optimal + 0.01);
    for (const auto& s : traj.samples()) {
      EXPECT_LE(std::hypot(s.vx, s.vy), point.max_vel_x + 1e-6) << "t " << s.t;
      EXPECT_LE(std::fabs(s.wz), point.max_vel_theta + 1e-6) << "t " << s.t;
      int cx = 0, cy = 0;
      ASSERT_TRUE(grid.worldToCell(s.x, s.y, cx, cy));
      EXPECT_NE(grid.at(cx, cy), CellState::Occupied) << "t " << s.t << " at " << s.x << "," << s.y;
    }
  }
}

TEST(PlanCommandTest, GeometricPlannerOnSe2) {
  test::TempDir dir("cli-plan-se2");
  const std::string map = roomMap(dir);
  const std::string base = "plan --map " + map + " --robot " + robotFile();
  const test::ProgramResult r =
      test::runKinonav(base + " --planner grid_astar --space se2 --start 1,1,0 --goal 3,6.5,1.57 --json --out " +
                       dir.file("out"));
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "exact");
  EXPECT_GT(j["length_m"].get<double>(), std::hypot(2.0, 5.5) - 1e-9);
  // The footprint (SE(2) plans keep their own yaw) stays clear of the room's walls and box.
  const RobotModel robot = RobotModel::fromYaml(robotFile());
  const Costmap costmap(loadMap(map), robot);
  const FootprintChecker footprint(costmap, robot);
  const Trajectory traj = Trajectory::readCsv(dir.file("out/trajectory.csv"));
  ASSERT_GT(traj.size(), 10u);
  EXPECT_NEAR(traj.front().yaw, 0.0, 1e-9);
  EXPECT_NEAR(traj.back().yaw, 1.57, 1e-9);
  for (const auto& s : traj.samples()) EXPECT_FALSE(footprint.inCollision(s.x, s.y, s.yaw)) << "t " << s.t;
}

// The plan-then-refine decorators by name: the command gives them the robot and the costmap.
TEST(PlanCommandTest, RefiningDecoratorsPlanByName) {
  test::TempDir dir("cli-plan-refine");
  const std::string map = roomMap(dir);
  const std::string base = "plan --map " + map + " --robot " + robotFile() + " --json";
  for (const std::string& planner : {std::string("teb_refine"), std::string("geometric_teb_refine --space se2")}) {
    const test::ProgramResult r = test::runKinonav(base + " --planner " + planner + " --start 1,1,0 --goal 3,6.5,1.57");
    ASSERT_EQ(r.exitCode, 0) << planner << "\n" << r.out << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["status"], "exact") << planner;
    EXPECT_GT(j["length_m"].get<double>(), std::hypot(2.0, 5.5) - 0.2) << planner;
    ASSERT_TRUE(j.contains("refined")) << planner;
    if (j["refined"].get<bool>()) {
      // The output is the refined trajectory: within the robot's limits, as TEB measured it.
      EXPECT_LE(j["teb"]["worst_limit_excess"].get<double>(), 1e-6) << planner;
      EXPECT_TRUE(j["teb"]["collision_free"].get<bool>()) << planner;
      EXPECT_NEAR(j["duration_s"].get<double>(), j["teb"]["duration_s"].get<double>(), 1e-6) << planner;
    } else {
      EXPECT_FALSE(j["refine_reason"].get<std::string>().empty()) << planner;
    }
  }
}

TEST(PlanCommandTest, BadInputExitsTwoNamingIt) {
  test::TempDir dir("cli-plan-bad");
  const std::string map = roomMap(dir);
  const std::string base = "plan --map " + map + " --robot " + robotFile();
  struct Case {
    std::string args, expect;
  };
  for (const Case& c : {Case{" --start 1,1 --goal 30,3", "goal"}, Case{" --start 1 --goal 3,3", "--start"},
                        Case{" --start 1,1,0,0 --goal 3,3", "--start"}, Case{" --start 1,1", "--goal"},
                        Case{" --start 1,1 --goal 3,3 --planner nope", "nope"},
                        Case{" --start 1,1 --goal 3,3 --param bogus=1", "bogus"},
                        Case{" --start 1,1 --goal 3,3 --param tau=-1", "tau"},
                        Case{" --start 1,1 --goal 3,3 --time-limit 0", "--time-limit"},
                        Case{" --start 1,1 --goal 3,3 --via 2,2", "--via"},
                        Case{" --start 1,1 --goal 3,3 --optimize teb --via 2", "--via"},
                        Case{" --start 1,1 --goal 3,3 --optimize teb --via 2,2,0,-1", "DWELL"},
                        Case{" --start 1,1 --goal 3,3 --optimize teb --teb-model tank", "--teb-model"},
                        Case{" --start 1,1 --goal 3,3 --model holonomic", "--model"},
                        Case{" --start 1,1 --goal 3,3 --param model=holonomic", "model"},
                        Case{" --planner grid_astar --start 1,1 --goal 3,3 --model omni", "--model"},
                        Case{" --start 1,1 --goal 3,3 --optimize teb --teb-param dt_ref=-1", "dt_ref"},
                        Case{" --start 1,1 --goal 3,3 --optimize teb --teb-param nope=1", "nope"},
                        Case{" --planner grid_astar --space sphere --start 1,1 --goal 3,3", "--space"},
                        Case{" --planner kinodynamic_astar --space se2 --start 1,1 --goal 3,3", "--space"},
                        Case{" --planner grid_astar --start 1,1,0,0.5,0 --goal 3,3", "--start"},
                        Case{" --planner grid_astar --start 1,1 --goal 3,3 --optimize teb --via 2,2", "--via"},
                        Case{" --planner grid_astar --start 1,1 --goal 3,3 --param tau=1", "tau"},
                        Case{" --start 1,1 --goal 3,3 --hard-constraint body", "--hard-constraint"},
                        Case{" --start 1,1 --goal 3,3 --hard-margin 0.1", "--hard-margin"},
                        Case{" --start 1,1 --goal 3,3 --hard-constraint footprint --hard-margin -1", "--hard-margin"},
                        Case{" --start 1,1 --goal 3,3 --model isotropic --hard-constraint footprint", "hard_constraint"}}) {
    const test::ProgramResult r = test::runKinonav(base + c.args);
    EXPECT_EQ(r.exitCode, 2) << c.args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << ": " << r.err;
  }
  const test::ProgramResult missing = test::runKinonav("plan --map " + dir.file("none.yaml") + " --start 1,1 --goal 3,3");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("none.yaml"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace kinonav
