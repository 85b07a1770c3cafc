#pragma once
/// \file
/// The front end's cost as an OMPL optimization objective: effort + time (eq. 5, 8) plus the soft
/// collision cost rho_c * integral F(s) ds (eq. 13-14, sampled as eq. 17-19).

#include "kinonav/map/Costmap.h"

#include <ompl/base/OptimizationObjective.h>

#include <limits>
#include <memory>

namespace kinonav {

struct OmniFrame;

/// Cost of double-integrator motions on a RealVectorStateSpace of dimension 2n (n positions, then n
/// velocities). F(s) is read from the costmap at the first two position coordinates (x, y); without
/// a costmap (or with rho_c = 0) the soft term is 0.
class KinodynamicObjective : public ompl::base::OptimizationObjective {
public:
  /// \p rho > 0 weighs time against effort; \p rhoC >= 0 weighs the soft collision cost.
  /// Throws std::invalid_argument on bad weights, or when a costmap is given for n < 2.
  KinodynamicObjective(const ompl::base::SpaceInformationPtr& si, double rho, double rhoC = 0.0,
                       std::shared_ptr<const Costmap> costmap = nullptr);

  double rho() const { return rho_; }
  double rhoC() const { return rhoC_; }
  const std::shared_ptr<const Costmap>& costmap() const { return costmap_; }
  unsigned int dimension() const { return n_; }

  /// Cost of one motion primitive: constant acceleration \p u for \p tau from (p0, v0):
  /// (|u|^2 + rho) tau (eq. 8) + rho_c * softCost(...) (eq. 19).
  double primitiveCost(const double* p0, const double* v0, const double* u, double tau) const;
  /// (|u|^2 + rho) tau (eq. 8).
  double effortTimeCost(const double* u, double tau) const;
  /// integral F(p(t)) |v(t)| dt over the primitive (eq. 18) with I_c = ceil(v_max tau / R) + 1
  /// samples including both ends (eq. 17; v_max = the larger end speed, which bounds the speed on a
  /// constant-acceleration motion), trapezoid weights so that consecutive primitives do not count
  /// their shared point twice. Not multiplied by rho_c.
  double softCost(const double* p0, const double* v0, const double* u, double tau) const;
  /// The omni planning model's primitive (OmniMotion: state x, y, yaw, vx, vy, wz; body-frame
  /// control \p u held for \p tau): world-frame effort (OmniMotion::effort) + rho tau (eq. 8) +
  /// rho_c * omniSoftCost (eq. 19).
  double omniPrimitiveCost(const double* x, const double* u, double tau) const;
  /// Soft cost integral F |v| dt (eq. 17-18) of an omni primitive: the same samples, weights and
  /// exact early out as softCost(), positions from OmniMotion::sampleBetween. Not multiplied by rho_c.
  double omniSoftCost(const double* x, const double* u, double tau) const;
  /// The same for a primitive whose start frame \p f (OmniFrame::of(x)) and end \p end
  /// (OmniMotion::integrate(x, f, u, tau)) the caller has already computed: the same value, without
  /// integrating the primitive again; \p startSoftCost, when not NaN, is F at x (costmap softCost),
  /// which the primitives from one state share.
  double omniSoftCost(const double* x, const OmniFrame& f, const double* u, double tau, const double* end,
                      double startSoftCost = std::numeric_limits<double>::quiet_NaN()) const;
  /// F(p) |v| at one state (for callers that integrate along their own samples); 0 without costmap.
  double softCostRate(const double* p, const double* v) const;
  /// True when the soft term can be non-zero.
  bool hasSoftCost() const { return costmap_ != nullptr && rhoC_ > 0.0; }

  /// 0: all cost is on motions.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// State to state (as SST, RRT* and friends call it): the cost of the OPTIMAL cubic joining the
  /// two states (the OBVP of eq. 9-11 with both velocities fixed: effort + rho T at the optimal
  /// T) plus rho_c times its soft cost. It does not know which control produced s2, so for a
  /// constant-acceleration motion it is a lower bound on primitiveCost(); exact when the motion is
  /// that cubic.
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// The OBVP cost without the soft term: a lower bound on any motion between the states.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool isSymmetric() const override { return false; }

private:
  unsigned int n_ = 0;
  double rho_ = 1.0;
  double rhoC_ = 0.0;
  std::shared_ptr<const Costmap> costmap_;
};

}  // namespace kinonav
