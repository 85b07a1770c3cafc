#include "kinonav/navigation/BridgeRobotBackend.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"

#include <cmath>
#include <stdexcept>
#include <thread>

namespace kinonav {

bridge::Ipv4Endpoint BridgeRobotBackend::parseEndpoint(const std::string& text, const std::string& option) {
  bridge::Ipv4Endpoint e;
  std::string why;
  if (!bridge::Ipv4Endpoint::tryParse(text, e, &why)) throw InputError(option, "", why + ", got '" + text + "'");
  if (e.port == 0) throw InputError(option, "", "port 0 is not a destination, got '" + text + "'");
  return e;
}

BridgeRobotBackend::BridgeRobotBackend(const RobotModel& robot, const bridge::Ipv4Endpoint& robotEndpoint,
                                       PlanarPose mapStart, BridgeRobotBackendParams params)
    : robotEndpoint_(robotEndpoint), mapStart_(mapStart), params_(params) {
  bridge::DeepRoboticsDriverConfig config;
  config.robot = robotEndpoint;
  config.local = params.local;
  driver_ = std::make_unique<bridge::DeepRoboticsDriver>(config);
  bridge::CommandStreamerParams sp;
  sp.rate_hz = params.stream_rate_hz;
  sp.reenter_autonomous_repeats = params.mode_repeats;  // a restarted motion host boots in manual mode
  streamer_ = std::make_unique<bridge::CommandStreamer>(*driver_, robot, sp);
  streamer_->start();
  start_ = std::chrono::steady_clock::now();
}

void BridgeRobotBackend::waitForOdometry() {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(params_.connect_timeout);
  Odometry first;
  while (!streamer_->latestOdometry(first)) {
    if (std::chrono::steady_clock::now() > deadline)
      throw std::runtime_error("bridge: no odometry from " + robotEndpoint_.toString() + " on " +
                               localEndpoint().toString() + " within " + std::to_string(params_.connect_timeout) +
                               " s (is kinonav-simrobot running and sending its state there?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  odomX0_ = first.x;
  odomY0_ = first.y;
  odomYaw0_ = first.yaw;
  for (int i = 0; i < params_.mode_repeats; ++i) {
    driver_->setMode(bridge::DriverMode::kAutonomous);  // the driver's sends are thread-safe
    std::this_thread::sleep_for(std::chrono::duration<double>(params_.mode_repeat_period));
  }
  start_ = std::chrono::steady_clock::now();
}

BridgeRobotBackend::~BridgeRobotBackend() {
  if (streamer_) streamer_->stop();
}

double BridgeRobotBackend::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void BridgeRobotBackend::setCommand(const BodyVelocity& command) { streamer_->setSetpoint(command); }

void BridgeRobotBackend::advanceTo(double t) {
  const auto due = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(t));
  std::this_thread::sleep_until(due);
}

Odometry BridgeRobotBackend::odometry() const {
  Odometry o;
  streamer_->latestOdometry(o);
  // map <- odom: rotate by (start yaw - first odometry yaw) about the first odometry position.
  const double dYaw = mapStart_.yaw - odomYaw0_;
  const PlaneRotation odomToMap(dYaw);
  const Eigen::Vector2d position = odomToMap.placeAt(mapStart_.x, mapStart_.y, o.x - odomX0_, o.y - odomY0_);
  Odometry m = o;
  m.x = position.x();
  m.y = position.y();
  m.yaw = normalizeAngle(o.yaw + dYaw);
  const Eigen::Vector2d velocity = odomToMap.toWorld(o.vx_world, o.vy_world);
  m.vx_world = velocity.x();
  m.vy_world = velocity.y();
  m.stamp = now();
  return m;
}

}  // namespace kinonav
