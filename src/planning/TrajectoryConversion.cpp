#include "kinonav/planning/TrajectoryConversion.h"

#include "kinonav/planning/OmniPropagator.h"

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
bool isOmni(const oc::PathControl& path) {
  const auto* si = dynamic_cast<const oc::SpaceInformation*>(path.getSpaceInformation().get());
  return si != nullptr && omniPropagatorOf(*si) != nullptr;
}

/// The omni model's sample at \p s into a control held from state \p x (OmniMotion's exact form).
TrajectorySample omniSample(double t, const double* x, const double* u, double s) {
  double y[6];
  OmniMotion::integrate(x, u, s, y);
  TrajectorySample out;
  out.t = t;
  out.x = y[0];
  out.y = y[1];
  out.yaw = y[2];
  out.vx = y[3];
  out.vy = y[4];
  out.wz = y[5];
  OmniMotion::worldAcceleration(y, u, out.ax, out.ay);
  return out;
}
}  // namespace

double controlEffort(const oc::PathControl& path) {
  const unsigned int n = halfDim(path);
  double J = 0.0;
  if (isOmni(path)) {
    for (std::size_t k = 0; k < path.getControlCount(); ++k)
      J += OmniMotion::effort(stateValues(path.getState(k)), controlValues(path.getControl(k)),
                              path.getControlDuration(k));
    return J;
  }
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

  const bool omni = isOmni(path);
  auto sampleOf = [&](double t, const double* x, const double* u, double s) {
    if (omni) return omniSample(t, x, u, s);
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
  const double zero[3] = {0.0, 0.0, 0.0};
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
  if (!omni) trajectory.setYawFromVelocity(initialYaw);
  return trajectory;
}

}  // namespace kinonav
