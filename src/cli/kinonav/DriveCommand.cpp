// kinonav drive: follows a planned trajectory on a robot through the driver bridge, open loop
// (body-frame feed-forward of the trajectory's velocities) or with odometry feedback.

#include "CommandLine.h"

#include "kinonav/bridge/CommandStreamer.h"
#include "kinonav/bridge/DeepRoboticsDriver.h"
#include "kinonav/bridge/Ipv4Endpoint.h"
#include "kinonav/bridge/MonotonicClock.h"
#include "kinonav/bridge/SignalStop.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kinonav::cli {
namespace {

constexpr double kSetpointRate = 25.0;  // planner-side update rate; the streamer sends at --rate

/// Rigid transform of the plane: p' = R(yaw) p + (x, y).
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
  Pose2 compose(const Pose2& b) const {
    const Eigen::Vector2d p = PlaneRotation(yaw).placeAt(x, y, b.x, b.y);
    return {p.x(), p.y(), normalizeAngle(yaw + b.yaw)};
  }
  Pose2 inverse() const {
    const Eigen::Vector2d p = PlaneRotation(yaw).toBody(x, y);
    return {-p.x(), -p.y(), normalizeAngle(-yaw)};
  }
};

/// Pose-error feedback around the trajectory's feed-forward (world frame), bounded:
///   v_w = v_ref + sat(k_p (p_ref - p^), max_linear),  w = w_ref + sat(k_yaw (yaw_ref - yaw^), max_angular),
/// then rotated into the body frame by the measured yaw. p^, yaw^ is the measured pose carried
/// ahead by the measured velocity over `lookahead` (the robot's velocity lag plus latency): a
/// robot that is merely late, still catching up with its command, is not "corrected", which
/// would make it overshoot when the trajectory stops.
struct FeedbackLaw {
  double k_p = 1.0;           // [1/s]
  double k_yaw = 1.5;         // [1/s]
  double max_linear = 0.3;    // [m/s] largest correction
  double max_angular = 0.5;   // [rad/s]
  double lookahead = 0.2;     // [s]

  BodyVelocity operator()(const TrajectorySample& ref, const Pose2& pose, double vx_world, double vy_world,
                          double yaw_rate) const {
    const Pose2 measured{pose.x + vx_world * lookahead, pose.y + vy_world * lookahead,
                         normalizeAngle(pose.yaw + yaw_rate * lookahead)};
    double cx = k_p * (ref.x - measured.x), cy = k_p * (ref.y - measured.y);
    const double n = std::hypot(cx, cy);
    if (n > max_linear) {
      cx *= max_linear / n;
      cy *= max_linear / n;
    }
    const double cw = std::clamp(k_yaw * angleDifference(ref.yaw, measured.yaw), -max_angular, max_angular);
    TrajectorySample cmd;
    cmd.yaw = pose.yaw;
    cmd.vx = ref.vx + cx;
    cmd.vy = ref.vy + cy;
    cmd.wz = ref.wz + cw;
    return toBodyFrame(cmd);
  }
};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

bridge::Ipv4Endpoint endpointOption(const CommandLine& cl, const std::string& name, const std::string& fallback,
                                    bool allowPortZero) {
  const std::string text = cl.valueOr(name, fallback);
  bridge::Ipv4Endpoint e;
  std::string why;
  if (!bridge::Ipv4Endpoint::tryParse(text, e, &why)) cl.fail("option '--" + name + "': " + why);
  if (!allowPortZero && e.port == 0) cl.fail("option '--" + name + "': port 0 is not a destination, got '" + text + "'");
  return e;
}

double boundedOption(const CommandLine& cl, const std::string& name, double fallback, double lo, double hi) {
  const double v = cl.number(name, fallback);
  if (!(v >= lo && v <= hi))
    cl.fail("option '--" + name + "': must be in [" + fixed(lo, 3) + ", " + fixed(hi, 3) + "], got '" +
            cl.valueOr(name, fixed(fallback, 3)) + "'");
  return v;
}

Pose2 poseOf(const Odometry& o) { return {o.x, o.y, o.yaw}; }
Pose2 poseOf(const TrajectorySample& s) { return {s.x, s.y, s.yaw}; }

int run(const std::vector<std::string>& args) {
  CommandLine cl(
      "drive",
      "kinonav drive --trajectory FILE.csv --robot YAML --driver deeprobotics --robot-address HOST:PORT "
      "[--listen HOST:PORT] [--rate HZ] [--feedback none|odometry] [--json]",
      "Follows a planned trajectory (CSV t,x,y,yaw,vx,vy,wz,ax,ay) on a robot through the driver bridge:\n"
      "a fixed-rate command stream with heartbeat, the robot file's limits and driver sign table, and\n"
      "watchdogs (zero velocity on a stale setpoint or, with odometry feedback, stale odometry). With\n"
      "--feedback none the trajectory's velocities are sent as body-frame feed-forward; with odometry\n"
      "a bounded pose-error correction is added, in the trajectory's frame aligned at the start pose.\n"
      "Ctrl-C stops the robot (zeros, then manual mode). See docs/driver-protocol.md before using a\n"
      "real robot.",
      {{"trajectory", "FILE.csv", "planned trajectory (kinonav plan writes one)"},
       {"robot", "YAML", "robot file: limits and driver.sign"},
       {"driver", "NAME", "robot protocol: deeprobotics"},
       {"robot-address", "HOST:PORT", "the robot's command address (DeepRobotics: 192.168.1.120:43893)"},
       {"listen", "HOST:PORT", "local address for the robot's state packets (default 127.0.0.1:43897)"},
       {"rate", "HZ", "command stream rate (default 50)"},
       {"heartbeat", "HZ", "heartbeat rate (default 5)"},
       {"feedback", "MODE", "none (open loop, default) or odometry"},
       {"setpoint-timeout-ms", "MS", "zero velocity when the setpoint is older (default 200)"},
       {"odometry-timeout-ms", "MS", "with --feedback odometry: zero velocity when odometry is older (default 500)"},
       {"wait-odometry", "S", "how long to wait for the first odometry (default 2 with feedback, 0.5 without)"},
       {"lookahead", "S", "with --feedback odometry: predict the measured pose S seconds ahead (default 0.2)"},
       {"settle", "S", "after the trajectory's end: hold (feedback) or send zeros for S seconds (default 1 with feedback, 0.5 without)"},
       {"json", "", "print the summary as JSON instead of text"}});
  if (!cl.parse(args)) return kExitOk;

  const std::string trajPath = cl.value("trajectory");
  const std::string robotPath = cl.value("robot");
  const std::string driverName = cl.value("driver");
  if (driverName != "deeprobotics")
    cl.fail("option '--driver': unknown driver '" + driverName + "' (known: deeprobotics)");
  bridge::DeepRoboticsDriverConfig config;
  config.robot = endpointOption(cl, "robot-address", "", false);
  config.local = endpointOption(cl, "listen", "127.0.0.1:43897", true);
  const std::string feedback = cl.valueOr("feedback", "none");
  if (feedback != "none" && feedback != "odometry")
    cl.fail("option '--feedback': expected 'none' or 'odometry', got '" + feedback + "'");
  const bool closedLoop = feedback == "odometry";
  bridge::CommandStreamerParams params;
  params.rate_hz = boundedOption(cl, "rate", 50.0, 1.0, 1000.0);
  params.heartbeat_hz = boundedOption(cl, "heartbeat", 5.0, 0.5, 100.0);
  params.setpoint_timeout = boundedOption(cl, "setpoint-timeout-ms", 200.0, 1.0, 5000.0) * 1e-3;
  params.odometry_timeout = closedLoop ? boundedOption(cl, "odometry-timeout-ms", 500.0, 1.0, 10000.0) * 1e-3 : 0.0;
  if (!closedLoop && cl.has("odometry-timeout-ms"))
    cl.fail("option '--odometry-timeout-ms': only meaningful with --feedback odometry");
  const double waitOdometry = boundedOption(cl, "wait-odometry", closedLoop ? 2.0 : 0.5, 0.0, 60.0);
  const double settle = boundedOption(cl, "settle", closedLoop ? 1.0 : 0.5, 0.0, 60.0);
  const double lookahead = boundedOption(cl, "lookahead", 0.2, 0.0, 2.0);
  if (!closedLoop && cl.has("lookahead")) cl.fail("option '--lookahead': only meaningful with --feedback odometry");
  if (params.setpoint_timeout * kSetpointRate <= 1.0)
    cl.fail("option '--setpoint-timeout-ms': must exceed the setpoint period of " + fixed(1e3 / kSetpointRate, 0) +
            " ms, got '" + cl.value("setpoint-timeout-ms") + "'");

  const Trajectory traj = Trajectory::readCsv(trajPath);
  if (traj.size() < 2) throw InputError(trajPath, "", "a trajectory to drive needs at least 2 samples, got 1");
  const RobotModel robot = RobotModel::fromYaml(robotPath);

  std::unique_ptr<bridge::DeepRoboticsDriver> driver;
  try {
    driver = std::make_unique<bridge::DeepRoboticsDriver>(config);
  } catch (const std::runtime_error& e) {
    cl.fail(std::string("option '--listen': ") + e.what());
  }
  bridge::SignalStop::reset();
  bridge::SignalStop::install();
  params.stop_flag = &bridge::SignalStop::flag();
  bridge::CommandStreamer streamer(*driver, robot, params);
  streamer.start();

  // Odometry frame -> trajectory frame: the first odometry pose is taken to be the trajectory's
  // start pose (a robot's odometry starts wherever it was switched on).
  std::optional<Pose2> odomToPlan;
  {
    const double until = bridge::monotonicSeconds() + waitOdometry;
    Odometry o;
    while (!streamer.latestOdometry(o) && bridge::monotonicSeconds() < until && !bridge::SignalStop::requested())
      bridge::sleepUntil(bridge::monotonicNanoseconds() + 5000000);
    if (streamer.latestOdometry(o)) odomToPlan = poseOf(traj.front()).compose(poseOf(o).inverse());
  }
  if (closedLoop && !odomToPlan) {
    streamer.stop();
    std::cerr << "kinonav drive: no odometry from " << config.robot.toString() << " on " << config.local.toString()
              << " within " << fixed(waitOdometry, 1) << " s; robot stopped (zeros and manual mode sent)\n";
    return kExitInternal;
  }
  // Latest odometry in the trajectory frame (pose; world velocity rotated along).
  struct Measured {
    Pose2 pose;
    double vx = 0.0, vy = 0.0, wz = 0.0;
  };
  auto measured = [&](double* age) -> std::optional<Measured> {
    Odometry o;
    if (!odomToPlan || !streamer.latestOdometry(o, age)) return std::nullopt;
    const Eigen::Vector2d v = PlaneRotation(odomToPlan->yaw).toWorld(o.vx_world, o.vy_world);
    return Measured{odomToPlan->compose(poseOf(o)), v.x(), v.y(), o.yaw_rate};
  };

  FeedbackLaw law;
  law.lookahead = lookahead;
  const double t0 = traj.startTime(), duration = traj.duration();
  const std::int64_t period = bridge::toNanoseconds(1.0 / kSetpointRate);
  const std::int64_t start = bridge::monotonicNanoseconds();
  std::int64_t next = start;
  TrajectorySample hold = traj.back();
  hold.vx = hold.vy = hold.wz = 0.0;
  bool interrupted = false;
  for (;;) {
    if (bridge::SignalStop::requested() || !streamer.running()) {
      interrupted = true;
      break;
    }
    const double t = static_cast<double>(bridge::monotonicNanoseconds() - start) * 1e-9;
    if (t > duration + settle) break;
    const bool following = t <= duration;
    const TrajectorySample ref = following ? traj.sampleAt(t0 + t) : hold;
    BodyVelocity cmd{0.0, 0.0, 0.0};
    if (closedLoop) {
      if (const auto m = measured(nullptr)) cmd = law(ref, m->pose, m->vx, m->vy, m->wz);
    } else if (following) {
      cmd = toBodyFrame(ref);
    }
    streamer.setSetpoint(cmd);
    next += period;
    bridge::sleepUntil(next);
  }
  const double driven = static_cast<double>(bridge::monotonicNanoseconds() - start) * 1e-9;
  streamer.stop();

  const bridge::CommandStreamerStats s = streamer.stats();
  double age = 0.0;
  const std::optional<Measured> last = measured(&age);
  const bool haveFinal = last.has_value();
  const Pose2 finalPose = haveFinal ? last->pose : Pose2{};
  const Pose2 goal = poseOf(traj.back());
  const double posErr = std::hypot(finalPose.x - goal.x, finalPose.y - goal.y);
  const double yawErr = std::fabs(angleDifference(finalPose.yaw, goal.yaw));

  if (cl.has("json")) {
    nlohmann::json j;
    j["trajectory"] = trajPath;
    j["robot"] = robot.name;
    j["driver"] = driverName;
    j["robot_address"] = config.robot.toString();
    j["listen"] = driver->localEndpoint().toString();
    j["feedback"] = feedback;
    j["interrupted"] = interrupted;
    j["trajectory_duration"] = duration;
    j["duration"] = driven;
    j["rate_hz"] = params.rate_hz;
    j["packets_sent"] = s.driver.packets_sent;
    j["send_failures"] = s.driver.send_failures;
    j["velocity_commands"] = s.cycles;
    j["zero_commands"] = s.zero_cycles;
    j["clamped_commands"] = s.clamped_cycles;
    j["heartbeats"] = s.heartbeats;
    j["setpoint_watchdog_trips"] = s.setpoint_watchdog_trips;
    j["odometry_watchdog_trips"] = s.odometry_watchdog_trips;
    j["missed_deadlines"] = s.missed_deadlines;
    j["max_lateness"] = s.max_lateness;
    j["odometry_received"] = s.driver.odometry_received;
    j["inbound_rejected"] = s.driver.inbound_rejected;
    j["inbound_foreign"] = s.driver.inbound_foreign;
    if (haveFinal) {
      j["final_pose"] = {finalPose.x, finalPose.y, finalPose.yaw};
      j["final_position_error"] = posErr;
      j["final_yaw_error"] = yawErr;
      j["final_odometry_age"] = age;
    }
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "drive     " << trajPath << " on " << robot.name << " via " << driverName << " at "
              << config.robot.toString() << " (state on " << driver->localEndpoint().toString() << "), feedback "
              << feedback << (interrupted ? ", INTERRUPTED" : "") << "\n"
              << "duration  " << fixed(driven, 2) << " s (trajectory " << fixed(duration, 2) << " s + settle "
              << fixed(settle, 2) << " s)\n"
              << "stream    " << s.cycles << " velocity commands at " << fixed(params.rate_hz, 0) << " Hz ("
              << s.zero_cycles << " zero, " << s.clamped_cycles << " clamped), " << s.heartbeats << " heartbeats, "
              << s.driver.packets_sent << " packets (" << s.driver.send_failures << " failed), "
              << s.missed_deadlines << " missed deadlines\n"
              << "watchdog  " << s.setpoint_watchdog_trips << " stale-setpoint trips, " << s.odometry_watchdog_trips
              << " stale-odometry trips\n"
              << "inbound   " << s.driver.odometry_received << " odometry, " << s.driver.inbound_rejected
              << " rejected, " << s.driver.inbound_foreign << " from other senders\n";
    if (haveFinal)
      std::cout << "final     pose (" << fixed(finalPose.x, 3) << ", " << fixed(finalPose.y, 3) << ", "
                << fixed(finalPose.yaw, 3)
                << "), error " << fixed(posErr, 3) << " m, " << fixed(yawErr, 3) << " rad (trajectory frame, aligned at start)\n";
    else
      std::cout << "final     no odometry: pose error unknown\n";
  }
  bridge::SignalStop::uninstall();
  if (interrupted) {
    std::cerr << "kinonav drive: interrupted; robot stopped (zeros and manual mode sent)\n";
    return kExitInternal;
  }
  return kExitOk;
}

const CommandRegistrar registrar("drive", "follow a trajectory on a robot through the driver bridge", run);

}  // namespace
}  // namespace kinonav::cli
