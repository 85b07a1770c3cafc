#pragma once
/// \file
/// Acceleration limits in the robot frame (eq. 23): between two segments, and the start / goal
/// variants against a given boundary velocity.
///
/// Segment velocities live at the segments' mid-times, so the acceleration between segments i and
/// i+1 is (v_{i+1} - v_i) / ((dT_i + dT_{i+1}) / 2) as eq. 23. A boundary velocity (the measured
/// start velocity, the goal velocity, or zero at a dwell) lives at the band's end point, half a
/// segment away: its acceleration is (v_0 - v_start) / (dT_0 / 2). For a constant acceleration from
/// rest this gives exactly that acceleration (the reference divides by dT_0 and lets the first
/// step accelerate twice as hard).

#include "kinonav/optimization/residuals/Penalties.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"
#include "kinonav/optimization/residuals/VelocityChain.h"

#include <ceres/sized_cost_function.h>

namespace kinonav::residuals {

struct AccelerationBounds {
  double acc_lim_x = 0.0;
  double acc_lim_y = 0.0;
  double acc_lim_theta = 0.0;
  double epsilon = 0.0;
  double sqrt_weight_x = 1.0, sqrt_weight_y = 1.0, sqrt_weight_theta = 1.0;
};

/// A body-frame velocity (vx, vy, omega) given as data.
struct BoundaryVelocity {
  double vx = 0.0, vy = 0.0, omega = 0.0;
};

namespace detail {
template <typename T>
void accelerationHinges(const AccelerationBounds& b, const T& ax, const T& ay, const T& alpha, T* residual) {
  residual[0] = b.sqrt_weight_x * penaltySymmetric(ax, b.acc_lim_x, b.epsilon);
  residual[1] = b.sqrt_weight_y * penaltySymmetric(ay, b.acc_lim_y, b.epsilon);
  residual[2] = b.sqrt_weight_theta * penaltySymmetric(alpha, b.acc_lim_theta, b.epsilon);
}
}  // namespace detail

/// Residuals (ax, ay, alpha) between segments p0->p1 (dt0) and p1->p2 (dt1).
/// Parameter blocks: p0 (3), p1 (3), p2 (3), dt0 (1), dt1 (1).
struct AccelerationResidual {
  static constexpr int kResiduals = 3;
  explicit AccelerationResidual(const AccelerationBounds& bounds) : b_(bounds) {}
  /// The cost function of this residual with its analytic Jacobian (AccelerationCost below); Ceres
  /// owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds);

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* dt0, const T* dt1, T* residual) const {
    residuals(segmentVelocity(p0, p1, dt0[0]), segmentVelocity(p1, p2, dt1[0]), dt0[0], dt1[0], residual);
    return true;
  }

  /// From the two segments' velocities and intervals.
  template <typename T>
  void residuals(const SegmentVelocity<T>& v0, const SegmentVelocity<T>& v1, const T& dt0, const T& dt1,
                 T* residual) const {
    const T span = (dt0 + dt1) * 0.5;
    detail::accelerationHinges(b_, (v1.vx - v0.vx) / span, (v1.vy - v0.vy) / span, (v1.omega - v0.omega) / span,
                               residual);
  }

private:
  AccelerationBounds b_;
};

/// Residuals (ax, ay, alpha) from a boundary velocity at the segment's first pose (the measured
/// start velocity, or zero when leaving a dwell) into the segment p0->p1 (dt).
struct AccelerationStartResidual {
  static constexpr int kResiduals = 3;
  AccelerationStartResidual(const AccelerationBounds& bounds, const BoundaryVelocity& start)
      : b_(bounds), start_(start) {}
  /// The cost function of this residual with its analytic Jacobian (AccelerationEndCost below);
  /// Ceres owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds, const BoundaryVelocity& start);

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* residual) const {
    residuals(segmentVelocity(p0, p1, dt[0]), dt[0], residual);
    return true;
  }

  /// From the segment's velocity and interval.
  template <typename T>
  void residuals(const SegmentVelocity<T>& v, const T& dt, T* residual) const {
    const T span = dt * 0.5;
    detail::accelerationHinges(b_, (v.vx - start_.vx) / span, (v.vy - start_.vy) / span,
                               (v.omega - start_.omega) / span, residual);
  }

private:
  AccelerationBounds b_;
  BoundaryVelocity start_;
};

/// Residuals (ax, ay, alpha) from the segment p0->p1 (dt) into a boundary velocity at its last pose
/// (the goal velocity, or zero when arriving at a dwell).
struct AccelerationGoalResidual {
  static constexpr int kResiduals = 3;
  AccelerationGoalResidual(const AccelerationBounds& bounds, const BoundaryVelocity& goal) : b_(bounds), goal_(goal) {}
  /// The cost function of this residual with its analytic Jacobian (AccelerationEndCost below);
  /// Ceres owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds, const BoundaryVelocity& goal);

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* residual) const {
    residuals(segmentVelocity(p0, p1, dt[0]), dt[0], residual);
    return true;
  }

  /// From the segment's velocity and interval.
  template <typename T>
  void residuals(const SegmentVelocity<T>& v, const T& dt, T* residual) const {
    const T span = dt * 0.5;
    detail::accelerationHinges(b_, (goal_.vx - v.vx) / span, (goal_.vy - v.vy) / span, (goal_.omega - v.omega) / span,
                               residual);
  }

private:
  AccelerationBounds b_;
  BoundaryVelocity goal_;
};

/// AccelerationResidual with its Jacobian by VelocityChain: the functor on Jets over
/// z = (v_0 (3), v_1 (3), dT_0, dT_1), chained with both segment velocities' analytic Jacobians.
class AccelerationCost final : public ceres::SizedCostFunction<AccelerationResidual::kResiduals, 3, 3, 3, 1, 1> {
public:
  explicit AccelerationCost(const AccelerationResidual& residual) : residual_(residual) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* const* p = parameters;
    if (!jacobians) return residual_(p[0], p[1], p[2], p[3], p[4], residuals);
    constexpr int kCount = AccelerationResidual::kResiduals;
    using Jet = ceres::Jet<double, 8>;
    SegmentVelocityJacobian j0, j1;
    const SegmentVelocity<double> v0 = segmentVelocity(p[0], p[1], p[3][0], &j0);
    const SegmentVelocity<double> v1 = segmentVelocity(p[1], p[2], p[4][0], &j1);
    Jet r[kCount];
    residual_.residuals(seededVelocity<8>(v0, 0), seededVelocity<8>(v1, 3), seeded<8>(p[3][0], 6), seeded<8>(p[4][0], 7),
                        r);
    jetValues(r, kCount, residuals);
    const int sizes[5] = {3, 3, 3, 1, 1};
    for (int k = 0; k < 5; ++k) zeroJacobian(jacobians[k], kCount, sizes[k]);
    chainVelocity(r, kCount, 0, j0, jacobians[0], jacobians[1], jacobians[3]);
    chainVelocity(r, kCount, 3, j1, jacobians[1], jacobians[2], jacobians[4]);
    chainScalar(r, kCount, 6, 1.0, jacobians[3], 1, 0);
    chainScalar(r, kCount, 7, 1.0, jacobians[4], 1, 0);
    return true;
  }

private:
  AccelerationResidual residual_;
};

/// AccelerationStartResidual or AccelerationGoalResidual with its Jacobian by VelocityChain: the
/// functor on Jets over z = (v (3), dT), chained with the segment velocity's analytic Jacobian.
template <typename Residual>
class AccelerationEndCost final : public ceres::SizedCostFunction<Residual::kResiduals, 3, 3, 1> {
public:
  explicit AccelerationEndCost(const Residual& residual) : residual_(residual) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* const* p = parameters;
    if (!jacobians) return residual_(p[0], p[1], p[2], residuals);
    constexpr int kCount = Residual::kResiduals;
    using Jet = ceres::Jet<double, 4>;
    SegmentVelocityJacobian jv;
    const SegmentVelocity<double> v = segmentVelocity(p[0], p[1], p[2][0], &jv);
    Jet r[kCount];
    residual_.residuals(seededVelocity<4>(v, 0), seeded<4>(p[2][0], 3), r);
    jetValues(r, kCount, residuals);
    zeroJacobian(jacobians[0], kCount, 3);
    zeroJacobian(jacobians[1], kCount, 3);
    zeroJacobian(jacobians[2], kCount, 1);
    chainVelocity(r, kCount, 0, jv, jacobians[0], jacobians[1], jacobians[2]);
    chainScalar(r, kCount, 3, 1.0, jacobians[2], 1, 0);
    return true;
  }

private:
  Residual residual_;
};

inline ceres::CostFunction* AccelerationResidual::Create(const AccelerationBounds& bounds) {
  return new AccelerationCost(AccelerationResidual(bounds));
}

inline ceres::CostFunction* AccelerationStartResidual::Create(const AccelerationBounds& bounds,
                                                              const BoundaryVelocity& start) {
  return new AccelerationEndCost<AccelerationStartResidual>(AccelerationStartResidual(bounds, start));
}

inline ceres::CostFunction* AccelerationGoalResidual::Create(const AccelerationBounds& bounds,
                                                             const BoundaryVelocity& goal) {
  return new AccelerationEndCost<AccelerationGoalResidual>(AccelerationGoalResidual(bounds, goal));
}

}  // namespace kinonav::residuals
