#include "kinonav/navigation/EvasionPlanner.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/NumberChecks.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/navigation/Shape.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>
#include <utility>

namespace kinonav {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;
constexpr const char* kSource = "navigation.evasion";

/// The footprint at a pose; a point robot is its centre.
std::vector<Eigen::Vector2d> bodyAt(const RobotModel& robot, double x, double y, double yaw) {
  std::vector<Eigen::Vector2d> body = robot.footprintAt(x, y, yaw);
  if (body.empty()) body.emplace_back(x, y);
  return body;
}

/// Distance from polygon \p poly to the disc (centre \p c, radius \p r); negative inside.
double discDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& c, double r) {
  if (geometry::polygonContains(poly, c)) return -r;
  double d = kInf;
  for (std::size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, geometry::pointSegmentDistance(c, poly[i], poly[(i + 1) % poly.size()]));
  return d - r;
}

/// Least distance from the footprint at sample \p s to the predicted discs at s.t (\p trails:
/// and to where each may be on its trail then).
double nearestDisc(const RobotModel& robot, const TrajectorySample& s, const std::vector<PredictedObstacle>& obstacles,
                   bool trails) {
  const auto footprint = bodyAt(robot, s.x, s.y, s.yaw);
  double d = kInf;
  for (const auto& o : obstacles) {
    d = std::min(d, discDistance(footprint, o.positionAt(s.t), o.radius));
    if (trails) d = std::min(d, EvasionPlanner::trailDistance(footprint, o, s.t));
  }
  return d;
}

/// Least distance from \p footprint to the discs swept over [t0, t1] (\p trails: and to where
/// each may be on its trail by t1).
double nearestSweep(const std::vector<Eigen::Vector2d>& footprint, const std::vector<PredictedObstacle>& obstacles,
                    double t0, double t1, bool trails) {
  double d = kInf;
  for (const auto& o : obstacles) {
    d = std::min(d, EvasionPlanner::sweptDistance(footprint, o, t0, t1));
    if (trails) d = std::min(d, EvasionPlanner::trailDistance(footprint, o, t1));
  }
  return d;
}


}  // namespace

EvasionPlanner::EvasionPlanner(RobotModel robot, EvasionParams params) : robot_(std::move(robot)), params_(params) {
  requirePositiveField(params_.horizon, kSource, "horizon");
  requirePositiveField(params_.search_radius, kSource, "search_radius");
  requirePositiveField(params_.ring_step, kSource, "ring_step");
  requirePositiveField(params_.angle_step_deg, kSource, "angle_step_deg");
  requireNonNegativeField(params_.margin, kSource, "margin");
  requireNonNegativeField(params_.path_margin, kSource, "path_margin");
  requireNonNegativeField(params_.static_margin, kSource, "static_margin");
  requirePositiveField(params_.time_step, kSource, "time_step");
  requireNonNegativeField(params_.marks_horizon, kSource, "marks_horizon");
  requirePositiveField(params_.pose_horizon, kSource, "pose_horizon");
  if (params_.pose_horizon < params_.horizon)
    throw InputError(kSource, "pose_horizon", "must be >= horizon (" + std::to_string(params_.horizon) + "), got " +
                                                  std::to_string(params_.pose_horizon));
  requireNonNegativeField(params_.progress_weight, kSource, "progress_weight");
  requireNonNegativeField(params_.clearance_weight, kSource, "clearance_weight");
  requireNonNegativeField(params_.clearance_cap, kSource, "clearance_cap");
  requireNonNegativeField(params_.retry_period, kSource, "retry_period");
  const std::string robotSource = robot_.source.empty() ? "robot" : robot_.source;
  if (!(robot_.max_vel_x > 0.0) || !(robot_.acc_lim_x > 0.0) || !(robot_.max_vel_theta > 0.0) ||
      !(robot_.acc_lim_theta > 0.0))
    throw InputError(robotSource, "max_vel_x, acc_lim_x, max_vel_theta, acc_lim_theta",
                     "the evasion manoeuvre needs all four > 0");
}

double EvasionPlanner::sweptDistance(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& o,
                                     double t0, double t1) {
  const Eigen::Vector2d a = o.positionAt(t0), b = o.positionAt(t1);
  if (footprint.empty()) return kInf;
  if (geometry::polygonContains(footprint, a)) return -o.radius;
  double d = kInf;
  for (std::size_t i = 0; i < footprint.size(); ++i)
    d = std::min(d, geometry::segmentSegmentDistance(footprint[i], footprint[(i + 1) % footprint.size()], a, b));
  return d - o.radius;
}

double EvasionPlanner::trailDistance(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& o,
                                     double t) {
  if (footprint.empty() || o.trail.empty()) return kInf;
  const double reach = o.reachableOnTrail(t);
  const double rr = reach * reach;
  double d = kInf;
  for (std::size_t k = 0; k < o.trail.size(); ++k) {
    // The part of the segment within reach of the position: |a + u (b - a) - p| <= reach.
    const Eigen::Vector2d a = o.trail[k], b = o.trail[k + 1 < o.trail.size() ? k + 1 : k];
    const Eigen::Vector2d ab = b - a, pa = a - o.position;
    const double qa = ab.squaredNorm(), qb = 2.0 * ab.dot(pa), qc = pa.squaredNorm() - rr;
    double u0 = 0.0, u1 = 1.0;
    if (qa > kEps * kEps) {
      const double disc = qb * qb - 4.0 * qa * qc;
      if (disc < 0.0) continue;
      const double root = std::sqrt(disc);
      u0 = std::max(0.0, (-qb - root) / (2.0 * qa));
      u1 = std::min(1.0, (-qb + root) / (2.0 * qa));
      if (u0 > u1) continue;
    } else if (qc > 0.0) {
      continue;  // a point out of reach
    }
    const Eigen::Vector2d c = a + u0 * ab, e = a + u1 * ab;
    if (geometry::polygonContains(footprint, c)) return -o.radius - o.trail_tolerance;
    for (std::size_t i = 0; i < footprint.size(); ++i)
      d = std::min(d, geometry::segmentSegmentDistance(footprint[i], footprint[(i + 1) % footprint.size()], c, e));
  }
  return d - o.radius - o.trail_tolerance;
}

Trajectory EvasionPlanner::brakingTrajectory(const TrajectorySample& start) const {
  const Eigen::Vector2d v0(start.vx, start.vy);
  const double speed = v0.norm();
  const Eigen::Vector2d dir = speed > kEps ? Eigen::Vector2d(v0 / speed) : Eigen::Vector2d::Zero();
  // Decelerate along the velocity at the largest rate its body direction allows (the yaw changes
  // little while braking; the base clamps to its limits anyway).
  double decel = speed > kEps ? accelLimitAlong(robot_, worldToBody(dir, start.yaw)) : 0.0;
  if (!(decel > 0.0)) decel = robot_.acc_lim_x;
  const double tv = speed > kEps ? speed / decel : 0.0;
  const double alpha = robot_.acc_lim_theta;
  const double tw = std::fabs(start.wz) / alpha;
  const double tb = std::max(tv, tw);
  const double sw = start.wz >= 0.0 ? 1.0 : -1.0;
  Trajectory out;
  const long steps = static_cast<long>(std::ceil(tb / params_.time_step - 1e-9));
  for (long k = 0; k <= steps; ++k) {
    const double t = std::min(tb, k * params_.time_step);
    const double tauV = std::min(t, tv), tauW = std::min(t, tw);
    TrajectorySample s;
    s.t = start.t + t;
    const double along = speed * tauV - 0.5 * decel * tauV * tauV;
    s.x = start.x + dir.x() * along;
    s.y = start.y + dir.y() * along;
    const double v = std::max(0.0, speed - decel * tauV);
    s.vx = dir.x() * v;
    s.vy = dir.y() * v;
    const double a = t < tv ? -decel : 0.0;
    s.ax = dir.x() * a;
    s.ay = dir.y() * a;
    s.yaw = normalizeAngle(start.yaw + start.wz * tauW - 0.5 * sw * alpha * tauW * tauW);
    s.wz = t < tw ? start.wz - sw * alpha * tauW : 0.0;
    if (k == 0) s = start;  // exactly the start state
    if (!out.empty() && s.t <= out.back().t) continue;
    out.append(s);
  }
  if (out.empty()) out.append(start);
  return out;
}

bool EvasionPlanner::threatened(const TrajectorySample& state, const std::vector<PredictedObstacle>& obstacles) const {
  if (obstacles.empty()) return false;
  const double t1 = state.t + params_.horizon;
  const Trajectory braking = brakingTrajectory(state);
  for (const auto& s : braking.samples())
    if (nearestSweep(bodyAt(robot_, s.x, s.y, s.yaw), obstacles, state.t, t1, params_.trails) < params_.margin)
      return true;
  return false;
}

bool EvasionPlanner::clearOf(const Trajectory& trajectory, double from, const std::vector<PredictedObstacle>& obstacles,
                             double margin, bool holdEnd, bool withTrails) const {
  const bool trails = withTrails && params_.trails;
  if (obstacles.empty() || trajectory.empty()) return true;
  const double until = from + params_.horizon;
  // Checked at the trajectory's samples and every time_step in between.
  const double t0 = std::max(from, trajectory.startTime());
  const double t1 = std::min(until, trajectory.endTime());
  double threshold = margin;
  bool first = true;
  for (double t = t0; t <= t1 + kEps; t += params_.time_step) {
    const double d = nearestDisc(robot_, trajectory.sampleAt(std::min(t, t1)), obstacles, trails);
    if (first) threshold = std::min(margin, d);  // already closer: may not get any closer
    first = false;
    if (!(d > 0.0) || d < threshold - kEps) return false;
  }
  if (!holdEnd || trajectory.endTime() >= until) return true;
  const TrajectorySample& end = trajectory.back();
  const double sweep = nearestSweep(bodyAt(robot_, end.x, end.y, end.yaw), obstacles,
                                    std::max(from, trajectory.endTime()), until, trails);
  return sweep > 0.0 && sweep >= (first ? margin : threshold) - kEps;
}

namespace {

/// The costmap without the obstacles' own marks (grid cells within their discs swept over
/// \p marksHorizon), which the space-time check covers exactly; empty when none was marked.
std::optional<Costmap> withoutObstacleMarks(const Costmap& costmap, const RobotModel& robot,
                                            const std::vector<PredictedObstacle>& obstacles, double marksHorizon) {
  OccupancyGrid grid = costmap.grid();
  const double res = grid.resolution(), reach = res * std::sqrt(2.0);
  bool cleared = false;
  for (const auto& o : obstacles) {
    const Eigen::Vector2d a = o.positionAt(o.stamp), b = o.positionAt(o.stamp + marksHorizon);
    const Eigen::Vector2d lo = a.cwiseMin(b).array() - (o.radius + reach), hi = a.cwiseMax(b).array() + (o.radius + reach);
    int x0, y0, x1, y1;
    grid.worldToCell(lo.x(), lo.y(), x0, y0);
    grid.worldToCell(hi.x(), hi.y(), x1, y1);
    for (int cy = std::max(0, y0); cy <= std::min(grid.height() - 1, y1); ++cy)
      for (int cx = std::max(0, x0); cx <= std::min(grid.width() - 1, x1); ++cx) {
        if (grid.at(cx, cy) != CellState::Occupied) continue;
        const Eigen::Vector2d c(grid.originX() + (cx + 0.5) * res, grid.originY() + (cy + 0.5) * res);
        if (geometry::pointSegmentDistance(c, a, b) <= o.radius + reach) {
          grid.set(cx, cy, CellState::Free);
          cleared = true;
        }
      }
  }
  if (!cleared) return std::nullopt;
  return Costmap(grid, robot, costmap.params());
}

/// One plan() call's candidates: each pose and manoeuvre through the checks, cheapest rejections
/// first, the cheapest safe one kept in the result.
class CandidateSearch {
public:
  CandidateSearch(const EvasionPlanner& planner, const FootprintChecker& checker, const EvasionRequest& request,
                  const Trajectory& braking, EvasionResult& result)
      : robot_(planner.robot()),
        params_(planner.params()),
        checker_(checker),
        request_(request),
        braking_(braking),
        result_(result),
        trails_(params_.trails),
        pathThreshold_(std::min(params_.path_margin, nearestDisc(robot_, request.start, request.obstacles, trails_))) {
    // The braking (the start of the turning manoeuvres), checked once.
    for (const auto& s : braking_.samples()) {
      if (s.t == request_.start.t) continue;  // the robot is where it is
      if (!pathSampleOk(s)) {
        brakingOk_ = false;
        brakingStatic_ = staticHit_;
        break;
      }
    }
  }

  void consider(const Eigen::Vector2d& target, const EvasionManoeuvre& manoeuvre) {
    ++result_.candidates;
    if (manoeuvre.startsWithBraking() && !brakingOk_) {
      ++(brakingStatic_ ? result_.rejected_static : result_.rejected_path);
      return;
    }
    // Timing (closed form) first: the cheap rejections come before the sample-by-sample checks.
    if (!manoeuvre.drivable()) {
      ++result_.rejected_slow;  // not a way this robot can move
      return;
    }
    const TrajectorySample& start = request_.start;
    const double t0 = start.t, arrival = manoeuvre.arrival(), finalYaw = manoeuvre.finalYaw();
    if (arrival > t0 + params_.horizon + kEps) {
      ++result_.rejected_slow;
      return;
    }
    // The pose: clear of the grid and of every swept disc over the whole horizon.
    const double staticClearance = checker_.clearance(target.x(), target.y(), finalYaw, 1.0);
    if (checker_.inCollision(target.x(), target.y(), finalYaw) || staticClearance < params_.static_margin) {
      ++result_.rejected_static;
      return;
    }
    const double sweep = nearestSweep(bodyAt(robot_, target.x(), target.y(), finalYaw), request_.obstacles, t0,
                                      t0 + params_.pose_horizon, trails_);
    if (sweep < params_.margin) {
      ++result_.rejected_sweep;
      return;
    }
    const double cost = costOf(target, arrival, sweep);
    if (!(cost < bestCost_)) return;  // a cheaper one is already safe: no need to check this one's path
    Trajectory trajectory;
    if (!drive(target, manoeuvre, trajectory)) return;
    bestCost_ = cost;
    result_.found = true;
    result_.trajectory = std::move(trajectory);
    result_.x = target.x();
    result_.y = target.y();
    result_.yaw = finalYaw;
    result_.arrival = result_.trajectory.endTime();
    result_.sweep_clearance = sweep;
    result_.static_clearance = staticClearance;
    result_.manoeuvre = manoeuvre.kind();
  }

private:
  /// Arrival time, plus lost progress towards the preferred point, minus sweep clearance.
  double costOf(const Eigen::Vector2d& target, double arrival, double sweep) const {
    const double progressScale = 1.0 / robot_.max_vel_x;
    const Eigen::Vector2d startPoint(request_.start.x, request_.start.y);
    double progress = 0.0;
    if (request_.preferred) progress = (target - *request_.preferred).norm() - (startPoint - *request_.preferred).norm();
    return (arrival - request_.start.t) + params_.progress_weight * progress * progressScale -
           params_.clearance_weight * std::min(sweep, params_.clearance_cap) * progressScale;
  }

  /// The manoeuvre sampled every time_step and checked sample by sample; false (counted) when a
  /// sample collides.
  bool drive(const Eigen::Vector2d& target, const EvasionManoeuvre& manoeuvre, Trajectory& trajectory) {
    if (manoeuvre.startsWithBraking()) trajectory = braking_;
    else trajectory.append(request_.start);
    const double from = trajectory.back().t, arrival = manoeuvre.arrival();
    for (long k = 1;; ++k) {
      const double t = std::min(arrival, from + k * params_.time_step);
      TrajectorySample s = manoeuvre.sampleAt(t);
      if (t >= arrival) {  // exactly the pose, at rest
        s.x = target.x();
        s.y = target.y();
        s.yaw = manoeuvre.finalYaw();
        s.vx = s.vy = s.wz = s.ax = s.ay = 0.0;
      }
      if (s.t > trajectory.back().t + kEps) {
        if (!pathSampleOk(s)) {
          ++(staticHit_ ? result_.rejected_static : result_.rejected_path);
          return false;
        }
        trajectory.append(s);
      }
      if (t >= arrival) return true;
    }
  }

  bool pathSampleOk(const TrajectorySample& s) {
    staticHit_ = checker_.inCollision(s.x, s.y, s.yaw);
    if (staticHit_) return false;
    const double d = nearestDisc(robot_, s, request_.obstacles, trails_);
    return d > 0.0 && d >= pathThreshold_ - kEps;
  }

  const RobotModel& robot_;
  const EvasionParams& params_;
  const FootprintChecker& checker_;
  const EvasionRequest& request_;
  const Trajectory& braking_;
  EvasionResult& result_;
  const bool trails_;
  const double pathThreshold_;  ///< already closer than path_margin at the start: no closer
  bool staticHit_ = false;      ///< the last failed sample hit the grid (else a predicted disc)
  bool brakingOk_ = true, brakingStatic_ = false;
  double bestCost_ = kInf;
};

}  // namespace

EvasionResult EvasionPlanner::plan(const Costmap& costmap, const EvasionRequest& request) const {
  const TrajectorySample& start = request.start;
  for (double v : {start.t, start.x, start.y, start.yaw, start.vx, start.vy, start.wz})
    if (!std::isfinite(v)) throw InputError(kSource, "start", "the start state must be finite");
  for (const auto& o : request.obstacles)
    if (!o.position.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.stamp) || !(o.radius >= 0.0) ||
        !std::isfinite(o.radius))
      throw InputError(kSource, "obstacles", "obstacle " + std::to_string(o.id) + " is not finite or has a negative radius");

  EvasionResult result;
  const std::optional<Costmap> unmarked = withoutObstacleMarks(costmap, robot_, request.obstacles, params_.marks_horizon);
  const FootprintChecker checker(unmarked ? *unmarked : costmap, robot_);
  const Trajectory braking = brakingTrajectory(start);
  const ManoeuvreStart from(robot_, start, braking.back());
  CandidateSearch search(*this, checker, request, braking, result);

  // Candidates on rings around where braking ends.
  const Eigen::Vector2d restPoint(from.rest.x, from.rest.y);
  search.consider(restPoint, BrakeManoeuvre(from));
  const int rings = static_cast<int>(std::floor(params_.search_radius / params_.ring_step + 1e-9));
  const int spokes = std::max(1, static_cast<int>(std::lround(360.0 / params_.angle_step_deg)));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < spokes; ++j) {
      const double angle = 2.0 * M_PI * j / spokes;
      const Eigen::Vector2d target = restPoint + i * params_.ring_step * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      search.consider(target, ShiftManoeuvre(robot_, from, target));
      // Turning first only differs when the heading changes.
      if (std::fabs(angleDifference(angle, from.rest.yaw)) > 1e-3)
        search.consider(target, TurnAndWalkManoeuvre(robot_, from, target));
    }

  std::ostringstream m;
  if (result.found) {
    m << toString(result.manoeuvre) << " to (" << result.x << ", " << result.y << ", " << result.yaw << ") by t = "
      << result.arrival << " s, sweep clearance " << result.sweep_clearance << " m";
  } else {
    m << "no evasion: of " << result.candidates << " candidates " << result.rejected_static << " hit the map, "
      << result.rejected_sweep << " lie in a swept disc, " << result.rejected_path << " meet an obstacle on the way, "
      << result.rejected_slow << " end after the " << params_.horizon << " s horizon or cannot be driven";
  }
  result.message = m.str();
  return result;
}

}  // namespace kinonav
