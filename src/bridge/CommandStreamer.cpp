#include "kinonav/bridge/CommandStreamer.h"

#include "kinonav/bridge/MonotonicClock.h"
#include "kinonav/robot/VelocityLimits.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav::bridge {

namespace {

void require(bool ok, const char* name, double value, const char* what) {
  if (!ok)
    throw std::invalid_argument(std::string("CommandStreamer: ") + name + " " + what + ", got " + std::to_string(value));
}

// sign * v, with +0.0 instead of -0.0 so that a zero command is the same bytes on every axis.
double signed0(int sign, double v) { return static_cast<double>(sign) * v + 0.0; }

void raiseMax(std::atomic<std::int64_t>& m, std::int64_t v) {
  std::int64_t cur = m.load(std::memory_order_relaxed);
  while (v > cur && !m.compare_exchange_weak(cur, v, std::memory_order_relaxed)) {
  }
}

}  // namespace

void CommandStreamerParams::validate() const {
  require(std::isfinite(rate_hz) && rate_hz > 0.0 && rate_hz <= 1000.0, "rate_hz", rate_hz, "must be in (0, 1000]");
  require(std::isfinite(heartbeat_hz) && heartbeat_hz > 0.0 && heartbeat_hz <= 1000.0, "heartbeat_hz", heartbeat_hz,
          "must be in (0, 1000]");
  require(std::isfinite(setpoint_timeout) && setpoint_timeout > 0.0, "setpoint_timeout", setpoint_timeout,
          "must be > 0");
  require(std::isfinite(odometry_timeout), "odometry_timeout", odometry_timeout, "must be finite (<= 0 disables)");
  require(exit_zero_commands >= 1 && exit_zero_commands <= 100, "exit_zero_commands", exit_zero_commands,
          "must be in 1..100");
  require(reenter_autonomous_repeats >= 0 && reenter_autonomous_repeats <= 100, "reenter_autonomous_repeats",
          reenter_autonomous_repeats, "must be in 0..100");
}

CommandStreamer::CommandStreamer(Driver& driver, const RobotModel& robot, CommandStreamerParams params)
    : driver_(driver), robot_(robot), params_(params) {
  params_.validate();
  period_ns_ = toNanoseconds(1.0 / params_.rate_hz);
  heartbeat_ns_ = toNanoseconds(1.0 / params_.heartbeat_hz);
  setpoint_timeout_ns_ = toNanoseconds(params_.setpoint_timeout);
  odometry_timeout_ns_ = params_.odometry_timeout > 0.0 ? toNanoseconds(params_.odometry_timeout) : 0;
  driver_.setOdometryCallback([this](const Odometry& o) {
    const std::int64_t now = monotonicNanoseconds();
    std::lock_guard<std::mutex> lock(odometry_mutex_);
    odometry_ = o;
    odometry_ns_ = now;
    ++odometry_count_;
  });
}

CommandStreamer::~CommandStreamer() {
  stop();
  driver_.setOdometryCallback(nullptr);
}

void CommandStreamer::start() {
  if (started_) throw std::logic_error("CommandStreamer::start: already started");
  started_ = true;
  if (params_.enter_autonomous_on_start) driver_.setMode(DriverMode::kAutonomous);
  running_.store(true, std::memory_order_release);
  thread_ = std::thread([this] { loop(); });
}

void CommandStreamer::stop() {
  stop_requested_.store(true, std::memory_order_release);
  if (thread_.joinable()) thread_.join();
}

bool CommandStreamer::setSetpoint(const BodyVelocity& v) {
  if (!std::isfinite(v.vx) || !std::isfinite(v.vy) || !std::isfinite(v.wz)) {
    rejected_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const std::int64_t now = monotonicNanoseconds();
  std::lock_guard<std::mutex> lock(setpoint_mutex_);
  setpoint_ = v;
  setpoint_ns_ = now;
  have_setpoint_ = true;
  return true;
}

void CommandStreamer::clearSetpoint() {
  std::lock_guard<std::mutex> lock(setpoint_mutex_);
  have_setpoint_ = false;
}

bool CommandStreamer::latestOdometry(Odometry& out, double* age_s) const {
  const std::int64_t now = monotonicNanoseconds();
  std::lock_guard<std::mutex> lock(odometry_mutex_);
  if (odometry_count_ == 0) return false;
  out = odometry_;
  if (age_s) *age_s = static_cast<double>(now - odometry_ns_) * 1e-9;
  return true;
}

std::uint64_t CommandStreamer::odometryCount() const {
  std::lock_guard<std::mutex> lock(odometry_mutex_);
  return odometry_count_;
}

void CommandStreamer::loop() {
  std::int64_t next = monotonicNanoseconds();
  next_heartbeat_ns_ = next;
  for (;;) {
    if (stop_requested_.load(std::memory_order_acquire)) break;
    if (params_.stop_flag && params_.stop_flag->load(std::memory_order_relaxed)) break;
    const std::int64_t now = monotonicNanoseconds();
    raiseMax(max_lateness_ns_, now - next);
    sendCycle(now);
    next += period_ns_;
    const std::int64_t after = monotonicNanoseconds();
    if (next <= after) {
      // Late by whole periods (a stalled machine): skip them rather than burst, keep the phase.
      const std::int64_t skipped = (after - next) / period_ns_ + 1;
      next += skipped * period_ns_;
      missed_.fetch_add(static_cast<std::uint64_t>(skipped), std::memory_order_relaxed);
    }
    sleepUntil(next);
  }
  sendFinalZeros(monotonicNanoseconds());
  running_.store(false, std::memory_order_release);
}

void CommandStreamer::sendCycle(std::int64_t now) {
  driver_.poll();  // odometry callback runs here, on this thread

  BodyVelocity sp;
  std::int64_t sp_ns;
  bool have;
  {
    std::lock_guard<std::mutex> lock(setpoint_mutex_);
    sp = setpoint_;
    sp_ns = setpoint_ns_;
    have = have_setpoint_;
  }
  const bool sp_fresh = have && now - sp_ns <= setpoint_timeout_ns_;
  if (setpoint_fresh_ && !sp_fresh && have) setpoint_trips_.fetch_add(1, std::memory_order_relaxed);
  setpoint_fresh_ = sp_fresh;

  bool odometry_ok = true;
  if (odometry_timeout_ns_ > 0) {
    std::int64_t o_ns;
    {
      std::lock_guard<std::mutex> lock(odometry_mutex_);
      o_ns = odometry_count_ > 0 ? odometry_ns_ : 0;
    }
    const bool fresh = o_ns != 0 && now - o_ns <= odometry_timeout_ns_;
    if (odometry_fresh_ && !fresh) {
      odometry_trips_.fetch_add(1, std::memory_order_relaxed);
      odometry_lost_ = true;
    }
    if (!odometry_fresh_ && fresh && odometry_lost_ && params_.reenter_autonomous_repeats > 0) {
      mode_repeats_left_ = params_.reenter_autonomous_repeats;
      reentries_.fetch_add(1, std::memory_order_relaxed);
    }
    odometry_fresh_ = fresh;
    odometry_ok = fresh;
  }

  double vx = 0.0, vy = 0.0, wz = 0.0;
  if (sp_fresh && odometry_ok) {
    vx = sp.vx;
    vy = sp.vy;
    wz = sp.wz;
    if (clampToVelocityLimits(robot_, vx, vy, wz)) clamped_cycles_.fetch_add(1, std::memory_order_relaxed);
  } else {
    zero_cycles_.fetch_add(1, std::memory_order_relaxed);
  }
  const AxisSigns& s = robot_.driver_signs;
  driver_.sendVelocity(signed0(s.vx, vx), signed0(s.vy, vy), signed0(s.wz, wz));
  cycles_.fetch_add(1, std::memory_order_relaxed);
  if (mode_repeats_left_ > 0) {  // repeated: the link that just came back may still lose some
    driver_.setMode(DriverMode::kAutonomous);
    --mode_repeats_left_;
  }

  if (now >= next_heartbeat_ns_) {
    driver_.sendHeartbeat();
    heartbeats_.fetch_add(1, std::memory_order_relaxed);
    next_heartbeat_ns_ += heartbeat_ns_;
    if (next_heartbeat_ns_ <= now) next_heartbeat_ns_ = now + heartbeat_ns_;
  }
}

void CommandStreamer::sendFinalZeros(std::int64_t next) {
  for (int i = 0; i < params_.exit_zero_commands; ++i) {
    if (i > 0) {
      next += period_ns_;
      sleepUntil(next);
    }
    driver_.sendVelocity(0.0, 0.0, 0.0);
    cycles_.fetch_add(1, std::memory_order_relaxed);
    zero_cycles_.fetch_add(1, std::memory_order_relaxed);
  }
  if (params_.manual_on_exit) driver_.setMode(DriverMode::kManual);
}

CommandStreamerStats CommandStreamer::stats() const {
  CommandStreamerStats s;
  s.cycles = cycles_.load(std::memory_order_relaxed);
  s.zero_cycles = zero_cycles_.load(std::memory_order_relaxed);
  s.clamped_cycles = clamped_cycles_.load(std::memory_order_relaxed);
  s.heartbeats = heartbeats_.load(std::memory_order_relaxed);
  s.setpoint_watchdog_trips = setpoint_trips_.load(std::memory_order_relaxed);
  s.odometry_watchdog_trips = odometry_trips_.load(std::memory_order_relaxed);
  s.rejected_setpoints = rejected_.load(std::memory_order_relaxed);
  s.missed_deadlines = missed_.load(std::memory_order_relaxed);
  s.autonomous_reentries = reentries_.load(std::memory_order_relaxed);
  s.max_lateness = static_cast<double>(max_lateness_ns_.load(std::memory_order_relaxed)) * 1e-9;
  s.driver = driver_.stats();
  return s;
}

}  // namespace kinonav::bridge
