#pragma once
/// \file
/// The robot-facing side of the bridge: one backend per vendor protocol (DeepRoboticsDriver;
/// a Unitree backend would be another Driver in its own file).

#include "kinonav/robot/Odometry.h"

#include <cstdint>
#include <functional>

namespace kinonav::bridge {

/// Mode switches every legged robot offers in some form.
enum class DriverMode {
  kAutonomous,   ///< velocity commands from the bridge are obeyed
  kManual,       ///< the operator's remote is in charge again
  kStandToggle,  ///< stand up / lie down (a toggle on DeepRobotics robots)
};
const char* toString(DriverMode m);

/// Traffic counters of a driver.
struct DriverStats {
  std::uint64_t packets_sent = 0;       ///< datagrams (or messages) handed to the transport
  std::uint64_t send_failures = 0;      ///< of which the transport refused
  std::uint64_t odometry_received = 0;  ///< valid odometry reports delivered
  std::uint64_t inbound_rejected = 0;   ///< from the robot's address but malformed (see the backend's reasons)
  std::uint64_t inbound_foreign = 0;    ///< from any other sender, dropped unread
  std::uint64_t inbound_stale = 0;      ///< valid but not newer than odometry already delivered
  std::uint64_t inboundDropped() const { return inbound_rejected + inbound_foreign + inbound_stale; }
};

/// A robot connection. Commands are body-frame (x forward, y left, REP-103) and are sent as
/// given: clamping and sign conventions are the caller's (CommandStreamer's) job. While a
/// CommandStreamer runs, only its thread calls the driver; stats() may be called from any
/// thread. Implementations must not allocate in sendVelocity / sendHeartbeat / poll.
class Driver {
public:
  using OdometryCallback = std::function<void(const Odometry&)>;

  virtual ~Driver() = default;
  /// Backend name as the CLI spells it ("deeprobotics").
  virtual const char* name() const = 0;
  /// One velocity command (vx, vy [m/s], wz [rad/s]); false if any part failed to go out.
  virtual bool sendVelocity(double vx, double vy, double wz) = 0;
  /// The keep-alive the robot expects.
  virtual bool sendHeartbeat() = 0;
  virtual bool setMode(DriverMode mode) = 0;
  /// The robot's own (soft) emergency stop.
  virtual bool emergencyStop() = 0;
  /// Reads everything pending without blocking; delivers each valid odometry report to the
  /// callback. Returns the number delivered.
  virtual int poll() = 0;
  virtual DriverStats stats() const = 0;

  /// Where poll() delivers odometry. Set it before streaming starts (not thread-safe).
  void setOdometryCallback(OdometryCallback callback) { callback_ = std::move(callback); }

protected:
  void deliverOdometry(const Odometry& o) {
    if (callback_) callback_(o);
  }

private:
  OdometryCallback callback_;
};

}  // namespace kinonav::bridge
