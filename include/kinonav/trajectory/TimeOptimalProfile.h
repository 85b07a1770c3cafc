#pragma once
/// \file
/// Time-optimal 1-D motion from velocity v0 at position 0 to rest at position D, with speeds in
/// [-vNeg, vPos] and |a| <= A: accelerate (or decelerate) towards the peak speed, cruise,
/// decelerate to rest. The direction sigma is that of D beyond the stopping point v0 |v0| / (2 A):
/// moving away from D, the first phase passes through zero speed. One axis of the evasion's
/// "shift" (EvasionPlanner), whose axes are timed independently.

namespace kinonav {

class TimeOptimalProfile {
public:
  /// A <= 0: only the trivial motion (D = 0 from rest) is drivable.
  TimeOptimalProfile(double D, double v0, double vPos, double vNeg, double A);

  /// False when the motion needs a direction it has no speed in (vPos or vNeg not > 0), or no
  /// acceleration.
  bool drivable() const { return ok_; }
  double total() const { return t1_ + t2_ + t3_; }  ///< duration [s]
  /// Position \p x, velocity \p v and acceleration \p a at time \p t >= 0 (at rest at D after total()).
  void at(double t, double& x, double& v, double& a) const;

private:
  bool ok_ = true;
  double sigma_ = 1.0;  ///< direction of the motion
  double w0_ = 0.0, wp_ = 0.0;  ///< start and peak speed along sigma
  double accel_ = 0.0, a1_ = 0.0;  ///< the limit A, and the first phase's acceleration (+-A)
  double t1_ = 0.0, t2_ = 0.0, t3_ = 0.0;  ///< first phase, cruise, final deceleration [s]
  double d1_ = 0.0, d2_ = 0.0;  ///< distance of the first phase and of the cruise
};

}  // namespace kinonav
