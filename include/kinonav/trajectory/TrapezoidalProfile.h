#pragma once
/// \file
/// Rest-to-rest trapezoidal 1-D motion over a distance (or an angle): accelerate at the limit,
/// cruise at the speed limit, decelerate at the limit; triangular when the distance is too short
/// to reach the speed limit. Time-optimal for |v| <= speed, |a| <= accel.

namespace kinonav {

class TrapezoidalProfile {
public:
  /// Over \p length (>= 0; nothing to do when not > 0) with \p speed > 0 and \p accel > 0.
  TrapezoidalProfile(double length, double speed, double accel);

  double total() const { return 2.0 * ta_ + tc_; }  ///< duration [s]
  double peak() const { return peak_; }             ///< the highest speed reached
  /// Position \p s, speed \p sd and acceleration \p sdd at time \p t (clamped to [0, total()]).
  void at(double t, double& s, double& sd, double& sdd) const;

private:
  double length_ = 0.0, speed_ = 0.0, accel_ = 0.0;
  double ta_ = 0.0, tc_ = 0.0, peak_ = 0.0;  ///< acceleration and cruise durations, peak speed
};

}  // namespace kinonav
