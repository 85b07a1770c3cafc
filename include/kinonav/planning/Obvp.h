#pragma once
/// \file
/// Optimal boundary value problem of the double integrator (paper eq. 9-11): the trajectory from
/// (p0, v0) to p1 (with velocity v1, or with the end velocity left free) that minimises
/// J = integral |u|^2 dt + rho T over the duration T, in any dimension.

#include <Eigen/Core>

#include <cstddef>

namespace kinonav {

/// Least cost J*(T_h) and the duration T_h at which it is reached.
struct ObvpResult {
  double cost = 0.0;  ///< J = effort + rho T at the optimum
  double T = 0.0;     ///< optimal duration T_h [s] (0 when the two states coincide at rest)
};

/// Fixed end velocity (eq. 9-11). With dp = p1 - p0,
///   J(T) = 12|dp|^2/T^3 - 12 (v0+v1).dp/T^2 + 4(|v0|^2 + v0.v1 + |v1|^2)/T + rho T,
/// minimised over the real positive roots of
///   rho T^4 - 4(|v0|^2 + v0.v1 + |v1|^2) T^2 + 24 (v0+v1).dp T - 36 |dp|^2 = 0.
/// \p rho must be finite and > 0 (with rho = 0 the infimum is 0 at T = infinity); throws
/// std::invalid_argument otherwise or when the dimensions disagree.
ObvpResult obvp(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                const Eigen::VectorXd& v1, double rho);

/// Free end velocity: the optimal control ends with u(T) = 0 (the velocity costate vanishes), so
/// u(t) = 3 d (T - t) / T^3 with d = dp - v0 T, giving
///   J(T) = 3 |dp - v0 T|^2 / T^3 + rho T,
/// minimised over the real positive roots of
///   rho T^4 - 3 |v0|^2 T^2 + 12 v0.dp T - 9 |dp|^2 = 0.
ObvpResult obvpFreeVelocity(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                            double rho);

/// Allocation-free forms for the search's inner loop (\p n-dimensional arrays).
/// With \p minDuration > 0 the minimum is taken over T >= minDuration only (candidates: the
/// stationary points beyond it and minDuration itself). Any trajectory whose duration is known to be
/// at least minDuration (e.g. |dp| / v_max under a speed bound) costs at least this much, so the
/// result stays a lower bound while being much tighter when the speed limit binds.
ObvpResult obvp(const double* p0, const double* v0, const double* p1, const double* v1, std::size_t n, double rho,
                double minDuration = 0.0);
ObvpResult obvpFreeVelocity(const double* p0, const double* v0, const double* p1, std::size_t n, double rho,
                            double minDuration = 0.0);

/// Fixed-end-velocity effort + rho T for a given duration T > 0 (the J(T) above).
double obvpCostAt(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                  const Eigen::VectorXd& v1, double rho, double T);
/// Free-end-velocity effort + rho T for a given duration T > 0.
double obvpFreeVelocityCostAt(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                              double rho, double T);

/// The optimal trajectory of a shot: p(t) = p0 + v0 t + a0 t^2/2 + jerk t^3/6 on [0, T]
/// (eq. 9: a0 = beta, jerk = alpha per axis).
struct ObvpCubic {
  double T = 0.0;
  Eigen::VectorXd p0, v0, a0, jerk;

  Eigen::VectorXd position(double t) const;
  Eigen::VectorXd velocity(double t) const;
  Eigen::VectorXd acceleration(double t) const { return a0 + jerk * t; }
  /// Integral of |u|^2 over [0, T], as the sum of squares T|a0 + jerk T/2|^2 + |jerk|^2 T^3/12.
  double effort() const;
};

/// Cubic from (p0, v0) to (p1, v1) in duration T > 0 (eq. 9):
/// [alpha; beta] = 1/T^3 [-12, 6T; 6T, -2T^2] [p1 - p0 - v0 T; v1 - v0].
ObvpCubic obvpTrajectory(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                         const Eigen::VectorXd& v1, double T);
/// Cubic from (p0, v0) to p1 with free end velocity in duration T > 0:
/// beta = 3 d / T^2, alpha = -3 d / T^3, d = p1 - p0 - v0 T (so u(T) = 0).
ObvpCubic obvpFreeVelocityTrajectory(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                                     double T);

}  // namespace kinonav
