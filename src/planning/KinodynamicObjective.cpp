#include "kinonav/planning/KinodynamicObjective.h"

#include "kinonav/planning/OmniMotion.h"

#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/SoftCostIntegral.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinonav {

namespace {

unsigned int halfDimension(const ompl::base::SpaceInformationPtr& si) {
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  if (space == nullptr || space->getDimension() == 0 || space->getDimension() % 2 != 0)
    throw std::invalid_argument("KinodynamicObjective: the state space must be a RealVectorStateSpace of dimension 2n");
  return space->getDimension() / 2;
}

const double* values(const ompl::base::State* s) {
  return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

double planarSpeed(const double* v) { return std::sqrt(v[0] * v[0] + v[1] * v[1]); }

}  // namespace

KinodynamicObjective::KinodynamicObjective(const ompl::base::SpaceInformationPtr& si, double rho, double rhoC,
                                           std::shared_ptr<const Costmap> costmap)
    : ompl::base::OptimizationObjective(si), n_(halfDimension(si)), rho_(rho), rhoC_(rhoC),
      costmap_(std::move(costmap)) {
  if (!std::isfinite(rho) || !(rho > 0.0))
    throw std::invalid_argument("KinodynamicObjective: rho must be finite and > 0, got " + std::to_string(rho));
  if (!std::isfinite(rhoC) || rhoC < 0.0)
    throw std::invalid_argument("KinodynamicObjective: rho_c must be finite and >= 0, got " + std::to_string(rhoC));
  if (costmap_ && n_ < 2) throw std::invalid_argument("KinodynamicObjective: a costmap needs n >= 2 (x, y)");
  description_ = "Kinodynamic (effort + rho T + rho_c soft collision cost)";
}

double KinodynamicObjective::effortTimeCost(const double* u, double tau) const {
  double u2 = 0.0;
  for (unsigned int i = 0; i < n_; ++i) u2 += u[i] * u[i];
  return (u2 + rho_) * tau;  // eq. 8
}

double KinodynamicObjective::softCostRate(const double* p, const double* v) const {
  if (!costmap_) return 0.0;
  return costmap_->softCost(p[0], p[1]) * planarSpeed(v);
}

namespace {

/// eq. 17-18 along one motion of duration \p tau from \p p0 whose speed is at most \p vmax:
/// integral F(p(t)) |v(t)| dt over I_c samples, \p at(i, t, px, py, speed) giving the i-th sample.
template <typename SampleAt>
double sampledSoftCost(const Costmap& costmap, const double* p0, double vmax, double tau, SampleAt at,
                       double startSoftCost = std::numeric_limits<double>::quiet_NaN()) {
  // Exact early out: F = 0 beyond l2, and the interpolated distance changes by at most sqrt(2)
  // per metre (bilinear between exact cell distances), so a motion no longer than vmax tau that
  // starts more than l2 + sqrt(2) vmax tau from every obstacle has no soft cost.
  if (costmap.grid().containsPoint(p0[0], p0[1]) &&
      costmap.distance(p0[0], p0[1]) > costmap.l2() + std::sqrt(2.0) * vmax * tau + 1e-3 * costmap.resolution())
    return 0.0;
  const int Ic = softCostSampleCount(costmap, vmax, tau);
  const double dt = tau / (Ic - 1);
  return softCostSampleSum(
             costmap, Ic, [&](int i, double& px, double& py, double& speed) { at(i, Ic, i * dt, px, py, speed); },
             startSoftCost) *
         dt;
}

}  // namespace

double KinodynamicObjective::softCost(const double* p0, const double* v0, const double* u, double tau) const {
  if (!costmap_ || !(tau > 0.0)) return 0.0;
  const double v1[2] = {v0[0] + u[0] * tau, v0[1] + u[1] * tau};
  const double vmax = std::max(planarSpeed(v0), planarSpeed(v1));
  return sampledSoftCost(*costmap_, p0, vmax, tau,
                         [&](int, int, double t, double& px, double& py, double& speed) {
                           px = p0[0] + v0[0] * t + 0.5 * u[0] * t * t;
                           py = p0[1] + v0[1] * t + 0.5 * u[1] * t * t;
                           const double vx = v0[0] + u[0] * t, vy = v0[1] + u[1] * t;
                           speed = std::sqrt(vx * vx + vy * vy);
                         });
}

double KinodynamicObjective::omniSoftCost(const double* x, const double* u, double tau) const {
  if (!costmap_ || !(tau > 0.0)) return 0.0;
  const OmniFrame f = OmniFrame::of(x);
  double end[6];
  OmniMotion::integrate(x, f, u, tau, end);
  return omniSoftCost(x, f, u, tau, end);
}

double KinodynamicObjective::omniSoftCost(const double* x, const OmniFrame& f, const double* u, double tau,
                                          const double* end, double startSoftCost) const {
  if (!costmap_ || !(tau > 0.0)) return 0.0;
  // |v| = |v_b| is affine in t: the larger end speed bounds it, as for the double integrator; the
  // samples' |v| exactly from v_b0 + (ux, uy) t, their positions as OmniMotion::sampleBetween.
  const double vmax = std::max(planarSpeed(x + 3), planarSpeed(end + 3));
  const double vbx = f.vbx, vby = f.vby;
  return sampledSoftCost(*costmap_, x, vmax, tau,
                         [&](int i, int count, double t, double& px, double& py, double& speed) {
                           double s[6];
                           if (i == 0)
                             std::copy(x, x + 6, s);
                           else if (i + 1 == count)
                             std::copy(end, end + 6, s);
                           else
                             OmniMotion::sampleBetween(x, end, tau, t, s);
                           px = s[0];
                           py = s[1];
                           speed = std::hypot(vbx + u[0] * t, vby + u[1] * t);
                         },
                         startSoftCost);
}

double KinodynamicObjective::omniPrimitiveCost(const double* x, const double* u, double tau) const {
  double c = OmniMotion::effort(x, u, tau) + rho_ * tau;
  if (hasSoftCost()) c += rhoC_ * omniSoftCost(x, u, tau);
  return c;
}

double KinodynamicObjective::primitiveCost(const double* p0, const double* v0, const double* u, double tau) const {
  double c = effortTimeCost(u, tau);
  if (hasSoftCost()) c += rhoC_ * softCost(p0, v0, u, tau);  // eq. 19
  return c;
}

ompl::base::Cost KinodynamicObjective::stateCost(const ompl::base::State* /*s*/) const { return identityCost(); }

ompl::base::Cost KinodynamicObjective::motionCostHeuristic(const ompl::base::State* s1,
                                                           const ompl::base::State* s2) const {
  const double* a = values(s1);
  const double* b = values(s2);
  return ompl::base::Cost(obvp(a, a + n_, b, b + n_, n_, rho_).cost);
}

ompl::base::Cost KinodynamicObjective::motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const double* a = values(s1);
  const double* b = values(s2);
  const ObvpResult r = obvp(a, a + n_, b, b + n_, n_, rho_);
  double cost = r.cost;
  if (hasSoftCost() && r.T > 0.0) {
    const Eigen::Map<const Eigen::VectorXd> p0(a, n_), v0(a + n_, n_), p1(b, n_), v1(b + n_, n_);
    const ObvpCubic cubic = obvpTrajectory(p0, v0, p1, v1, r.T);
    // Speed bound on the cubic for the sample count (spacing <= R as eq. 17).
    const double vmax = v0.norm() + cubic.a0.norm() * r.T + 0.5 * cubic.jerk.norm() * r.T * r.T;
    const int I = softCostSampleCount(*costmap_, vmax, r.T);
    const double dt = r.T / (I - 1);
    const double sum = softCostSampleSum(*costmap_, I, [&](int i, double& px, double& py, double& speed) {
      const double t = i * dt;
      const Eigen::VectorXd p = cubic.position(t), v = cubic.velocity(t);
      px = p[0];
      py = p[1];
      speed = std::sqrt(v[0] * v[0] + v[1] * v[1]);
    });
    cost += rhoC_ * sum * dt;
  }
  return ompl::base::Cost(cost);
}

}  // namespace kinonav
