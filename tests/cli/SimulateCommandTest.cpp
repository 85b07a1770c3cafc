// kinonav simulate, run as a program: a short scenario writes run.json / run.csv / pictures /
// animation with the documented keys; the same scenario through the bridge against
// kinonav-simrobot on loopback; bad input exits 2 naming the culprit.

#include "kinonav/bridge/UdpSocket.h"
#include "kinonav/trajectory/Trajectory.h"

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kinonav {
namespace {

using test::ChildProcess;
using test::readFile;

std::string freePort() {
  bridge::UdpSocket s(bridge::Ipv4Endpoint::loopback(0));
  return "127.0.0.1:" + std::to_string(s.localEndpoint().port);
}

/// A 2.5 m walk along the bottom corridor of the bundled polygon world.
std::string shortScenario(const test::TempDir& dir) {
  return dir.write("short.yaml", "map: " + test::sourcePath("maps/polygon_world_30m.yaml") +
                                     "\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
                                     "\nstart: {x: 2.0, y: 2.0, yaw: 0.0}\n"
                                     "goal: {x: 4.5, y: 2.0, yaw: 0.0}\n"
                                     "world: {add: [{box: {center: [3.5, 3.3], size: [0.4, 0.4]}}]}\n"
                                     "time_limit: 30\nseed: 3\n");
}

int runSimulate(const std::vector<std::string>& args, const std::string& outFile, double timeout = 120.0) {
  std::vector<std::string> argv{KINONAV_CLI, "simulate"};
  argv.insert(argv.end(), args.begin(), args.end());
  ChildProcess p(argv, outFile);
  return p.wait(timeout);
}

/// \p clockIsSimulated false (--bridge): the report's times count control ticks, which keep the
/// robot's real clock only while the loop keeps up; under ASan or load the ticks fall behind
/// while the real robot walks on, so the physical lower bound on the time is not asserted there
/// (the simulated robot's own final pose is).
void expectRunFiles(const std::string& out, bool clockIsSimulated = true) {
  const nlohmann::json j = nlohmann::json::parse(readFile(out + "/run.json"));
  for (const char* key : {"success", "collisions", "total_time_s", "effort", "length_m", "min_clearance_m", "replans",
                          "cycles", "timing", "events", "goals", "global_planner", "local_planner", "evasions"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["success"].get<bool>()) << j.dump(2).substr(0, 2000);
  EXPECT_EQ(j["collisions"].get<int>(), 0);
  if (clockIsSimulated) {
    EXPECT_GT(j["total_time_s"].get<double>(), 2.5 / 0.75);  // 2.5 m at <= 0.75 m/s
  }
  EXPECT_GT(j["total_time_s"].get<double>(), 0.0);
  EXPECT_GT(j["cycles"].size(), 20u);
  EXPECT_TRUE(j["timing"]["local_s"].contains("p95"));
  // The loop thread's CPU time per cycle: its parts (costmap update, global plan, local stage) add
  // up to at most the cycle's (nested intervals of one clock), and a single thread's CPU time does
  // not exceed the wall time (up to the two clocks' reading order and the CPU clock's accounting:
  // 0.1 ms + 5 %; a process clock or a unit slip would be far off).
  auto withinWall = [](double cpu, double wall) { return cpu <= wall * 1.05 + 1e-4; };
  double localCpu = 0.0;
  for (const nlohmann::json& c : j["cycles"]) {
    const double cycle = c.at("cycle_cpu_s").get<double>(), costmap = c.at("costmap_cpu_s").get<double>();
    const double global = c.at("global_cpu_s").get<double>(), local = c.at("local_cpu_s").get<double>();
    EXPECT_GE(costmap, 0.0);
    EXPECT_GE(global, 0.0);
    EXPECT_GE(local, 0.0);
    EXPECT_LE(costmap + global + local, cycle + 1e-6) << c.dump();
    EXPECT_TRUE(withinWall(global, c.at("global_s").get<double>())) << c.dump();
    EXPECT_TRUE(withinWall(local, c.at("local_s").get<double>())) << c.dump();
    localCpu += local;
  }
  EXPECT_GT(localCpu, 0.0);
  for (const char* part : {"global_s", "local_s", "costmap_s", "cycle_s"}) {
    ASSERT_TRUE(j["timing"]["cpu"].contains(part)) << part;
    EXPECT_TRUE(withinWall(j["timing"]["cpu"][part]["p95"].get<double>(), j["timing"][part]["p95"].get<double>())) << part;
  }
  // One entry per adopted global plan, the first made at t = 0 from the start (the promise a
  // closed-loop benchmark compares the executed time with), then one per replan.
  ASSERT_TRUE(j.contains("plans"));
  ASSERT_EQ(j["plans"].size(), static_cast<std::size_t>(j["replans"].get<int>()) + 1);
  const nlohmann::json& first = j["plans"].front();
  EXPECT_NEAR(first["t"].get<double>(), 0.0, 1e-9);
  EXPECT_GT(first["duration_s"].get<double>(), 2.5 / 0.75);  // 2.5 m from rest to rest at <= 0.75 m/s
  EXPECT_GT(first["length_m"].get<double>(), 2.4);
  const Trajectory executed = Trajectory::readCsv(out + "/run.csv");
  ASSERT_GT(executed.size(), 100u);
  EXPECT_NEAR(executed.back().x, 4.5, 0.2);
  EXPECT_NEAR(executed.back().y, 2.0, 0.2);
  for (const char* f : {"run.png", "run.svg", "run.gif", "run_animation.svg", "frames/frame_0000.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
}

TEST(SimulateCommand, ShortScenarioWritesEverything) {
  test::TempDir dir("simulate");
  const int code = runSimulate({shortScenario(dir), "--out", dir.file("out")}, dir.file("stdout"));
  EXPECT_EQ(code, 0) << readFile(dir.file("stdout"));
  EXPECT_NE(readFile(dir.file("stdout")).find("result       success"), std::string::npos) << readFile(dir.file("stdout"));
  expectRunFiles(dir.file("out"));
}

TEST(SimulateCommand, BridgeDrivesSimrobotOverLoopback) {
  test::TempDir dir("simulate-bridge");
  const std::string robotPort = freePort(), statePort = freePort();
  ChildProcess robot({KINONAV_SIMROBOT, "--listen", robotPort, "--state-to", statePort, "--robot",
                 test::sourcePath("robots/jueying_mini.yaml")},
                dir.file("simrobot.out"));
  ASSERT_TRUE(robot.waitForOutput("listening on", 10.0)) << robot.output();
  const int code = runSimulate({shortScenario(dir), "--out", dir.file("out"), "--bridge", robotPort, "--bridge-local",
                                statePort, "--frame-period", "1"},
                               dir.file("stdout"), 90.0);
  EXPECT_EQ(code, 0) << readFile(dir.file("stdout"));
  EXPECT_NE(readFile(dir.file("stdout")).find("bridge to " + robotPort), std::string::npos) << readFile(dir.file("stdout"));
  expectRunFiles(dir.file("out"), false);
  robot.signal(SIGINT);
  EXPECT_EQ(robot.wait(10.0), 0);
  // The simulated robot walked the 2.5 m in its own odometry frame (it booted at the origin), to
  // within the goal tolerance: where within it depends on the timing of the last commands.
  const std::string out = robot.output();
  const std::size_t at = out.find("final pose (");
  ASSERT_NE(at, std::string::npos) << out;
  const double finalX = std::stod(out.substr(at + std::string("final pose (").size()));
  EXPECT_NEAR(finalX, 2.5, 0.05) << out;
}

#ifdef KINONAV_FAULTYLINK
// The same through kinonav-faultylink: 20 % loss and 10-40 ms delay both ways, and a 1.5 s outage.
TEST(SimulateCommand, BridgeThroughFaultyLinkArrivesAndTheRobotStopsInTheOutage) {
  test::TempDir dir("simulate-faults");
  const std::string robotPort = freePort(), linkPort = freePort(), linkStatePort = freePort(), statePort = freePort();
  ChildProcess robot({KINONAV_SIMROBOT, "--listen", robotPort, "--state-to", linkStatePort, "--robot",
                      test::sourcePath("robots/jueying_mini.yaml")},
                     dir.file("simrobot.out"));
  ASSERT_TRUE(robot.waitForOutput("listening on", 10.0)) << robot.output();
  ChildProcess link({KINONAV_FAULTYLINK, "--listen", linkPort, "--robot", robotPort, "--state-listen", linkStatePort,
                     "--loss", "0.2", "--delay-ms", "10:40", "--outage", "3:1.5", "--seed", "4"},
                    dir.file("link.out"));
  ASSERT_TRUE(link.waitForOutput("bridge side", 10.0)) << link.output();
  const int code = runSimulate({shortScenario(dir), "--out", dir.file("out"), "--bridge", linkPort, "--bridge-local",
                                statePort, "--frame-period", "1"},
                               dir.file("stdout"), 90.0);
  EXPECT_EQ(code, 0) << readFile(dir.file("stdout"));
  expectRunFiles(dir.file("out"), false);
  link.signal(SIGINT);
  EXPECT_EQ(link.wait(10.0), 0);
  robot.signal(SIGINT);
  EXPECT_EQ(robot.wait(10.0), 0);
  EXPECT_NE(link.output().find("dropped in outages"), std::string::npos) << link.output();
  EXPECT_EQ(link.output().find(" 0 dropped in outages"), std::string::npos) << link.output();
  // The robot's own watchdog stopped it in the outage (it had velocity commands, zeros at least,
  // from the bridge's first period on), and it still walked the 2.5 m.
  EXPECT_NE(robot.output().find("command timeout: stopped"), std::string::npos) << robot.output();
  const std::size_t pose = robot.output().find("final pose (");
  ASSERT_NE(pose, std::string::npos) << robot.output();
  EXPECT_NEAR(std::stod(robot.output().substr(pose + 12)), 2.5, 0.2) << robot.output();
}
#endif

TEST(SimulateCommand, BadInputExitsTwoNamingTheCulprit) {
  test::TempDir dir("simulate-bad");
  const std::string scenario = shortScenario(dir);
  struct Case {
    std::vector<std::string> args;
    std::string mention;
  };
  const std::vector<Case> cases = {
      {{dir.file("absent.yaml")}, "absent.yaml"},
      {{scenario, "--planner", "warp_drive"}, "warp_drive"},
      {{scenario, "--local-planner", "magic"}, "magic"},
      {{scenario, "--bridge", "robot:1"}, "robot:1"},
      {{scenario, "--bridge", "127.0.0.1:9", "--realtime"}, "--realtime"},
      {{scenario, "--frame-period", "-1"}, "--frame-period"},
      {{scenario, "--time-limit", "0"}, "--time-limit"},
      {{scenario, "--robot", dir.file("nobody.yaml")}, "nobody.yaml"},
      {{scenario, "--warp"}, "--warp"},
      // --planner-param reaches the planner's own validation (an unknown model, an unknown key).
      {{scenario, "--planner-param", "model"}, "--planner-param"},
      {{scenario, "--planner-param", "model=crab"}, "crab"},
      {{scenario, "--planner-param", "warp_factor=9"}, "warp_factor"},
      {{dir.write("bad.yaml", "map: x\n")}, "bad.yaml"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    args.push_back("--out");
    args.push_back(dir.file("out"));
    const int code = runSimulate(args, dir.file("stdout"), 30.0);
    const std::string text = readFile(dir.file("stdout"));
    EXPECT_EQ(code, 2) << c.mention << ": " << text;
    EXPECT_NE(text.find(c.mention), std::string::npos) << c.mention << ": " << text;
  }
}

}  // namespace
}  // namespace kinonav
