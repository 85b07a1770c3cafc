#pragma once
/// \file
/// From a double-integrator ompl::control::PathControl (n positions, n velocities; controls are
/// accelerations) to timed samples.

#include "kinonav/trajectory/Trajectory.h"

#include <ompl/control/PathControl.h>

namespace kinonav {

/// Samples \p path every \p dt seconds and at its end. Within each control the state comes from the
/// double integrator's closed form p + v t + u t^2/2, v + u t started at the path's own state, so it
/// is exact for KinodynamicAStar's paths (shots included: they are constant-acceleration pieces) and
/// for any path propagated by DoubleIntegratorPropagator. x, y are the first two positions (n >= 2);
/// ax, ay the acceleration held at that time (the later control at a boundary); yaw follows the
/// direction of travel from \p initialYaw (Trajectory::setYawFromVelocity). Throws
/// std::invalid_argument for an empty path, n < 2 or dt <= 0. A path of the omni planning model
/// (its SpaceInformation's propagator an OmniPropagator) is sampled with OmniMotion's exact form
/// instead: yaw and wz are the planned ones, ax, ay the world-frame acceleration, \p initialYaw unused.
Trajectory toTrajectory(const ompl::control::PathControl& path, double dt, double initialYaw = 0.0);

/// Effort J = integral |u|^2 dt (eq. 4), exact for piecewise-constant controls; for an omni path
/// the world-frame effort of OmniMotion::effort.
double controlEffort(const ompl::control::PathControl& path);

}  // namespace kinonav
