#include "kinonav/optimization/OmplPathConversion.h"

#include "kinonav/common/InputError.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace kinonav {

namespace {

enum class Layout { SE2, Planar, DoubleIntegrator };

Layout layoutOf(const ob::StateSpacePtr& space, const char* what) {
  if (dynamic_cast<const ob::SE2StateSpace*>(space.get())) return Layout::SE2;
  if (const auto* rv = dynamic_cast<const ob::RealVectorStateSpace*>(space.get())) {
    if (rv->getDimension() == 2) return Layout::Planar;
    if (rv->getDimension() == 4) return Layout::DoubleIntegrator;
    throw InputError(std::string("OMPL ") + what, "state space",
                     "real-vector space '" + space->getName() + "' has dimension " +
                         std::to_string(rv->getDimension()) + "; expected 2 (x, y) or 4 (x, y, vx, vy)");
  }
  throw InputError(std::string("OMPL ") + what, "state space",
                   "unsupported state space '" + space->getName() + "'; expected SE(2) or a 2-D / 4-D real-vector space");
}

TrajectorySample sampleOf(const ob::State* state, Layout layout) {
  TrajectorySample s;
  if (layout == Layout::SE2) {
    const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    s.x = se2->getX();
    s.y = se2->getY();
    s.yaw = se2->getYaw();
  } else {
    const double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    s.x = v[0];
    s.y = v[1];
    if (layout == Layout::DoubleIntegrator) s.vx = v[2], s.vy = v[3];
  }
  return s;
}

// Headings for paths without them: the direction of travel, held through stops.
void headingsFromMotion(Trajectory& traj, std::optional<double> startYaw) {
  auto& samples = traj.samples();
  double yaw = 0.0;
  bool found = false;
  for (std::size_t i = 0; i + 1 < samples.size() && !found; ++i) {
    const double dx = samples[i + 1].x - samples[i].x, dy = samples[i + 1].y - samples[i].y;
    if (std::hypot(dx, dy) > 1e-9) yaw = std::atan2(dy, dx), found = true;
  }
  if (startYaw) yaw = *startYaw;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i + 1 < samples.size()) {
      const double dx = samples[i + 1].x - samples[i].x, dy = samples[i + 1].y - samples[i].y;
      if (std::hypot(dx, dy) > 1e-9 && (i > 0 || !startYaw)) yaw = std::atan2(dy, dx);
    }
    samples[i].yaw = yaw;
  }
}

}  // namespace

OmplPathSamples samplesFromPath(const oc::PathControl& path, std::optional<double> startYaw, double maxStep) {
  OmplPathSamples out;
  out.timed = true;
  const auto& si = path.getSpaceInformation();
  const Layout layout = layoutOf(si->getStateSpace(), "control path");
  out.has_heading = layout == Layout::SE2;
  const std::size_t n = path.getStateCount();
  if (n == 0) throw InputError("OMPL control path", "", "the path has no states");
  const auto* controlSpace = dynamic_cast<const oc::RealVectorControlSpace*>(
      std::static_pointer_cast<oc::SpaceInformation>(si)->getControlSpace().get());
  const bool accelerationControls = layout == Layout::DoubleIntegrator && controlSpace && controlSpace->getDimension() == 2;

  double t = 0.0;
  TrajectorySample a = sampleOf(path.getState(0), layout);
  a.t = t;
  out.trajectory.append(a);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double duration = path.getControlDuration(static_cast<unsigned>(i));
    if (!(duration > 0.0) || !std::isfinite(duration))
      throw InputError("OMPL control path", "control duration " + std::to_string(i),
                       "must be a finite time > 0, got " + std::to_string(duration));
    TrajectorySample b = sampleOf(path.getState(static_cast<unsigned>(i + 1)), layout);
    if (layout == Layout::DoubleIntegrator) {
      double ux = 0.0, uy = 0.0;
      if (accelerationControls) {
        const double* u = path.getControl(static_cast<unsigned>(i))->as<oc::RealVectorControlSpace::ControlType>()->values;
        ux = u[0], uy = u[1];
      } else {
        ux = (b.vx - a.vx) / duration, uy = (b.vy - a.vy) / duration;
      }
      out.trajectory.samples().back().ax = ux;
      out.trajectory.samples().back().ay = uy;
      // Cubic Hermite between (p, v) pairs: exact for constant acceleration.
      const int steps = std::max(1, static_cast<int>(std::ceil(duration / maxStep - 1e-9)));
      for (int k = 1; k < steps; ++k) {
        const double s = double(k) / steps, h = duration;
        const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
        const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
        const double d00 = (6 * s * s - 6 * s) / h, d10 = 3 * s * s - 4 * s + 1;
        const double d01 = (-6 * s * s + 6 * s) / h, d11 = 3 * s * s - 2 * s;
        TrajectorySample m;
        m.t = t + s * h;
        m.x = h00 * a.x + h10 * h * a.vx + h01 * b.x + h11 * h * b.vx;
        m.y = h00 * a.y + h10 * h * a.vy + h01 * b.y + h11 * h * b.vy;
        m.vx = d00 * a.x + d10 * a.vx + d01 * b.x + d11 * b.vx;
        m.vy = d00 * a.y + d10 * a.vy + d01 * b.y + d11 * b.vy;
        m.ax = ux, m.ay = uy;
        out.trajectory.append(m);
      }
    } else {
      // SE(2) / planar control paths: velocities from the displacement.
      auto& prev = out.trajectory.samples().back();
      prev.vx = (b.x - a.x) / duration;
      prev.vy = (b.y - a.y) / duration;
    }
    t += duration;
    b.t = t;
    out.trajectory.append(b);
    a = b;
  }
  if (layout != Layout::SE2) headingsFromMotion(out.trajectory, startYaw);
  else if (startYaw) out.trajectory.samples().front().yaw = *startYaw;
  return out;
}

OmplPathSamples samplesFromPath(const og::PathGeometric& path, std::optional<double> startYaw) {
  OmplPathSamples out;
  const Layout layout = layoutOf(path.getSpaceInformation()->getStateSpace(), "geometric path");
  out.has_heading = layout == Layout::SE2;
  const std::size_t n = path.getStateCount();
  if (n == 0) throw InputError("OMPL geometric path", "", "the path has no states");
  std::vector<TrajectorySample> samples;
  for (std::size_t i = 0; i < n; ++i) samples.push_back(sampleOf(path.getState(static_cast<unsigned>(i)), layout));
  // 4-D states carry speeds, which time the segments (trapezoidal).
  bool timed = layout == Layout::DoubleIntegrator;
  double t = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) {
      const double dist = std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
      const double speed = 0.5 * (std::hypot(samples[i].vx, samples[i].vy) + std::hypot(samples[i - 1].vx, samples[i - 1].vy));
      if (speed > 1e-6 && dist > 0.0) t += dist / speed;
      else timed = false, t += 1.0;
    }
    samples[i].t = t;
  }
  if (!timed)
    for (auto& s : samples) s.vx = s.vy = 0.0;
  out.timed = timed;
  out.trajectory = Trajectory(std::move(samples));
  if (layout != Layout::SE2) headingsFromMotion(out.trajectory, startYaw);
  else if (startYaw) out.trajectory.samples().front().yaw = *startYaw;
  return out;
}

}  // namespace kinonav
