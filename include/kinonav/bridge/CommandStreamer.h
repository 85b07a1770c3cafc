#pragma once
/// \file
/// Fixed-rate velocity streaming with heartbeat, limits, sign table and watchdogs.

#include "kinonav/bridge/Driver.h"
#include "kinonav/robot/Odometry.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <thread>

namespace kinonav::bridge {

struct CommandStreamerParams {
  double rate_hz = 50.0;           ///< velocity commands per second (robots want >= 20)
  double heartbeat_hz = 5.0;       ///< heartbeats per second (DeepRobotics wants >= 2)
  double setpoint_timeout = 0.2;   ///< [s] a setpoint older than this is replaced by zero
  /// [s] zero velocity when no odometry arrived for this long (or none yet); <= 0 disables
  /// the check for open-loop use.
  double odometry_timeout = 0.5;
  bool enter_autonomous_on_start = true;  ///< send the autonomous-mode switch before streaming
  bool manual_on_exit = true;             ///< send the manual-mode switch after the final zeros
  int exit_zero_commands = 3;             ///< zero commands sent (one per period) when stopping
  /// When odometry returns after the odometry watchdog tripped (the link or the robot was gone
  /// for longer than odometry_timeout; a restarted motion host boots in manual mode), send the
  /// autonomous-mode switch this many times, one per period. 0 = never (an operator's manual mode
  /// is not overridden; a remote does not silence the robot's state, a lost link does).
  int reenter_autonomous_repeats = 0;
  /// Stop when this flag becomes true (e.g. &SignalStop::flag()); nullptr = only stop().
  const std::atomic<bool>* stop_flag = nullptr;
  /// Throws std::invalid_argument naming the parameter.
  void validate() const;
};

struct CommandStreamerStats {
  std::uint64_t cycles = 0;                   ///< velocity commands sent (one per period)
  std::uint64_t zero_cycles = 0;              ///< of which zero because of a watchdog / no setpoint
  std::uint64_t clamped_cycles = 0;           ///< of which changed by the limits
  std::uint64_t heartbeats = 0;
  std::uint64_t setpoint_watchdog_trips = 0;  ///< fresh -> stale transitions of the setpoint
  std::uint64_t odometry_watchdog_trips = 0;  ///< fresh -> stale transitions of odometry
  std::uint64_t rejected_setpoints = 0;       ///< non-finite setpoints ignored
  std::uint64_t autonomous_reentries = 0;     ///< odometry returned after a trip: autonomous mode re-sent
  std::uint64_t missed_deadlines = 0;         ///< periods skipped because the loop was late
  double max_lateness = 0.0;                  ///< [s] worst wake-up delay after a deadline
  DriverStats driver;                         ///< packets sent, inbound dropped, odometry
};

/// Streams the newest setpoint to a Driver at a fixed rate from its own thread, whatever
/// rate the planner sets setpoints at. Each period: drain odometry, choose the setpoint or
/// zero (watchdogs), clamp to the robot's limits (clampToVelocityLimits), apply the
/// robot's driver sign table, send; heartbeats on their own timer. Deadlines are absolute on
/// CLOCK_MONOTONIC (period added to the previous deadline). On stop() or the stop flag the
/// thread sends zeros, then the manual-mode switch, and ends. The loop does not allocate.
class CommandStreamer {
public:
  /// \p driver must outlive the streamer; the streamer installs the driver's odometry callback
  /// (one streamer per driver at a time). Throws std::invalid_argument for bad parameters.
  CommandStreamer(Driver& driver, const RobotModel& robot, CommandStreamerParams params = {});
  ~CommandStreamer();  ///< stop()
  CommandStreamer(const CommandStreamer&) = delete;
  CommandStreamer& operator=(const CommandStreamer&) = delete;

  /// Switches the robot to autonomous mode (if configured) and starts the thread. Once only.
  void start();
  /// Asks the thread to stop, waits for the final zeros and mode switch. Idempotent.
  void stop();
  /// True from start() until the thread finished (after stop() or the stop flag).
  bool running() const { return running_.load(std::memory_order_acquire); }

  /// Sets the body-frame velocity setpoint (before limits and signs), time-stamped now.
  /// Returns false (and keeps the old one) when a component is not finite.
  bool setSetpoint(const BodyVelocity& v);
  /// Drops the setpoint: zeros from the next period on (not a watchdog trip).
  void clearSetpoint();

  /// Newest odometry, if any arrived; \p age_s receives its age on the local clock.
  bool latestOdometry(Odometry& out, double* age_s = nullptr) const;
  /// Odometry reports received so far.
  std::uint64_t odometryCount() const;

  CommandStreamerStats stats() const;
  const CommandStreamerParams& params() const { return params_; }

private:
  void loop();
  void sendCycle(std::int64_t now_ns);
  void sendFinalZeros(std::int64_t next_ns);

  Driver& driver_;
  RobotModel robot_;
  CommandStreamerParams params_;
  std::int64_t period_ns_, heartbeat_ns_, setpoint_timeout_ns_, odometry_timeout_ns_;

  mutable std::mutex setpoint_mutex_;  // guards the four fields below; held for a few loads
  BodyVelocity setpoint_;
  std::int64_t setpoint_ns_ = 0;
  bool have_setpoint_ = false;

  mutable std::mutex odometry_mutex_;
  Odometry odometry_;
  std::int64_t odometry_ns_ = 0;
  std::uint64_t odometry_count_ = 0;

  std::thread thread_;
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> running_{false};
  bool started_ = false;

  // Thread-local watchdog states (loop thread only).
  bool setpoint_fresh_ = false, odometry_fresh_ = false, odometry_lost_ = false;
  int mode_repeats_left_ = 0;
  std::int64_t next_heartbeat_ns_ = 0;

  std::atomic<std::uint64_t> cycles_{0}, zero_cycles_{0}, clamped_cycles_{0}, heartbeats_{0}, setpoint_trips_{0},
      odometry_trips_{0}, rejected_{0}, missed_{0}, reentries_{0};
  std::atomic<std::int64_t> max_lateness_ns_{0};
};

}  // namespace kinonav::bridge
