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

#include <ceres/autodiff_cost_function.h>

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
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds) {
    return new ceres::AutoDiffCostFunction<AccelerationResidual, kResiduals, 3, 3, 3, 1, 1>(new AccelerationResidual(bounds));
  }

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* dt0, const T* dt1, T* residual) const {
    const SegmentVelocity<T> v0 = segmentVelocity(p0, p1, dt0[0]);
    const SegmentVelocity<T> v1 = segmentVelocity(p1, p2, dt1[0]);
    const T span = (dt0[0] + dt1[0]) * 0.5;
    detail::accelerationHinges(b_, (v1.vx - v0.vx) / span, (v1.vy - v0.vy) / span, (v1.omega - v0.omega) / span,
                               residual);
    return true;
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
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds, const BoundaryVelocity& start) {
    return new ceres::AutoDiffCostFunction<AccelerationStartResidual, kResiduals, 3, 3, 1>(
        new AccelerationStartResidual(bounds, start));
  }

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* residual) const {
    const SegmentVelocity<T> v = segmentVelocity(p0, p1, dt[0]);
    const T span = dt[0] * 0.5;
    detail::accelerationHinges(b_, (v.vx - start_.vx) / span, (v.vy - start_.vy) / span,
                               (v.omega - start_.omega) / span, residual);
    return true;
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
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const AccelerationBounds& bounds, const BoundaryVelocity& goal) {
    return new ceres::AutoDiffCostFunction<AccelerationGoalResidual, kResiduals, 3, 3, 1>(
        new AccelerationGoalResidual(bounds, goal));
  }

  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* residual) const {
    const SegmentVelocity<T> v = segmentVelocity(p0, p1, dt[0]);
    const T span = dt[0] * 0.5;
    detail::accelerationHinges(b_, (goal_.vx - v.vx) / span, (goal_.vy - v.vy) / span, (goal_.omega - v.omega) / span,
                               residual);
    return true;
  }

private:
  AccelerationBounds b_;
  BoundaryVelocity goal_;
};

}  // namespace kinonav::residuals
