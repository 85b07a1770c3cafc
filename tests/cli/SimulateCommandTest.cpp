// kinonav simulate, run as a program: a short scenario writes run.json / run.csv / pictures /
// animation with the documented keys; the same scenario through the bridge against
// kinonav-simrobot on loopback; bad input exits 2 naming the culprit.

#include "kinonav/bridge/UdpSocket.h"
#include "kinonav/trajectory/Trajectory.h"

#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace kinonav {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// A child process with stdout and stderr in one file.
class Process {
public:
  Process(const std::vector<std::string>& argv, std::string outPath) : out_(std::move(outPath)) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawn(&pid_, args[0], &fa, nullptr, args.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~Process() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  void signal(int sig) { ::kill(pid_, sig); }
  /// Exit code, 128 + signal when killed, -1 when still running after \p timeout_s (then killed).
  int wait(double timeout_s) {
    const double end = now() + timeout_s;
    for (;;) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      if (now() > end) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, nullptr, 0);
        exited_ = true;
        return -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  bool waitForOutput(const std::string& text, double timeout_s) const {
    const double end = now() + timeout_s;
    while (now() < end) {
      if (readFile(out_).find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  std::string output() const { return readFile(out_); }

private:
  pid_t pid_ = -1;
  bool exited_ = false;
  std::string out_;
};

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
  Process p(argv, outFile);
  return p.wait(timeout);
}

void expectRunFiles(const std::string& out) {
  const nlohmann::json j = nlohmann::json::parse(readFile(out + "/run.json"));
  for (const char* key : {"success", "collisions", "total_time_s", "effort", "length_m", "min_clearance_m", "replans",
                          "cycles", "timing", "events", "goals", "global_planner", "local_planner"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_TRUE(j["success"].get<bool>()) << j.dump(2).substr(0, 2000);
  EXPECT_EQ(j["collisions"].get<int>(), 0);
  EXPECT_GT(j["total_time_s"].get<double>(), 2.5 / 0.75);
  EXPECT_GT(j["cycles"].size(), 20u);
  EXPECT_TRUE(j["timing"]["local_s"].contains("p95"));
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
  Process robot({KINONAV_SIMROBOT, "--listen", robotPort, "--state-to", statePort, "--robot",
                 test::sourcePath("robots/jueying_mini.yaml")},
                dir.file("simrobot.out"));
  ASSERT_TRUE(robot.waitForOutput("listening on", 10.0)) << robot.output();
  const int code = runSimulate({shortScenario(dir), "--out", dir.file("out"), "--bridge", robotPort, "--bridge-local",
                                statePort, "--frame-period", "1"},
                               dir.file("stdout"), 90.0);
  EXPECT_EQ(code, 0) << readFile(dir.file("stdout"));
  EXPECT_NE(readFile(dir.file("stdout")).find("bridge to " + robotPort), std::string::npos) << readFile(dir.file("stdout"));
  expectRunFiles(dir.file("out"));
  robot.signal(SIGINT);
  EXPECT_EQ(robot.wait(10.0), 0);
  // The simulated robot walked the 2.5 m in its own odometry frame (it booted at the origin).
  EXPECT_NE(robot.output().find("final pose (2.5"), std::string::npos) << robot.output();
}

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
