#include "kinonav/navigation/YieldTiming.h"

#include "kinonav/navigation/EvasionManoeuvre.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

namespace kinonav {

namespace {
constexpr double kEps = 1e-9;

/// The clock r(t) of YieldTiming.h: down at rho to rMin, held, up at rho to 1.
struct YieldClock {
  double rho = 1.0, rMin = 1.0, hold = 0.0;
  double ramp() const { return (1.0 - rMin) / rho; }
  /// Rate r and its derivative at \p e seconds after now.
  std::pair<double, double> rate(double e) const {
    const double T = ramp();
    if (e < T) return {1.0 - rho * e, -rho};
    if (e < T + hold) return {rMin, 0.0};
    if (e < 2.0 * T + hold) return {rMin + rho * (e - T - hold), rho};
    return {1.0, 0.0};
  }
  /// Band time walked by \p e seconds after now: the integral of r.
  double walked(double e) const {
    const double T = ramp();
    const double a = std::min(e, T);
    double tau = a - 0.5 * rho * a * a;
    if (e <= T) return tau;
    const double b = std::min(e - T, hold);
    tau += rMin * b;
    if (e <= T + hold) return tau;
    const double c = std::min(e - T - hold, T);
    tau += rMin * c + 0.5 * rho * c * c;
    if (e <= 2.0 * T + hold) return tau;
    return tau + (e - 2.0 * T - hold);
  }
};
}  // namespace

Trajectory warpedBand(const Trajectory& band, double now, double rho, double rMin, double hold, double timeStep) {
  Trajectory out;
  if (band.empty()) return out;
  const YieldClock clock{rho, rMin, hold};
  const double end = band.endTime();
  for (long k = 0;; ++k) {
    const double e = k * timeStep;
    const double tau = std::min(end, now + clock.walked(e));
    const auto [r, dr] = clock.rate(e);
    const TrajectorySample b = band.sampleAt(tau);
    TrajectorySample s = b;
    s.t = now + e;
    s.vx = r * b.vx;
    s.vy = r * b.vy;
    s.wz = r * b.wz;
    s.ax = dr * b.vx + r * r * b.ax;
    s.ay = dr * b.vy + r * r * b.ay;
    if (tau >= end - kEps) {
      out.append(b);  // the band's own end state
      out.samples().back().t = now + e;
      return out;
    }
    out.append(s);
  }
}

double yieldClockWalked(double rho, double rMin, double hold, double elapsed) {
  return YieldClock{rho, rMin, hold}.walked(elapsed);
}

double yieldClockRate(const Trajectory& band, const RobotModel& robot, double rateMargin) {
  double rho = robot.max_vel_x > 0.0 ? robot.acc_lim_x / robot.max_vel_x : 1.0;
  for (const auto& s : band.samples()) {
    const Eigen::Vector2d v(s.vx, s.vy);
    const double speed = v.norm();
    if (speed < 0.05) continue;
    const double a = accelLimitAlong(robot, worldToBody(v / speed, s.yaw));
    if (a > 0.0) rho = std::min(rho, a / speed);
  }
  return rateMargin * rho;
}

Trajectory yieldAlong(const Trajectory& band, double now, const RobotModel& robot, const YieldTimingParams& p,
                      const std::function<bool(const Trajectory&)>& clear) {
  if (band.empty()) return {};
  const double rho = yieldClockRate(band, robot, p.rate_margin);
  if (!(rho > 0.0)) return {};
  // (delay at the horizon, r_min, t_hold), least delay first.
  std::vector<std::tuple<double, double, double>> candidates;
  const int rates = static_cast<int>(std::ceil(1.0 / p.rate_step - kEps));
  const int holds = static_cast<int>(std::floor(p.horizon / p.hold_step + kEps));
  for (int i = 1; i <= rates; ++i) {
    const double rMin = std::max(0.0, 1.0 - i * p.rate_step);
    for (int j = 0; j <= holds; ++j) {
      const YieldClock clock{rho, rMin, j * p.hold_step};
      candidates.emplace_back(p.horizon - clock.walked(p.horizon), rMin, clock.hold);
    }
  }
  std::sort(candidates.begin(), candidates.end());
  for (const auto& [delay, rMin, hold] : candidates) {
    Trajectory warped = warpedBand(band, now, rho, rMin, hold, p.time_step);
    if (clear(warped)) return warped;
  }
  return {};
}

}  // namespace kinonav
