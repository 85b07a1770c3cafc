// kinonav drive against kinonav-simrobot, both run as processes on loopback (ports chosen free at
// run time): the simulated robot's command log shows the rate, the clamped and signed values,
// the heartbeat, the mode switches and the safe stop; killing the bridge makes the robot stop on
// its own timeout; bad input exits 2 naming the culprit.

#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/UdpSocket.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/robot/VelocityLimits.h"
#include "kinonav/trajectory/Trajectory.h"

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace kinonav {
namespace {

using bridge::Ipv4Endpoint;
using bridge::UdpSocket;
namespace dr = bridge::deeprobotics;

using test::ChildProcess;
using test::readFile;
using test::steadyNow;

/// A UDP port on 127.0.0.1 free right now (bound, read back, released).
std::string freePort() {
  UdpSocket s(Ipv4Endpoint::loopback(0));
  return "127.0.0.1:" + std::to_string(s.localEndpoint().port);
}

struct LogRow {
  double t;
  int code;
  double value;
};

std::vector<LogRow> readLog(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<LogRow> rows;
  if (!std::getline(in, line) || line != "t,code,value") return rows;
  while (std::getline(in, line)) {
    LogRow r{};
    if (std::sscanf(line.c_str(), "%lf,%d,%lf", &r.t, &r.code, &r.value) == 3) rows.push_back(r);
  }
  return rows;
}

struct Triple {
  double t, vx, vy, wz;
};

std::vector<Triple> triples(const std::vector<LogRow>& rows) {
  std::vector<Triple> out;
  for (std::size_t i = 0; i + 2 < rows.size(); ++i)
    if (rows[i].code == dr::kVelocityX && rows[i + 1].code == dr::kVelocityY && rows[i + 2].code == dr::kYawRate) {
      out.push_back({rows[i].t, rows[i].value, rows[i + 1].value, rows[i + 2].value});
      i += 2;
    }
  return out;
}

// Lite3 limits with the lateral and yaw axes reversed (as for a vendor bridge with other conventions).
const char* kRobotYaml = R"(name: lite3_signs
max_vel_x: 1.0
max_vel_x_backwards: 1.0
max_vel_y: 0.5
max_vel_theta: 1.5
max_vel_trans: 1.0
acc_lim_x: 1.0
acc_lim_y: 0.5
acc_lim_theta: 1.0
footprint: [[0.305, 0.185], [-0.305, 0.185], [-0.305, -0.185], [0.305, -0.185]]
driver:
  sign: {vx: 1, vy: -1, wz: -1}
)";

// Three segments of constant body velocity: A inside the limits, B beyond vx and the total speed,
// C a turn in place beyond the yaw-rate limit.
struct Segment {
  double t0, t1, vx_body, vy_body, wz;
};
const Segment kSegments[] = {{0.0, 1.2, 0.5, 0.2, 0.0}, {1.3, 2.4, 1.4, -0.1, 0.0}, {2.5, 3.2, 0.0, 0.0, 2.0}};

Trajectory segmentTrajectory() {
  Trajectory traj;
  double x = 0.0, y = 0.0, yaw = 0.3, t = 0.0;
  const double dt = 0.05;
  auto velocityAt = [](double tt, double& bx, double& by, double& w) {
    bx = by = w = 0.0;
    for (const Segment& s : kSegments)
      if (tt >= s.t0 - 1e-9 && tt <= s.t1 + 1e-9) {
        bx = s.vx_body;
        by = s.vy_body;
        w = s.wz;
      }
  };
  for (int k = 0; t <= 3.2 + 1e-9; ++k, t = k * dt) {
    double bx, by, w;
    velocityAt(t, bx, by, w);
    TrajectorySample s;
    s.t = t;
    s.x = x;
    s.y = y;
    s.yaw = yaw;
    s.vx = std::cos(yaw) * bx - std::sin(yaw) * by;
    s.vy = std::sin(yaw) * bx + std::cos(yaw) * by;
    s.wz = w;
    traj.append(s);
    x += s.vx * dt;
    y += s.vy * dt;
    yaw += w * dt;
  }
  return traj;
}

class DriveCommandTest : public ::testing::Test {
protected:
  test::TempDir dir{"drive"};
  std::string robot = dir.write("robot.yaml", kRobotYaml);
  std::string trajectory = [this] {
    const std::string p = dir.file("traj.csv");
    segmentTrajectory().writeCsv(p);
    return p;
  }();
  std::string robotPort = freePort(), statePort = freePort();

  std::unique_ptr<ChildProcess> startSimrobot(const std::string& log) {
    auto sim = std::make_unique<ChildProcess>(
        std::vector<std::string>{KINONAV_SIMROBOT, "--listen", robotPort, "--state-to", statePort, "--robot", robot,
                                 "--log", log, "--timeout-ms", "250", "--duration", "60"},
        dir.file("simrobot.out"));
    EXPECT_TRUE(sim->started());
    EXPECT_TRUE(sim->waitForOutput("listening on", 10.0)) << sim->output();
    return sim;
  }
  std::vector<std::string> driveArgs(const std::string& traj) const {
    return {KINONAV_CLI,   "drive", "--trajectory", traj,      "--robot", robot,   "--driver",
            "deeprobotics", "--robot-address", robotPort, "--listen", statePort, "--json"};
  }
};

TEST_F(DriveCommandTest, StreamsTheClampedSignedTrajectoryAtFiftyHertzAndStopsSafely) {
  const std::string log = dir.file("commands.csv");
  auto sim = startSimrobot(log);
  ChildProcess drive(driveArgs(trajectory), dir.file("drive.out"));
  ASSERT_EQ(drive.wait(30.0), 0) << drive.output();
  sim->signal(SIGTERM);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->output();
  EXPECT_NE(sim->output().find("stopped by signal"), std::string::npos) << sim->output();
  const std::string out = drive.output();
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  const auto rows = readLog(log);
  ASSERT_GT(rows.size(), 100u);

  // Every packet the bridge sent reached the simulated robot (loopback), in the protocol's order:
  // autonomous first, manual last, preceded by zero commands.
  EXPECT_EQ(j["packets_sent"].get<std::size_t>(), rows.size());
  EXPECT_EQ(j["send_failures"].get<int>(), 0);
  EXPECT_EQ(rows.front().code, dr::kAutonomousMode);
  EXPECT_EQ(rows.back().code, dr::kManualMode);
  const auto v = triples(rows);
  ASSERT_GE(v.size(), 3u);
  for (std::size_t i = v.size() - 3; i < v.size(); ++i) {
    EXPECT_EQ(v[i].vx, 0.0);
    EXPECT_EQ(v[i].vy, 0.0);
    EXPECT_EQ(v[i].wz, 0.0);
  }
  EXPECT_EQ(static_cast<std::size_t>(j["velocity_commands"].get<int>()), v.size());

  // Rate and jitter of the received stream.
  double sum = 0.0, sum2 = 0.0, maxDev = 0.0;
  for (std::size_t i = 1; i < v.size(); ++i) {
    const double d = v[i].t - v[i - 1].t;
    sum += d;
    sum2 += d * d;
    maxDev = std::max(maxDev, std::fabs(d - 0.02));
  }
  const double n = static_cast<double>(v.size() - 1), mean = sum / n;
  const double sd = std::sqrt(std::max(0.0, sum2 / n - mean * mean));
  std::printf("[ drive    ] received %zu velocity commands: mean rate %.3f Hz, jitter sd %.3f ms, max |dev| %.3f ms\n",
              v.size(), 1.0 / mean, sd * 1e3, maxDev * 1e3);
  EXPECT_NEAR(1.0 / mean, 50.0, 5.0);
  int heartbeats = 0;
  for (const auto& r : rows) heartbeats += r.code == dr::kHeartbeat;
  const double span = v.back().t - v.front().t;
  EXPECT_GE(heartbeats / span, 2.0) << heartbeats << " heartbeats in " << span << " s";

  // Values: the segments' body velocities after clamping to the robot file and its sign table.
  const RobotModel model = RobotModel::fromYaml(robot);
  const Trajectory written = Trajectory::readCsv(trajectory);
  int matched[3] = {0, 0, 0};
  for (const auto& c : v) {
    // Undo the signs: every command must lie within the limits.
    const double bx = c.vx * model.driver_signs.vx, by = c.vy * model.driver_signs.vy, w = c.wz * model.driver_signs.wz;
    EXPECT_LE(bx, model.max_vel_x + 1e-12);
    EXPECT_GE(bx, -model.max_vel_x_backwards - 1e-12);
    EXPECT_LE(std::fabs(by), model.max_vel_y + 1e-12);
    EXPECT_LE(std::fabs(w), model.max_vel_theta + 1e-12);
    EXPECT_LE(std::hypot(bx, by), model.max_vel_trans + 1e-12);
    for (int s = 0; s < 3; ++s) {
      // What the bridge computes from the file: the mid-segment sample (all of a segment's samples
      // carry the same velocity and, outside the turn, the same yaw) in the body frame, clamped.
      const Segment& seg = kSegments[s];
      BodyVelocity b = toBodyFrame(written.sampleAt(0.5 * (seg.t0 + seg.t1)));
      clampToVelocityLimits(model, b.vx, b.vy, b.wz);
      if (c.vx == b.vx * model.driver_signs.vx && c.vy == b.vy * model.driver_signs.vy &&
          c.wz == b.wz * model.driver_signs.wz)
        ++matched[s];
    }
  }
  // Each segment lasts 0.7..1.2 s: at 50 Hz that is at least 30 commands of exactly its value.
  EXPECT_GE(matched[0], 45) << "segment A";
  EXPECT_GE(matched[1], 40) << "segment B (clamped to vx 1, total speed 1)";
  EXPECT_GE(matched[2], 25) << "segment C (yaw rate clamped to 1.5, sign -1)";
  EXPECT_GT(j["clamped_commands"].get<int>(), 60);
  EXPECT_EQ(j["setpoint_watchdog_trips"].get<int>(), 0);
  EXPECT_GT(j["odometry_received"].get<int>(), 100);
  EXPECT_TRUE(j.contains("final_position_error"));
}

TEST_F(DriveCommandTest, OdometryFeedbackEndsNearTheGoal) {
  // A plain straight line within the limits, driven closed loop on a noisy simulated body.
  Trajectory line;
  for (int k = 0; k <= 60; ++k) {
    TrajectorySample s;
    s.t = 0.05 * k;
    s.x = 0.4 * s.t;
    s.vx = 0.4;
    line.append(s);
  }
  const std::string path = dir.file("line.csv");
  line.writeCsv(path);
  auto sim = std::make_unique<ChildProcess>(
      std::vector<std::string>{KINONAV_SIMROBOT, "--listen", robotPort, "--state-to", statePort, "--robot", robot,
                               "--noise", "0.05", "--seed", "3", "--duration", "60"},
      dir.file("simrobot.out"));
  ASSERT_TRUE(sim->waitForOutput("listening on", 10.0)) << sim->output();
  auto args = driveArgs(path);
  args.insert(args.end(), {"--feedback", "odometry", "--settle", "1.5"});
  ChildProcess drive(args, dir.file("drive.out"));
  ASSERT_EQ(drive.wait(30.0), 0) << drive.output();
  const std::string out = drive.output();
  const auto j = nlohmann::json::parse(out.substr(out.find('{')));
  std::printf("[ drive    ] closed loop: final position error %.3f m, yaw error %.3f rad\n",
              j["final_position_error"].get<double>(), j["final_yaw_error"].get<double>());
  EXPECT_LT(j["final_position_error"].get<double>(), 0.05);
  EXPECT_LT(j["final_yaw_error"].get<double>(), 0.05);
  EXPECT_EQ(j["odometry_watchdog_trips"].get<int>(), 0);
  sim->signal(SIGINT);
  EXPECT_EQ(sim->wait(10.0), 0);
}

TEST_F(DriveCommandTest, KilledBridgeLeavesTheRobotToItsOwnTimeout) {
  const std::string log = dir.file("commands.csv");
  auto sim = startSimrobot(log);
  ChildProcess drive(driveArgs(trajectory), dir.file("drive.out"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));  // inside segment A
  drive.signal(SIGKILL);                                           // no zeros, no manual mode
  EXPECT_EQ(drive.wait(5.0), 128 + SIGKILL);
  // Listen on the dead bridge's state port: the robot's body velocity decays to zero.
  UdpSocket state(Ipv4Endpoint::parse(statePort));
  double vx = 1.0;
  const double end = steadyNow() + 3.0;
  while (steadyNow() < end && std::fabs(vx) > 1e-3) {
    state.waitReadable(50000000);
    std::uint8_t b[256];
    long n;
    while ((n = state.receive(b, sizeof b)) >= 0) {
      const auto p = dr::parseState(b, static_cast<std::size_t>(n));
      if (p.error == dr::PacketError::kNone) vx = p.odometry.vx_body;
    }
  }
  EXPECT_LT(std::fabs(vx), 1e-3);
  sim->signal(SIGTERM);
  ASSERT_EQ(sim->wait(10.0), 0);
  const std::string out = sim->output();
  const auto at = out.find("stopped ");
  ASSERT_NE(at, std::string::npos) << out;
  const double ms = std::stod(out.substr(out.find("command timeout: stopped ") + 25));
  std::printf("[ drive    ] killed bridge: the simulated robot stopped %.1f ms after the last command\n", ms);
  EXPECT_GE(ms, 250.0);
  EXPECT_LE(ms, 290.0);
  const auto rows = readLog(log);
  ASSERT_FALSE(rows.empty());
  EXPECT_NE(rows.back().code, dr::kManualMode);  // it really died without a goodbye
}

TEST_F(DriveCommandTest, SigintStopsTheRobotWithZerosAndManualMode) {
  const std::string log = dir.file("commands.csv");
  auto sim = startSimrobot(log);
  ChildProcess drive(driveArgs(trajectory), dir.file("drive.out"));
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  drive.signal(SIGINT);
  EXPECT_EQ(drive.wait(5.0), 1) << drive.output();
  EXPECT_NE(drive.output().find("interrupted"), std::string::npos) << drive.output();
  sim->signal(SIGTERM);
  ASSERT_EQ(sim->wait(10.0), 0);
  EXPECT_EQ(sim->output().find("command timeout:"), std::string::npos) << sim->output();
  const auto rows = readLog(log);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.back().code, dr::kManualMode);
  const auto v = triples(rows);
  ASSERT_GE(v.size(), 10u);
  EXPECT_EQ(v.back().vx, 0.0);
  EXPECT_NE(v[v.size() / 2].vx, 0.0);  // it was moving before
}

struct BadCase {
  std::vector<std::string> args;  // replacing / adding to the good ones
  std::string expected;           // part of the message
};

TEST_F(DriveCommandTest, BadInputExitsTwoNamingTheCulprit) {
  const std::string badCsv = dir.write("bad.csv", "t,x,y,yaw,vx,vy,wz,ax,ay\n0,0,0,0,0,0,0,0,0\n0.1,0,0,0,nan,0,0,0,0\n");
  const std::string oneSample = dir.write("one.csv", "t,x,y,yaw,vx,vy,wz,ax,ay\n0,0,0,0,0,0,0,0,0\n");
  const std::string badRobot = dir.write("bad.yaml", std::string(kRobotYaml) + "max_vel_z: 3\n");
  const std::string badSign = dir.write("sign.yaml", std::string(kRobotYaml).replace(
                                                         std::string(kRobotYaml).find("vy: -1"), 6, "vy: 2"));
  const std::vector<BadCase> cases = {
      {{"--trajectory", dir.file("missing.csv")}, "missing.csv"},
      {{"--trajectory", badCsv}, "line 3"},
      {{"--trajectory", oneSample}, "at least 2 samples"},
      {{"--robot", badRobot}, "max_vel_z"},
      {{"--robot", badSign}, "driver.sign.vy"},
      {{"--driver", "unitree"}, "unknown driver 'unitree'"},
      {{"--robot-address", "localhost:43893"}, "'localhost' is not a numeric IPv4 address"},
      {{"--robot-address", "127.0.0.1:0"}, "port 0"},
      {{"--listen", "127.0.0.1:99999"}, "'99999'"},
      {{"--feedback", "gps"}, "'gps'"},
      {{"--rate", "0"}, "--rate"},
      {{"--rate", "fast"}, "'fast'"},
      {{"--setpoint-timeout-ms", "10"}, "setpoint period"},
      {{"--odometry-timeout-ms", "100"}, "only meaningful with --feedback odometry"},
      {{"--bogus", "1"}, "unknown option '--bogus'"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = driveArgs(trajectory);
    for (std::size_t i = 0; i < c.args.size(); i += 2) {
      auto it = std::find(args.begin(), args.end(), c.args[i]);
      if (it != args.end() && i + 1 < c.args.size()) *(it + 1) = c.args[i + 1];
      else args.insert(args.end(), c.args.begin() + i, c.args.begin() + i + std::min<std::size_t>(2, c.args.size() - i));
    }
    ChildProcess p(args, dir.file("bad.out"));
    EXPECT_EQ(p.wait(10.0), 2) << c.expected << "\n" << p.output();
    EXPECT_NE(p.output().find(c.expected), std::string::npos) << "expected '" << c.expected << "' in:\n" << p.output();
  }
  // Missing required options.
  ChildProcess bare({KINONAV_CLI, "drive"}, dir.file("bare.out"));
  EXPECT_EQ(bare.wait(10.0), 2);
  EXPECT_NE(bare.output().find("--trajectory"), std::string::npos) << bare.output();
  // The simulated robot checks its options the same way.
  for (const auto& c : std::vector<BadCase>{{{"--listen", "nowhere"}, "--listen"},
                                            {{"--timeout-ms", "-5"}, "--timeout-ms"},
                                            {{"--robot", badRobot}, "max_vel_z"},
                                            {{"--log", dir.file("no/such/dir/log.csv")}, "does not exist"}}) {
    std::vector<std::string> args = {KINONAV_SIMROBOT, "--duration", "1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    ChildProcess p(args, dir.file("badsim.out"));
    EXPECT_EQ(p.wait(10.0), 2) << p.output();
    EXPECT_NE(p.output().find(c.expected), std::string::npos) << p.output();
    EXPECT_NE(p.output().find("kinonav-simrobot"), std::string::npos) << p.output();
  }
}

TEST_F(DriveCommandTest, FeedbackWithoutARobotFailsCleanly) {
  auto args = driveArgs(trajectory);
  args.insert(args.end(), {"--feedback", "odometry", "--wait-odometry", "0.3"});
  ChildProcess p(args, dir.file("nobody.out"));
  EXPECT_EQ(p.wait(10.0), 1) << p.output();
  EXPECT_NE(p.output().find("no odometry"), std::string::npos) << p.output();
}

}  // namespace
}  // namespace kinonav
