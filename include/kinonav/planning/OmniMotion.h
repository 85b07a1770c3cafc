#pragma once
/// \file
/// The motion primitive of Kinodynamic A*'s omni planning model: a legged robot that walks with
/// body-frame velocity limits (forward, backward, lateral, yaw rate) and body-frame acceleration
/// limits (robot file, teb_local_planner's names).
///
/// State x = (x, y, yaw, vx, vy, wz): pose and WORLD-frame velocity, yaw rate (6 values).
/// Control u = (ux, uy, alpha): the BODY-frame acceleration and the yaw acceleration.
///
/// Body-frame velocity and acceleration. The body velocity is v_b = R(yaw)^T v_w. The body
/// acceleration is its time derivative, the rate of change of the velocity command the robot
/// receives (as teb_local_planner's omni acceleration edges difference robot-frame velocities):
///   a_b = d/dt v_b = R(yaw)^T a_w - wz S v_b,  S v_b = (-v_by, v_bx),
/// so the world acceleration is a_w = R(yaw) (a_b + wz S v_b). Walking an arc at a constant body
/// velocity has a_b = 0 (its centripetal world acceleration wz |v| is not limited by acc_lim_y).
///
/// A primitive holds u constant for its duration t: wz(s) = wz0 + alpha s, yaw(s) = yaw0 + wz0 s +
/// alpha s^2 / 2 and v_b(s) = v_b0 + (ux, uy) s are exact; the position p(s) = p0 + integral R(yaw)
/// v_b is integrated by 3-point Gauss-Legendre quadrature on sub-intervals of at most 0.5 rad of
/// turning (error below 1e-5 m per primitive, tested against fine Runge-Kutta). Because v_b and wz are affine in s and
/// every velocity limit is a convex set of (v_b, wz), a motion is within the limits throughout
/// exactly when both ends are; the acceleration limits are the control box |ux| <= acc_lim_x,
/// |uy| <= acc_lim_y, |alpha| <= acc_lim_theta. No sampling is involved in either check.
///
/// Yaw is kept in (-pi, pi] (wrapped after every integration).

#include "kinonav/robot/RobotModel.h"

#include <string>

namespace kinonav {

/// Body-frame limits of the omni model (magnitudes).
struct OmniLimits {
  double max_vel_x = 0.0;            ///< forward [m/s] (> 0)
  double max_vel_x_backwards = 0.0;  ///< backward [m/s] (>= 0)
  double max_vel_y = 0.0;            ///< |lateral| [m/s] (>= 0)
  double max_vel_theta = 0.0;        ///< |yaw rate| [rad/s] (> 0)
  double max_vel_trans = 0.0;        ///< |planar velocity| [m/s]; 0 = none beyond the box
  double acc_lim_x = 0.0;            ///< |body x acceleration| [m/s^2] (> 0)
  double acc_lim_y = 0.0;            ///< |body y acceleration| [m/s^2] (> 0 when max_vel_y > 0)
  double acc_lim_theta = 0.0;        ///< |yaw acceleration| [rad/s^2] (> 0)

  /// The robot file's limits; a missing or bad one is an InputError naming the file and field.
  static OmniLimits fromRobot(const RobotModel& robot);
  /// The largest planar speed |v| any allowed body velocity has (box and max_vel_trans).
  double maxPlanarSpeed() const;
};

/// What every primitive from one state shares: its heading's cosine and sine and its body
/// velocity (one sincos per expanded node instead of one per primitive).
struct OmniFrame {
  double cos_yaw = 1.0, sin_yaw = 0.0;
  double vbx = 0.0, vby = 0.0;
  static OmniFrame of(const double* x);
};

/// What every primitive from one state with one yaw acceleration and duration shares: the turn
/// (wz0 s + alpha s^2 / 2) at integrate()'s quadrature nodes as its cosine and sine, and at the
/// end; the primitives of one expansion differ in (ux, uy) within each of their few alphas.
struct OmniTurn {
  /// Sub-intervals whose nodes are tabled; integrate() computes those of longer turns itself.
  static constexpr int kMaxTabled = 4;
  int steps = 1;     ///< quadrature sub-intervals (each at most 0.5 rad of turning)
  double h = 0.0;    ///< their length [s]
  bool none = true;  ///< wz0 = alpha = 0: no turn (integrate's exact straight case)
  double nodeCos[4 * kMaxTabled] = {}, nodeSin[4 * kMaxTabled] = {};
  double turn = 0.0;                    ///< the yaw turned by the end [rad]
  double endCos = 1.0, endSin = 0.0;    ///< cos and sin of the end's heading
  static OmniTurn of(const double* x, const OmniFrame& f, double alpha, double t);
};

/// Excess of a state over each velocity limit (0 = within), in the order forward, backward,
/// lateral, yaw rate, planar speed.
struct OmniVelocityExcess {
  double value[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
};

class OmniMotion {
public:
  static constexpr unsigned int kStateDim = 6;
  static constexpr unsigned int kControlDim = 3;

  explicit OmniMotion(const OmniLimits& limits);
  const OmniLimits& limits() const { return limits_; }

  /// Body velocity (v_bx, v_by) of state \p x.
  static void bodyVelocity(const double* x, double& vbx, double& vby);
  /// The end of holding \p u for \p t >= 0 from \p x (see the file comment); \p out may alias \p x.
  /// The heading along the motion is the start's rotated by the turn since the start, whose sine
  /// and cosine come from their Taylor series for turns up to 0.8 rad (error below 1e-13).
  static void integrate(const double* x, const double* u, double t, double* out);
  /// The same with the start's frame \p f (OmniFrame::of(x)) given.
  static void integrate(const double* x, const OmniFrame& f, const double* u, double t, double* out);
  /// The same with the turn \p turn (OmniTurn::of(x, f, u[2], t)) given: the same end, bit for bit.
  static void integrate(const double* x, const OmniFrame& f, const OmniTurn& turn, const double* u, double t,
                        double* out);
  /// The state at time \p s of a primitive of duration \p t from \p x0 to \p x1 (its integrate()
  /// end) without trigonometry, for collision and soft-cost samples: yaw and yaw rate exact;
  /// position and world velocity from the cubic Hermite interpolation of the two ends (position
  /// error at most t^4 / 384 max |d^4 p / dt^4|: below 0.5 mm for primitives of up to 0.5 s at the
  /// limits, far below the costmap cell that separates the samples).
  static void sampleBetween(const double* x0, const double* x1, double t, double s, double* out);
  /// A bound on the world acceleration |a_w| = |u + wz S v_b| along the primitive from \p x0 to
  /// its end \p x1 under \p u: |(ux, uy)| + max |wz| max |v| (|wz| and |v| = |v_b| are largest at
  /// an end, both being affine in s). The path leaves the chord of two of its points dt apart by at
  /// most this times dt^2 / 8.
  static double maxWorldAcceleration(const double* x0, const double* x1, const double* u);
  /// A bound, per axis, on how far sampleBetween(x0, x1, t, s) is from the primitive's position at
  /// s: t^4 / 384 max |d^4 p / ds^4|, with d^4 p / ds^4 = R(yaw) (3 alpha S a - 3 wz alpha v_b -
  /// 3 wz^2 a - wz^3 S v_b), a = (ux, uy), bounded with the largest |wz| and |v| of the ends.
  static double sampleBetweenError(const double* x0, const double* x1, const double* u, double t);
  /// World acceleration (ax, ay) at state \p x under control \p u: R(yaw) (u + wz S v_b).
  static void worldAcceleration(const double* x, const double* u, double& ax, double& ay);
  /// Effort of the primitive in the world frame, integral of |a_w|^2 + alpha^2 over [0, t]: the
  /// integrand is a polynomial of degree 4 in s (|a_w| = |u + wz S v_b|), integrated exactly.
  static double effort(const double* x, const double* u, double t);
  /// The same with the start's frame \p f (OmniFrame::of(x)) given.
  static double effort(const double* x, const OmniFrame& f, const double* u, double t);

  /// Velocity excess of state \p x.
  OmniVelocityExcess excess(const double* x) const;
  /// Excess of body velocity (vbx, vby) and yaw rate wz.
  OmniVelocityExcess excess(double vbx, double vby, double wz) const;
  /// A motion from \p from to \p end under a constant control is allowed when every limit holds at
  /// \p end, or (for a start beyond a limit) the excess over it has strictly decreased: exact for
  /// the whole motion (affine body velocity, convex limits).
  bool velocityAllowed(const double* from, const double* end) const;
  /// The same test for holding \p u for \p t from \p from, without integrating the position
  /// (the end's body velocity is v_b0 + (ux, uy) t, its yaw rate wz0 + alpha t).
  bool velocityAllowed(const double* from, const double* u, double t) const;
  /// The same with the start's frame \p f (OmniFrame::of(from)) given.
  bool velocityAllowed(const double* from, const OmniFrame& f, const double* u, double t) const;
  /// The control box (acceleration limits), with a relative tolerance of 1e-9.
  bool controlAllowed(const double* u) const;
  /// \p u clamped into the control box.
  void clampControl(double* u) const;

private:
  OmniLimits limits_;
};

}  // namespace kinonav
