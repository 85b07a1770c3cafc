#include "kinonav/planning/Obvp.h"

#include "kinonav/planning/PolynomialRoots.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinonav {

namespace {

void checkRho(double rho, double minT) {
  if (!std::isfinite(rho) || !(rho > 0.0))
    throw std::invalid_argument("obvp: rho must be finite and > 0, got " + std::to_string(rho));
  if (!std::isfinite(minT) || minT < 0.0)
    throw std::invalid_argument("obvp: minDuration must be finite and >= 0, got " + std::to_string(minT));
}

/// Minimises J over the real positive roots of c[0] + c[1] T + c[2] T^2 + c[4] T^4 (c[3] = 0).
/// With minT > 0 the search is restricted to T >= minT, and minT itself is a candidate.
template <typename CostAt>
ObvpResult minimiseOverStationaryPoints(const double c[5], double minT, CostAt costAt) {
  const double hi = poly::rootMagnitudeBound(c, 4) * (1.0 + 1e-9);
  double roots[4];
  const int count = minT <= hi ? poly::realRootsInInterval(c, 4, minT, hi, roots) : 0;
  ObvpResult best{std::numeric_limits<double>::infinity(), 0.0};
  if (minT > 0.0) best = {costAt(minT), minT};
  for (int i = 0; i < count; ++i) {
    const double T = roots[i];
    if (!(T > 0.0)) continue;
    const double J = costAt(T);
    if (J < best.cost) best = {J, T};
  }
  if (!std::isfinite(best.cost))
    throw std::logic_error("obvp: no positive stationary point found (non-finite input?)");
  return best;
}

/// Effort + rho T of the fixed-end cubic as a sum of squares (stable):
/// |v1 - v0|^2 / T + 12 |dp - T (v0 + v1)/2|^2 / T^3 + rho T.
double fixedCost(const double* dp, const double* v0, const double* v1, std::size_t n, double rho, double T) {
  double dv2 = 0.0, m2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double dv = v1[i] - v0[i];
    const double m = dp[i] - 0.5 * T * (v0[i] + v1[i]);
    dv2 += dv * dv;
    m2 += m * m;
  }
  return dv2 / T + 12.0 * m2 / (T * T * T) + rho * T;
}

/// Free-end cost: 3 |dp - v0 T|^2 / T^3 + rho T.
double freeCost(const double* dp, const double* v0, std::size_t n, double rho, double T) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = dp[i] - v0[i] * T;
    d2 += d * d;
  }
  return 3.0 * d2 / (T * T * T) + rho * T;
}

constexpr std::size_t kMaxStackDim = 16;

void checkSizes(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c, const char* what) {
  if (a.size() != b.size() || a.size() != c.size() || a.size() == 0)
    throw std::invalid_argument(std::string(what) + ": vectors must have the same, non-zero dimension");
}

}  // namespace

ObvpResult obvp(const double* p0, const double* v0, const double* p1, const double* v1, std::size_t n, double rho,
                double minDuration) {
  checkRho(rho, minDuration);
  if (n > kMaxStackDim) throw std::invalid_argument("obvp: dimension above 16");
  double dp[kMaxStackDim];
  double D = 0.0, W = 0.0, V = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    dp[i] = p1[i] - p0[i];
    D += dp[i] * dp[i];
    W += (v0[i] + v1[i]) * dp[i];
    V += v0[i] * v0[i] + v0[i] * v1[i] + v1[i] * v1[i];
  }
  if (D == 0.0 && V == 0.0) return {rho * minDuration, minDuration};  // already there, at rest
  // eq. 11: dJ/dT = 0  <=>  rho T^4 - 4 V T^2 + 24 W T - 36 D = 0
  const double c[5] = {-36.0 * D, 24.0 * W, -4.0 * V, 0.0, rho};
  return minimiseOverStationaryPoints(c, minDuration, [&](double T) { return fixedCost(dp, v0, v1, n, rho, T); });
}

ObvpResult obvpFreeVelocity(const double* p0, const double* v0, const double* p1, std::size_t n, double rho,
                            double minDuration) {
  checkRho(rho, minDuration);
  if (n > kMaxStackDim) throw std::invalid_argument("obvpFreeVelocity: dimension above 16");
  double dp[kMaxStackDim];
  double D = 0.0, W = 0.0, V = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    dp[i] = p1[i] - p0[i];
    D += dp[i] * dp[i];
    W += v0[i] * dp[i];
    V += v0[i] * v0[i];
  }
  if (D == 0.0 && V == 0.0) return {rho * minDuration, minDuration};
  // d/dT [3|dp - v0 T|^2/T^3 + rho T] = 0  <=>  rho T^4 - 3 |v0|^2 T^2 + 12 v0.dp T - 9 |dp|^2 = 0
  const double c[5] = {-9.0 * D, 12.0 * W, -3.0 * V, 0.0, rho};
  return minimiseOverStationaryPoints(c, minDuration, [&](double T) { return freeCost(dp, v0, n, rho, T); });
}

ObvpResult obvp(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                const Eigen::VectorXd& v1, double rho) {
  checkSizes(p0, v0, p1, "obvp");
  if (v1.size() != p0.size()) throw std::invalid_argument("obvp: v1 has the wrong dimension");
  return obvp(p0.data(), v0.data(), p1.data(), v1.data(), static_cast<std::size_t>(p0.size()), rho);
}

ObvpResult obvpFreeVelocity(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                            double rho) {
  checkSizes(p0, v0, p1, "obvpFreeVelocity");
  return obvpFreeVelocity(p0.data(), v0.data(), p1.data(), static_cast<std::size_t>(p0.size()), rho);
}

double obvpCostAt(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                  const Eigen::VectorXd& v1, double rho, double T) {
  checkSizes(p0, v0, p1, "obvpCostAt");
  if (!(T > 0.0)) throw std::invalid_argument("obvpCostAt: T must be > 0");
  const Eigen::VectorXd dp = p1 - p0;
  return fixedCost(dp.data(), v0.data(), v1.data(), static_cast<std::size_t>(dp.size()), rho, T);
}

double obvpFreeVelocityCostAt(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                              double rho, double T) {
  checkSizes(p0, v0, p1, "obvpFreeVelocityCostAt");
  if (!(T > 0.0)) throw std::invalid_argument("obvpFreeVelocityCostAt: T must be > 0");
  const Eigen::VectorXd dp = p1 - p0;
  return freeCost(dp.data(), v0.data(), static_cast<std::size_t>(dp.size()), rho, T);
}

Eigen::VectorXd ObvpCubic::position(double t) const {
  return p0 + v0 * t + a0 * (0.5 * t * t) + jerk * (t * t * t / 6.0);
}

Eigen::VectorXd ObvpCubic::velocity(double t) const { return v0 + a0 * t + jerk * (0.5 * t * t); }

double ObvpCubic::effort() const {
  // integral_0^T |a0 + jerk t|^2 dt = T |a0 + jerk T/2|^2 + |jerk|^2 T^3 / 12
  return T * (a0 + 0.5 * T * jerk).squaredNorm() + jerk.squaredNorm() * T * T * T / 12.0;
}

ObvpCubic obvpTrajectory(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                         const Eigen::VectorXd& v1, double T) {
  checkSizes(p0, v0, p1, "obvpTrajectory");
  if (v1.size() != p0.size()) throw std::invalid_argument("obvpTrajectory: v1 has the wrong dimension");
  if (!(T > 0.0) || !std::isfinite(T)) throw std::invalid_argument("obvpTrajectory: T must be finite and > 0");
  const Eigen::VectorXd d = p1 - p0 - v0 * T;
  const Eigen::VectorXd dv = v1 - v0;
  const double T3 = T * T * T;
  ObvpCubic c;
  c.T = T;
  c.p0 = p0;
  c.v0 = v0;
  c.jerk = (-12.0 * d + 6.0 * T * dv) / T3;       // alpha (eq. 9)
  c.a0 = (6.0 * T * d - 2.0 * T * T * dv) / T3;   // beta (eq. 9)
  return c;
}

ObvpCubic obvpFreeVelocityTrajectory(const Eigen::VectorXd& p0, const Eigen::VectorXd& v0, const Eigen::VectorXd& p1,
                                     double T) {
  checkSizes(p0, v0, p1, "obvpFreeVelocityTrajectory");
  if (!(T > 0.0) || !std::isfinite(T)) throw std::invalid_argument("obvpFreeVelocityTrajectory: T must be finite and > 0");
  const Eigen::VectorXd d = p1 - p0 - v0 * T;
  ObvpCubic c;
  c.T = T;
  c.p0 = p0;
  c.v0 = v0;
  c.a0 = 3.0 * d / (T * T);
  c.jerk = -3.0 * d / (T * T * T);
  return c;
}

}  // namespace kinonav
