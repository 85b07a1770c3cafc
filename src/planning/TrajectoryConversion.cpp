#include "kinonav/planning/TrajectoryConversion.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kinonav {

namespace {
const double* stateValues(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* controlValues(const oc::Control* c) {
  return c->as<oc::RealVectorControlSpace::ControlType>()->values;
}
unsigned int halfDim(const oc::PathControl& path) {
  return path.getSpaceInformation()->getStateDimension() / 2;
}
}  // namespace

double controlEffort(const oc::PathControl& path) {
  const unsigned int n = halfDim(path);
  double J = 0.0;
  for (std::size_t k = 0; k < path.getControlCount(); ++k) {
    const double* u = controlValues(path.getControl(k));
    double u2 = 0.0;
    for (unsigned int i = 0; i < n; ++i) u2 += u[i] * u[i];
    J += u2 * path.getControlDuration(k);
  }
  return J;
}

Trajectory toTrajectory(const oc::PathControl& path, double dt, double initialYaw) {
  if (path.getStateCount() == 0) throw std::invalid_argument("toTrajectory: empty path");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("toTrajectory: dt must be > 0");
  const unsigned int n = halfDim(path);
  if (n < 2) throw std::invalid_argument("toTrajectory: needs at least two position dimensions");

  auto sampleOf = [&](double t, const double* x, const double* u, double s) {
    TrajectorySample out;
    out.t = t;
    out.x = x[0] + x[n] * s + 0.5 * u[0] * s * s;
    out.y = x[1] + x[n + 1] * s + 0.5 * u[1] * s * s;
    out.vx = x[n] + u[0] * s;
    out.vy = x[n + 1] + u[1] * s;
    out.ax = u[0];
    out.ay = u[1];
    return out;
  };

  std::vector<TrajectorySample> samples;
  const std::size_t controls = path.getControlCount();
  double total = 0.0;
  for (std::size_t k = 0; k < controls; ++k) total += path.getControlDuration(k);
  const double zero[2] = {0.0, 0.0};
  if (controls == 0 || !(total > 0.0)) {
    samples.push_back(sampleOf(0.0, stateValues(path.getState(0)), zero, 0.0));
    return Trajectory(std::move(samples));
  }
  std::size_t k = 0;
  double segmentStart = 0.0;
  const auto steps = static_cast<std::size_t>(std::floor(total / dt + 1e-9));
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t = std::min(i * dt, total);
    if (i > 0 && total - t < 1e-9) break;  // the end sample is added below
    while (k + 1 < controls && t >= segmentStart + path.getControlDuration(k)) {
      segmentStart += path.getControlDuration(k);
      ++k;
    }
    samples.push_back(sampleOf(t, stateValues(path.getState(k)), controlValues(path.getControl(k)), t - segmentStart));
  }
  // End: the path's last state, holding the last control's acceleration.
  const double* last = stateValues(path.getState(controls));
  TrajectorySample end = sampleOf(total, last, controlValues(path.getControl(controls - 1)), 0.0);
  samples.push_back(end);
  Trajectory trajectory(std::move(samples));
  trajectory.setYawFromVelocity(initialYaw);
  return trajectory;
}

}  // namespace kinonav
