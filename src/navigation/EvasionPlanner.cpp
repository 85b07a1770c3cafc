#include "kinonav/navigation/EvasionPlanner.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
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

/// Rest-to-rest trapezoidal profile over a distance (or angle) L with speed v and acceleration a.
struct Trapezoid {
  double length = 0.0, speed = 0.0, accel = 0.0;
  double ta = 0.0, tc = 0.0, peak = 0.0;
  double total() const { return 2.0 * ta + tc; }

  Trapezoid(double l, double v, double a) : length(l), speed(v), accel(a) {
    if (!(l > 0.0)) return;
    if (l >= v * v / a) {  // reaches v: accelerate, cruise, decelerate
      ta = v / a;
      tc = (l - v * v / a) / v;
      peak = v;
    } else {  // triangular
      ta = std::sqrt(l / a);
      peak = a * ta;
    }
  }
  /// Position s, speed sd, acceleration sdd at time t in [0, total()].
  void at(double t, double& s, double& sd, double& sdd) const {
    t = std::clamp(t, 0.0, total());
    if (t < ta) {
      s = 0.5 * accel * t * t;
      sd = accel * t;
      sdd = accel;
    } else if (t < ta + tc) {
      s = 0.5 * accel * ta * ta + peak * (t - ta);
      sd = peak;
      sdd = 0.0;
    } else {
      const double td = t - ta - tc;
      s = 0.5 * accel * ta * ta + peak * tc + peak * td - 0.5 * accel * td * td;
      sd = std::max(0.0, peak - accel * td);
      sdd = td < ta ? -accel : 0.0;
      if (t >= total()) s = length;
    }
  }
};

/// Time-optimal 1-D motion from velocity v0 at 0 to rest at D with speeds in [-vNeg, vPos] and
/// |a| <= A: accelerate (or decelerate) towards the peak speed, cruise, decelerate to rest. The
/// direction sigma is that of D beyond the stopping point v0 |v0| / (2 A): moving away, the first
/// phase passes through zero speed.
struct Profile1D {
  bool ok = true;
  double sigma = 1.0, w0 = 0.0, wp = 0.0, accel = 0.0, a1 = 0.0;
  double t1 = 0.0, t2 = 0.0, t3 = 0.0, d1 = 0.0, d2 = 0.0;
  double total() const { return t1 + t2 + t3; }

  Profile1D(double D, double v0, double vPos, double vNeg, double A) : accel(A) {
    if (!(A > 0.0)) {
      ok = std::fabs(D) < kEps && std::fabs(v0) < kEps;
      return;
    }
    const double stop = v0 * std::fabs(v0) / (2.0 * A);
    sigma = D - stop >= 0.0 ? 1.0 : -1.0;
    w0 = sigma * v0;
    const double du = sigma * D;  // > w0 |w0| / (2 A)
    const double limit = sigma > 0.0 ? vPos : vNeg;
    if (!(limit > 0.0) && du - w0 * std::fabs(w0) / (2.0 * A) > kEps) {
      ok = false;  // it would have to move a way it cannot
      return;
    }
    wp = std::max(0.0, limit);
    if (w0 <= wp && (wp * wp - w0 * w0) / (2.0 * A) + wp * wp / (2.0 * A) > du)
      wp = std::sqrt(std::max(0.0, (2.0 * A * du + w0 * w0) / 2.0));  // triangular
    a1 = wp >= w0 ? A : -A;
    t1 = std::fabs(wp - w0) / A;
    d1 = 0.5 * (wp + w0) * t1;
    t3 = wp / A;
    d2 = std::max(0.0, du - d1 - 0.5 * wp * t3);
    t2 = wp > kEps ? d2 / wp : 0.0;
  }
  void at(double t, double& x, double& v, double& a) const {
    double u, w, acc;
    if (t < t1) {
      w = w0 + a1 * t;
      u = w0 * t + 0.5 * a1 * t * t;
      acc = a1;
    } else if (t < t1 + t2) {
      w = wp;
      u = d1 + wp * (t - t1);
      acc = 0.0;
    } else {
      const double tau = std::clamp(t - t1 - t2, 0.0, t3);
      w = std::max(0.0, wp - accel * tau);
      u = d1 + d2 + wp * tau - 0.5 * accel * tau * tau;
      acc = tau < t3 ? -accel : 0.0;
    }
    x = sigma * u;
    v = sigma * w;
    a = sigma * acc;
  }
};

/// Largest speed along the body-frame unit direction \p u within the per-axis limits (and the
/// total planar speed limit); 0 when the robot cannot move that way.
double speedLimitAlong(const RobotModel& r, const Eigen::Vector2d& u) {
  double v = kInf;
  if (u.x() > kEps) v = std::min(v, r.max_vel_x / u.x());
  if (u.x() < -kEps) v = std::min(v, r.max_vel_x_backwards / -u.x());
  if (std::fabs(u.y()) > kEps) v = std::min(v, r.max_vel_y / std::fabs(u.y()));
  if (r.max_vel_trans > 0.0) v = std::min(v, r.max_vel_trans);
  return std::isfinite(v) ? v : 0.0;
}

/// Largest acceleration along the body-frame unit direction \p u within the per-axis limits.
double accelLimitAlong(const RobotModel& r, const Eigen::Vector2d& u) {
  double a = kInf;
  if (std::fabs(u.x()) > kEps) a = std::min(a, r.acc_lim_x / std::fabs(u.x()));
  if (std::fabs(u.y()) > kEps) a = std::min(a, r.acc_lim_y / std::fabs(u.y()));
  return std::isfinite(a) ? a : 0.0;
}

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

/// Least distance from the footprint at sample \p s to the predicted discs at s.t.
double nearestDisc(const RobotModel& robot, const TrajectorySample& s, const std::vector<PredictedObstacle>& obstacles) {
  const auto footprint = bodyAt(robot, s.x, s.y, s.yaw);
  double d = kInf;
  for (const auto& o : obstacles) d = std::min(d, discDistance(footprint, o.positionAt(s.t), o.radius));
  return d;
}

double nearestSweep(const std::vector<Eigen::Vector2d>& footprint, const std::vector<PredictedObstacle>& obstacles,
                    double t0, double t1) {
  double d = kInf;
  for (const auto& o : obstacles) d = std::min(d, EvasionPlanner::sweptDistance(footprint, o, t0, t1));
  return d;
}

void requirePositive(double value, const char* field, bool allowZero = false) {
  if (std::isfinite(value) && (value > 0.0 || (allowZero && value == 0.0))) return;
  std::ostringstream m;
  m << "must be " << (allowZero ? ">= 0" : "> 0") << ", got " << value;
  throw InputError(kSource, field, m.str());
}

}  // namespace

EvasionPlanner::EvasionPlanner(RobotModel robot, EvasionParams params) : robot_(std::move(robot)), params_(params) {
  requirePositive(params_.horizon, "horizon");
  requirePositive(params_.search_radius, "search_radius");
  requirePositive(params_.ring_step, "ring_step");
  requirePositive(params_.angle_step_deg, "angle_step_deg");
  requirePositive(params_.margin, "margin", true);
  requirePositive(params_.path_margin, "path_margin", true);
  requirePositive(params_.static_margin, "static_margin", true);
  requirePositive(params_.time_step, "time_step");
  requirePositive(params_.marks_horizon, "marks_horizon", true);
  requirePositive(params_.pose_horizon, "pose_horizon");
  if (params_.pose_horizon < params_.horizon)
    throw InputError(kSource, "pose_horizon", "must be >= horizon (" + std::to_string(params_.horizon) + "), got " +
                                                  std::to_string(params_.pose_horizon));
  requirePositive(params_.progress_weight, "progress_weight", true);
  requirePositive(params_.clearance_weight, "clearance_weight", true);
  requirePositive(params_.clearance_cap, "clearance_cap", true);
  requirePositive(params_.retry_period, "retry_period", true);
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

Trajectory EvasionPlanner::brakingTrajectory(const TrajectorySample& start) const {
  const Eigen::Vector2d v0(start.vx, start.vy);
  const double speed = v0.norm();
  const Eigen::Vector2d dir = speed > kEps ? Eigen::Vector2d(v0 / speed) : Eigen::Vector2d::Zero();
  // Decelerate along the velocity at the largest rate its body direction allows (the yaw changes
  // little while braking; the base clamps to its limits anyway).
  double decel = speed > kEps ? accelLimitAlong(robot_, PlaneRotation(start.yaw).toBody(dir)) : 0.0;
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
    if (nearestSweep(bodyAt(robot_, s.x, s.y, s.yaw), obstacles, state.t, t1) < params_.margin) return true;
  return false;
}

bool EvasionPlanner::clearOf(const Trajectory& trajectory, double from, const std::vector<PredictedObstacle>& obstacles,
                             double margin, bool holdEnd) const {
  if (obstacles.empty() || trajectory.empty()) return true;
  const double until = from + params_.horizon;
  // Checked at the trajectory's samples and every time_step in between.
  const double t0 = std::max(from, trajectory.startTime());
  const double t1 = std::min(until, trajectory.endTime());
  double threshold = margin;
  bool first = true;
  for (double t = t0; t <= t1 + kEps; t += params_.time_step) {
    const double d = nearestDisc(robot_, trajectory.sampleAt(std::min(t, t1)), obstacles);
    if (first) threshold = std::min(margin, d);  // already closer: may not get any closer
    first = false;
    if (!(d > 0.0) || d < threshold - kEps) return false;
  }
  if (!holdEnd || trajectory.endTime() >= until) return true;
  const TrajectorySample& end = trajectory.back();
  const double sweep = nearestSweep(bodyAt(robot_, end.x, end.y, end.yaw), obstacles,
                                    std::max(from, trajectory.endTime()), until);
  return sweep > 0.0 && sweep >= (first ? margin : threshold) - kEps;
}

EvasionResult EvasionPlanner::plan(const Costmap& costmap, const EvasionRequest& request) const {
  const TrajectorySample& start = request.start;
  for (double v : {start.t, start.x, start.y, start.yaw, start.vx, start.vy, start.wz})
    if (!std::isfinite(v)) throw InputError(kSource, "start", "the start state must be finite");
  for (const auto& o : request.obstacles)
    if (!o.position.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.stamp) || !(o.radius >= 0.0) ||
        !std::isfinite(o.radius))
      throw InputError(kSource, "obstacles", "obstacle " + std::to_string(o.id) + " is not finite or has a negative radius");

  EvasionResult result;
  const auto& obstacles = request.obstacles;
  // The static check: the costmap's grid without the obstacles' own marks (cells within their
  // discs swept over marks_horizon), which the space-time check covers exactly.
  std::optional<Costmap> unmarked;
  {
    OccupancyGrid grid = costmap.grid();
    const double res = grid.resolution(), reach = res * std::sqrt(2.0);
    bool cleared = false;
    for (const auto& o : obstacles) {
      const Eigen::Vector2d a = o.positionAt(o.stamp), b = o.positionAt(o.stamp + params_.marks_horizon);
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
    if (cleared) unmarked.emplace(grid, robot_, costmap.params());
  }
  const FootprintChecker checker(unmarked ? *unmarked : costmap, robot_);
  const double t0 = start.t, until = start.t + params_.horizon;
  const double dt = params_.time_step;

  const Trajectory braking = brakingTrajectory(start);
  const TrajectorySample rest = braking.back();
  const Eigen::Vector2d restPoint(rest.x, rest.y), startPoint(start.x, start.y);
  const double startDisc = nearestDisc(robot_, start, obstacles);
  const double pathThreshold = std::min(params_.path_margin, startDisc);  // already closer: no closer
  bool staticHit = false;
  const auto pathSampleOk = [&](const TrajectorySample& s) {
    staticHit = checker.inCollision(s.x, s.y, s.yaw);
    if (staticHit) return false;
    const double d = nearestDisc(robot_, s, obstacles);
    return d > 0.0 && d >= pathThreshold - kEps;
  };
  // The braking (the start of the turning manoeuvres), checked once.
  bool brakingOk = true;
  bool brakingStatic = false;
  for (const auto& s : braking.samples()) {
    if (s.t == start.t) continue;  // the robot is where it is
    if (!pathSampleOk(s)) {
      brakingOk = false;
      brakingStatic = staticHit;
      break;
    }
  }
  // The yaw rate is braked in every manoeuvre; a shift moves in the body frame of the final yaw.
  const double alpha = robot_.acc_lim_theta;
  const double tw = std::fabs(start.wz) / alpha, sw = start.wz >= 0.0 ? 1.0 : -1.0;
  const double shiftYaw = normalizeAngle(start.yaw + start.wz * tw - 0.5 * sw * alpha * tw * tw);
  const auto yawAt = [&](double t) {
    const double tau = std::min(t - start.t, tw);
    return std::pair<double, double>(normalizeAngle(start.yaw + start.wz * tau - 0.5 * sw * alpha * tau * tau),
                                     tau < tw ? start.wz - sw * alpha * tau : 0.0);
  };
  const PlaneRotation shiftFrame(shiftYaw);
  const Eigen::Vector2d v0Body = shiftFrame.toBody(start.vx, start.vy);

  const double progressScale = 1.0 / robot_.max_vel_x;
  double bestCost = kInf;
  enum class Kind { Brake, Shift, TurnAndWalk };
  const auto consider = [&](const Eigen::Vector2d& target, Kind kind) {
    ++result.candidates;
    if (kind != Kind::Shift && !brakingOk) {
      ++(brakingStatic ? result.rejected_static : result.rejected_path);
      return;
    }
    // Timing (closed form) first: the cheap rejections come before the sample-by-sample checks.
    double finalYaw = rest.yaw, turn = 0.0, arrival = rest.t;
    std::optional<Profile1D> px, py;
    std::optional<Trapezoid> rotation, walk;
    Eigen::Vector2d dir = Eigen::Vector2d::Zero();
    if (kind == Kind::Shift) {
      const Eigen::Vector2d d = shiftFrame.toBody(target - startPoint);
      const bool lateral = std::fabs(d.y()) > kEps || std::fabs(v0Body.y()) > kEps;
      double forward = robot_.max_vel_x, backward = robot_.max_vel_x_backwards, side = robot_.max_vel_y;
      if (robot_.max_vel_trans > 0.0) {  // both axes at their limits stay within the planar limit
        const double cap = lateral ? std::sqrt(std::max(0.0, robot_.max_vel_trans * robot_.max_vel_trans - side * side))
                                   : robot_.max_vel_trans;
        forward = std::min(forward, cap);
        backward = std::min(backward, cap);
        side = std::min(side, robot_.max_vel_trans);
      }
      px.emplace(d.x(), v0Body.x(), forward, backward, robot_.acc_lim_x);
      py.emplace(d.y(), v0Body.y(), side, side, robot_.acc_lim_y);
      if (!px->ok || !py->ok) {
        ++result.rejected_slow;  // not a way this robot can move
        return;
      }
      finalYaw = shiftYaw;
      arrival = start.t + std::max({px->total(), py->total(), tw});
    } else if (kind == Kind::TurnAndWalk) {
      const Eigen::Vector2d d = target - restPoint;
      const double length = d.norm();
      dir = d / length;
      finalYaw = std::atan2(dir.y(), dir.x());
      turn = angleDifference(finalYaw, rest.yaw);
      rotation.emplace(std::fabs(turn), robot_.max_vel_theta, robot_.acc_lim_theta);
      walk.emplace(length, speedLimitAlong(robot_, Eigen::Vector2d(1.0, 0.0)), robot_.acc_lim_x);
      arrival = rest.t + rotation->total() + walk->total();
    }
    if (arrival > until + kEps) {
      ++result.rejected_slow;
      return;
    }
    // The pose: clear of the grid and of every swept disc over the whole horizon.
    const double staticClearance = checker.clearance(target.x(), target.y(), finalYaw, 1.0);
    if (checker.inCollision(target.x(), target.y(), finalYaw) || staticClearance < params_.static_margin) {
      ++result.rejected_static;
      return;
    }
    const double sweep =
        nearestSweep(bodyAt(robot_, target.x(), target.y(), finalYaw), obstacles, t0, t0 + params_.pose_horizon);
    if (sweep < params_.margin) {
      ++result.rejected_sweep;
      return;
    }
    double progress = 0.0;
    if (request.preferred) progress = (target - *request.preferred).norm() - (startPoint - *request.preferred).norm();
    const double cost = (arrival - t0) + params_.progress_weight * progress * progressScale -
                        params_.clearance_weight * std::min(sweep, params_.clearance_cap) * progressScale;
    if (!(cost < bestCost)) return;  // a cheaper one is already safe: no need to check this one's path
    // The manoeuvre, sample by sample.
    Trajectory trajectory;
    if (kind != Kind::Shift) trajectory = braking;
    else trajectory.append(start);
    const double from = trajectory.back().t;
    const double tr = rotation ? rest.t + rotation->total() : rest.t;
    const double sign = turn >= 0.0 ? 1.0 : -1.0;
    for (long k = 1;; ++k) {
      const double t = std::min(arrival, from + k * dt);
      TrajectorySample s;
      s.t = t;
      s.x = rest.x;
      s.y = rest.y;
      s.yaw = rest.yaw;
      if (kind == Kind::Shift) {
        double bx, bvx, bax, by, bvy, bay;
        px->at(t - start.t, bx, bvx, bax);
        py->at(t - start.t, by, bvy, bay);
        const Eigen::Vector2d position = shiftFrame.placeAt(start.x, start.y, bx, by);
        const Eigen::Vector2d velocity = shiftFrame.toWorld(bvx, bvy);
        const Eigen::Vector2d acceleration = shiftFrame.toWorld(bax, bay);
        s.x = position.x();
        s.y = position.y();
        s.vx = velocity.x();
        s.vy = velocity.y();
        s.ax = acceleration.x();
        s.ay = acceleration.y();
        std::tie(s.yaw, s.wz) = yawAt(t);
      } else if (kind == Kind::TurnAndWalk && t < tr) {
        double a = 0.0, w = 0.0, dw = 0.0;
        rotation->at(t - rest.t, a, w, dw);
        s.yaw = normalizeAngle(rest.yaw + sign * a);
        s.wz = sign * w;
      } else if (kind == Kind::TurnAndWalk) {
        double along = 0.0, v = 0.0, acc = 0.0;
        walk->at(t - tr, along, v, acc);
        s.yaw = finalYaw;
        s.x = rest.x + dir.x() * along;
        s.y = rest.y + dir.y() * along;
        s.vx = dir.x() * v;
        s.vy = dir.y() * v;
        s.ax = dir.x() * acc;
        s.ay = dir.y() * acc;
      }
      if (t >= arrival) {  // exactly the pose, at rest
        s.x = target.x();
        s.y = target.y();
        s.yaw = finalYaw;
        s.vx = s.vy = s.wz = s.ax = s.ay = 0.0;
      }
      if (s.t > trajectory.back().t + kEps) {
        if (!pathSampleOk(s)) {
          ++(staticHit ? result.rejected_static : result.rejected_path);
          return;
        }
        trajectory.append(s);
      }
      if (t >= arrival) break;
    }
    bestCost = cost;
    result.found = true;
    result.trajectory = std::move(trajectory);
    result.x = target.x();
    result.y = target.y();
    result.yaw = finalYaw;
    result.arrival = result.trajectory.endTime();
    result.sweep_clearance = sweep;
    result.static_clearance = staticClearance;
    result.manoeuvre = kind == Kind::Brake ? "brake" : (kind == Kind::Shift ? "shift" : "turn_and_walk");
  };

  consider(restPoint, Kind::Brake);
  const int rings = static_cast<int>(std::floor(params_.search_radius / params_.ring_step + 1e-9));
  const int spokes = std::max(1, static_cast<int>(std::lround(360.0 / params_.angle_step_deg)));
  for (int i = 1; i <= rings; ++i)
    for (int j = 0; j < spokes; ++j) {
      const double angle = 2.0 * M_PI * j / spokes;
      const Eigen::Vector2d target = restPoint + i * params_.ring_step * Eigen::Vector2d(std::cos(angle), std::sin(angle));
      consider(target, Kind::Shift);
      // Turning first only differs when the heading changes.
      if (std::fabs(angleDifference(angle, rest.yaw)) > 1e-3) consider(target, Kind::TurnAndWalk);
    }

  std::ostringstream m;
  if (result.found) {
    m << result.manoeuvre << " to (" << result.x << ", " << result.y << ", " << result.yaw << ") by t = " << result.arrival
      << " s, sweep clearance " << result.sweep_clearance << " m";
  } else {
    m << "no evasion: of " << result.candidates << " candidates " << result.rejected_static << " hit the map, "
      << result.rejected_sweep << " lie in a swept disc, " << result.rejected_path << " meet an obstacle on the way, "
      << result.rejected_slow << " end after the " << params_.horizon << " s horizon or cannot be driven";
  }
  result.message = m.str();
  return result;
}

}  // namespace kinonav
