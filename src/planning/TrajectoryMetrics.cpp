#include "kinonav/planning/TrajectoryMetrics.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/NumberChecks.h"
#include "kinonav/planning/SoftCostIntegral.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryConversion.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinonav {

namespace {

double speedOf(const TrajectorySample& s) { return std::hypot(s.vx, s.vy); }

}  // namespace

TrajectoryMetrics measureTrajectory(const Trajectory& trajectory, const Costmap& costmap,
                                    const TrajectoryMetricsOptions& options) {
  if (trajectory.empty()) throw std::invalid_argument("measureTrajectory: empty trajectory");
  requireNonNegative(options.rho, "measureTrajectory", "rho");
  requireNonNegative(options.rho_c, "measureTrajectory", "rho_c");
  requireNonNegative(options.max_speed, "measureTrajectory", "max_speed");
  requireNonNegative(options.max_acceleration, "measureTrajectory", "max_acceleration");
  requireNonNegative(options.check_spacing, "measureTrajectory", "check_spacing");
  requireNonNegative(options.max_clearance, "measureTrajectory", "max_clearance");

  const std::vector<TrajectorySample>& s = trajectory.samples();
  TrajectoryMetrics m;
  m.duration = trajectory.duration();
  m.length = trajectory.length();
  m.effort = trajectory.effort();  // eq. 4, trapezoid over the samples

  // J_c = integral F(p) |v| dt (eq. 18 in the continuum), trapezoid.
  m.soft_cost = softCostTrapezoid(costmap, static_cast<int>(s.size()),
                                  [&](int k, double& t, double& px, double& py, double& speed) {
                                    t = s[k].t;
                                    px = s[k].x;
                                    py = s[k].y;
                                    speed = speedOf(s[k]);
                                  });
  // J + rho T + rho_c J_c (eq. 5 with the soft term of eq. 13).
  m.kinodynamic_cost = m.effort + options.rho * m.duration + options.rho_c * m.soft_cost;

  for (const TrajectorySample& x : s) {
    m.max_speed = std::max(m.max_speed, speedOf(x));
    m.max_acceleration = std::max({m.max_acceleration, std::abs(x.ax), std::abs(x.ay)});
  }
  if (options.max_speed > 0.0) m.speed_violation = std::max(0.0, m.max_speed - options.max_speed);
  if (options.max_acceleration > 0.0)
    m.acceleration_violation = std::max(0.0, m.max_acceleration - options.max_acceleration);

  // Collisions and clearance at poses no more than check_spacing apart along the path.
  const double spacing = options.check_spacing > 0.0 ? options.check_spacing : 0.25 * costmap.resolution();
  m.min_clearance = std::numeric_limits<double>::infinity();
  const auto check = [&](const TrajectorySample& x) {
    ++m.collision_checks;
    bool collides = false;
    double clearance = 0.0;
    if (options.footprint != nullptr) {
      clearance = options.footprint->clearance(x.x, x.y, x.yaw, options.max_clearance);
      collides = options.footprint->inCollision(x.x, x.y, x.yaw);
    } else {
      clearance = costmap.distance(x.x, x.y);
      collides = costmap.cost(x.x, x.y) >= options.cost_threshold;
    }
    m.min_clearance = std::min(m.min_clearance, clearance);
    if (collides) ++m.collisions;
  };
  // The last sample before the path since the previous check would exceed the spacing is checked.
  check(s.front());
  std::size_t last = 0;
  double travelled = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k) {
    const double step = std::hypot(s[k].x - s[k - 1].x, s[k].y - s[k - 1].y);
    if (travelled + step > spacing && last != k - 1) {
      check(s[k - 1]);
      last = k - 1;
      travelled = 0.0;
    }
    travelled += step;
  }
  if (last != s.size() - 1) check(s.back());
  m.collision_free = m.collisions == 0;
  return m;
}

Trajectory controlPathTrajectory(const ompl::control::PathControl& path, double dt, double initialYaw) {
  return toTrajectory(path, dt, initialYaw);
}

Trajectory geometricPathTrajectory(const ompl::geometric::PathGeometric& path, const SpeedLimits& limits,
                                   const TimeParameterizationOptions& options) {
  Trajectory trajectory = timeParameterize(path, limits, options);
  const auto* se2 = dynamic_cast<const ompl::base::SE2StateSpace*>(path.getSpaceInformation()->getStateSpace().get());
  if (se2 == nullptr || path.getStateCount() < 2 || trajectory.empty()) return trajectory;

  // Arc length at each state of the (unblended) path, and the path's yaw there.
  const std::size_t n = path.getStateCount();
  std::vector<double> along(n, 0.0), yaw(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto* s = path.getState(i)->as<ompl::base::SE2StateSpace::StateType>();
    yaw[i] = s->getYaw();
    if (i > 0) {
      const auto* p = path.getState(i - 1)->as<ompl::base::SE2StateSpace::StateType>();
      along[i] = along[i - 1] + std::hypot(s->getX() - p->getX(), s->getY() - p->getY());
    }
  }
  const double total = along.back();
  const double timedLength = trajectory.length();
  std::vector<TrajectorySample>& samples = trajectory.samples();
  double travelled = 0.0;
  std::size_t segment = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (k > 0) travelled += std::hypot(samples[k].x - samples[k - 1].x, samples[k].y - samples[k - 1].y);
    if (!(total > 0.0)) {
      samples[k].yaw = k + 1 == samples.size() ? yaw.back() : yaw.front();
      continue;
    }
    const double s = timedLength > 0.0 ? travelled / timedLength * total : 0.0;
    while (segment + 2 < n && along[segment + 1] < s) ++segment;
    const double length = along[segment + 1] - along[segment];
    const double f = length > 0.0 ? std::clamp((s - along[segment]) / length, 0.0, 1.0) : 1.0;
    samples[k].yaw = normalizeAngle(yaw[segment] + f * normalizeAngle(yaw[segment + 1] - yaw[segment]));
  }
  // Yaw rate by finite differences of the kept yaw.
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 < samples.size() ? k + 1 : k;
    const double dt = samples[b].t - samples[a].t;
    samples[k].wz = dt > 0.0 ? normalizeAngle(samples[b].yaw - samples[a].yaw) / dt : 0.0;
  }
  return trajectory;
}

}  // namespace kinonav
