#include "kinonav/planning/TimeParameterization.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/NumberChecks.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
/// Turns below this are straight; within this of pi they are reversals.
constexpr double kAngleEps = 1e-9;
constexpr double kLengthEps = 1e-12;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d leftNormal(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

/// max(|cos psi|, |sin psi|): the largest world-axis component of a unit vector at angle psi.
double unitAxisNorm(double psi) { return std::max(std::abs(std::cos(psi)), std::abs(std::sin(psi))); }

/// The largest unitAxisNorm over the angles [from, from + sweep], sweep >= 0. Between two multiples
/// of pi/2 (where it is 1) the function falls to 1/sqrt(2) and rises again, so the maximum is 1 when
/// the range holds such a multiple and at one of its ends otherwise.
double largestAxisNorm(double from, double sweep) {
  const double quarter = 0.5 * kPi;
  if (std::ceil(from / quarter) * quarter <= from + sweep) return 1.0;
  return std::max(unitAxisNorm(from), unitAxisNorm(from + sweep));
}
}  // namespace

TimingModel parseTimingModel(const std::string& name, const std::string& source, const std::string& field) {
  if (name == "isotropic") return TimingModel::Isotropic;
  if (name == "omni") return TimingModel::Omni;
  throw InputError(source, field, "expected isotropic or omni, got '" + name + "'");
}

const char* toString(TimingModel model) { return model == TimingModel::Omni ? "omni" : "isotropic"; }

SpeedLimits SpeedLimits::fromRobot(const RobotModel& robot, bool headingFollowsPath) {
  SpeedLimits l;
  l.max_speed = robot.max_vel_trans > 0.0 ? std::min(robot.max_vel_x, robot.max_vel_trans) : robot.max_vel_x;
  l.max_acceleration = robot.acc_lim_x;
  l.max_lateral_acceleration = robot.acc_lim_y > 0.0 ? robot.acc_lim_y : robot.acc_lim_x;
  l.max_yaw_rate = headingFollowsPath ? robot.max_vel_theta : 0.0;
  return l;
}

SpeedLimits SpeedLimits::isotropic(const RobotModel& robot) {
  SpeedLimits l;
  l.max_speed = robot.max_vel_x;
  l.max_axis_acceleration = robot.acc_lim_x;
  // The box |a_x|, |a_y| <= acc_lim_x holds at most sqrt(2) acc_lim_x in any direction; the
  // per-piece limits (buildPieces) are the exact ones.
  l.max_acceleration = std::sqrt(2.0) * robot.acc_lim_x;
  l.max_lateral_acceleration = std::sqrt(2.0) * robot.acc_lim_x;
  l.max_yaw_rate = 0.0;
  return l;
}

SpeedLimits SpeedLimits::forModel(const RobotModel& robot, TimingModel model) {
  return model == TimingModel::Omni ? fromRobot(robot, true) : isotropic(robot);
}

void SpeedLimits::validate(const std::string& source) const {
  requirePositiveField(max_speed, source, "max_speed");
  requirePositiveField(max_acceleration, source, "max_acceleration");
  requirePositiveField(max_lateral_acceleration, source, "max_lateral_acceleration");
  if (!std::isfinite(max_yaw_rate) || max_yaw_rate < 0.0)
    throw InputError(source, "max_yaw_rate", "must be a finite number >= 0 (0 = no limit), got " +
                                                 std::to_string(max_yaw_rate));
  if (!std::isfinite(max_axis_acceleration) || max_axis_acceleration < 0.0)
    throw InputError(source, "max_axis_acceleration",
                     "must be a finite number >= 0 (0 = no limit), got " + std::to_string(max_axis_acceleration));
}

TimeParameterization::TimeParameterization(std::vector<Eigen::Vector2d> polyline, const SpeedLimits& limits,
                                           const TimeParameterizationOptions& options)
    : limits_(limits), options_(options) {
  const std::string source = "time parameterization";
  limits_.validate(source);
  if (!std::isfinite(options_.max_corner_deviation) || options_.max_corner_deviation < 0.0)
    throw InputError(source, "max_corner_deviation",
                     "must be a finite number >= 0, got " + std::to_string(options_.max_corner_deviation));
  requirePositiveField(options_.sample_period, source, "sample_period");
  if (polyline.empty()) throw InputError(source, "path", "has no points");
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    const Eigen::Vector2d& p = polyline[i];
    if (!p.allFinite()) throw InputError(source, "path", "point " + std::to_string(i) + " is not finite");
    if (points.empty() || (p - points.back()).norm() > kLengthEps) points.push_back(p);
  }
  single_ = points.front();
  if (points.size() >= 2) {
    buildPieces(points);
    buildProfile();
  }
}

void TimeParameterization::buildPieces(const std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  std::vector<double> segLength(n - 1);
  std::vector<Eigen::Vector2d> segDir(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Eigen::Vector2d d = p[i + 1] - p[i];
    segLength[i] = d.norm();
    segDir[i] = d / segLength[i];
  }
  // Blend at each interior vertex: tangent distance, radius and signed turn; or a full stop.
  std::vector<double> tangent(n, 0.0), radius(n, 0.0), turn(n, 0.0);
  std::vector<bool> stop(n, false);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Vector2d& din = segDir[i - 1];
    const Eigen::Vector2d& dout = segDir[i];
    const double theta = std::atan2(cross(din, dout), din.dot(dout));
    const double absTheta = std::abs(theta);
    if (absTheta < kAngleEps) continue;  // straight on
    if (kPi - absTheta < kAngleEps) {    // reversal: stop, turn on the spot
      stop[i] = true;
      continue;
    }
    const double half = 0.5 * absTheta;
    // Deviation of the arc's midpoint from the corner: r (1/cos(theta/2) - 1) <= max_corner_deviation.
    const double rDeviation = options_.max_corner_deviation / (1.0 / std::cos(half) - 1.0);
    // Tangent distance r tan(theta/2) <= half of each adjacent segment.
    const double rSegments = 0.5 * std::min(segLength[i - 1], segLength[i]) / std::tan(half);
    const double r = std::min(rDeviation, rSegments);
    if (!(r > kLengthEps)) {
      stop[i] = true;
      continue;
    }
    radius[i] = r;
    tangent[i] = r * std::tan(half);
    turn[i] = theta;
  }

  double pendingCap = 0.0;  // the path starts at rest
  const auto addPiece = [&](Piece piece) {
    pieces_.push_back(piece);
    boundaryCaps_.push_back(pendingCap);
    pendingCap = kInf;
  };
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double lineLength = segLength[i] - tangent[i] - tangent[i + 1];
    if (lineLength > kLengthEps) {
      Piece line;
      line.start = p[i] + tangent[i] * segDir[i];
      line.direction = segDir[i];
      line.length = lineLength;
      line.speedCap = limits_.max_speed;
      line.acceleration = limits_.max_acceleration;
      // World-axis box: the tangential acceleration a d has its largest axis component a max(|d_x|, |d_y|).
      if (limits_.max_axis_acceleration > 0.0)
        line.acceleration = std::min(line.acceleration, limits_.max_axis_acceleration /
                                                            std::max(std::abs(line.direction.x()), std::abs(line.direction.y())));
      addPiece(line);
    }
    const std::size_t v = i + 1;
    if (v + 1 >= n) break;
    if (stop[v]) {
      pendingCap = 0.0;
    } else if (radius[v] > 0.0) {
      Piece arc;
      arc.arc = true;
      arc.radius = radius[v];
      arc.turn = turn[v];
      const double side = turn[v] > 0.0 ? 1.0 : -1.0;
      const Eigen::Vector2d tangentIn = p[v] - tangent[v] * segDir[i];
      arc.centre = tangentIn + side * radius[v] * leftNormal(segDir[i]);
      const Eigen::Vector2d rel = tangentIn - arc.centre;
      arc.startAngle = std::atan2(rel.y(), rel.x());
      arc.length = radius[v] * std::abs(turn[v]);
      double tangential = limits_.max_acceleration;
      double lateral = limits_.max_lateral_acceleration;
      if (limits_.max_axis_acceleration > 0.0) {
        // Budget q for both: the acceleration is a_t T + c C with |a_t| <= q, 0 <= c <= q and T, C the
        // tangent and the unit vector to the centre, so it lies in the square spanned by (±q T, q C),
        // whose farthest corners (±q T + q C) are q sqrt(2) long at 45° to T. The arc sweeps the
        // headings [phi, phi + |turn|]; the square stays in the box while q sqrt(2) times the largest
        // axis component of a unit vector at those headings + 45° is at most the bound (the other
        // corners, q T and q C, are shorter and never worse).
        const double phiIn = std::atan2(segDir[i].y(), segDir[i].x());
        const double phiLow = turn[v] > 0.0 ? phiIn : phiIn + turn[v];
        const double q = limits_.max_axis_acceleration /
                         (std::sqrt(2.0) * largestAxisNorm(phiLow + 0.25 * kPi, std::abs(turn[v])));
        tangential = std::min(tangential, q);
        lateral = std::min(lateral, q);
      }
      arc.acceleration = tangential;
      // Centripetal v^2/r <= a_lat and yaw rate v/r <= omega_max.
      double cap = std::min(limits_.max_speed, std::sqrt(lateral * radius[v]));
      if (limits_.max_yaw_rate > 0.0) cap = std::min(cap, limits_.max_yaw_rate * radius[v]);
      arc.speedCap = cap;
      addPiece(arc);
    }
  }
}

void TimeParameterization::buildProfile() {
  const std::size_t m = pieces_.size();
  if (m == 0) return;
  // Boundary speeds: node k is the start of piece k; node m is the end (at rest).
  std::vector<double> u(m + 1, 0.0);
  for (std::size_t k = 1; k < m; ++k)
    u[k] = std::min({pieces_[k - 1].speedCap, pieces_[k].speedCap, boundaryCaps_[k]});
  u[0] = 0.0;
  u[m] = 0.0;
  for (std::size_t k = 0; k < m; ++k)
    u[k + 1] = std::min(u[k + 1], std::sqrt(u[k] * u[k] + 2.0 * pieces_[k].acceleration * pieces_[k].length));
  for (std::size_t k = m; k-- > 0;)
    u[k] = std::min(u[k], std::sqrt(u[k + 1] * u[k + 1] + 2.0 * pieces_[k].acceleration * pieces_[k].length));

  double t = 0.0;
  length_ = 0.0;
  for (std::size_t k = 0; k < m; ++k) {
    Piece& pc = pieces_[k];
    const double a = pc.acceleration;
    pc.v0 = u[k];
    pc.v1 = u[k + 1];
    const double L = pc.length;
    // Highest speed reachable when accelerating from v0 and decelerating to v1 within L.
    const double peak = std::sqrt(0.5 * (pc.v0 * pc.v0 + pc.v1 * pc.v1) + a * L);
    pc.vPeak = std::max({std::min(pc.speedCap, peak), pc.v0, pc.v1});
    pc.tAccel = (pc.vPeak - pc.v0) / a;
    pc.tDecel = (pc.vPeak - pc.v1) / a;
    pc.sAccel = (pc.vPeak * pc.vPeak - pc.v0 * pc.v0) / (2.0 * a);
    const double sDecel = (pc.vPeak * pc.vPeak - pc.v1 * pc.v1) / (2.0 * a);
    pc.sCruise = std::max(0.0, L - pc.sAccel - sDecel);
    pc.tCruise = pc.vPeak > 0.0 ? pc.sCruise / pc.vPeak : 0.0;
    pc.t0 = t;
    t += pc.duration();
    length_ += L;
  }
  duration_ = t;
}

TrajectorySample TimeParameterization::sample(double t) const {
  TrajectorySample out;
  if (pieces_.empty()) {
    out.x = single_.x();
    out.y = single_.y();
    return out;
  }
  t = std::clamp(t, 0.0, duration_);
  // The last piece starting at or before t.
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), t, [](double v, const Piece& p) { return v < p.t0; });
  const Piece& pc = *std::prev(it);
  const double a = pc.acceleration;
  const double tau = std::clamp(t - pc.t0, 0.0, pc.duration());
  double s, v, at;
  if (tau < pc.tAccel) {
    s = pc.v0 * tau + 0.5 * a * tau * tau;
    v = pc.v0 + a * tau;
    at = a;
  } else if (tau < pc.tAccel + pc.tCruise) {
    s = pc.sAccel + pc.vPeak * (tau - pc.tAccel);
    v = pc.vPeak;
    at = 0.0;
  } else {
    const double td = std::min(tau - pc.tAccel - pc.tCruise, pc.tDecel);
    s = pc.sAccel + pc.sCruise + pc.vPeak * td - 0.5 * a * td * td;
    v = pc.vPeak - a * td;
    at = pc.tDecel > 0.0 ? -a : 0.0;
  }
  s = std::clamp(s, 0.0, pc.length);
  v = std::max(0.0, v);

  Eigen::Vector2d pos, tangent;
  double curvature = 0.0;  // signed, + = left
  if (pc.arc) {
    const double side = pc.turn > 0.0 ? 1.0 : -1.0;
    const double phi = pc.startAngle + side * s / pc.radius;
    pos = pc.centre + pc.radius * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    tangent = side * Eigen::Vector2d(-std::sin(phi), std::cos(phi));
    curvature = side / pc.radius;
  } else {
    pos = pc.start + s * pc.direction;
    tangent = pc.direction;
  }
  const Eigen::Vector2d vel = v * tangent;
  const Eigen::Vector2d acc = at * tangent + v * v * curvature * leftNormal(tangent);
  out.t = t;
  out.x = pos.x();
  out.y = pos.y();
  out.yaw = std::atan2(tangent.y(), tangent.x());
  out.vx = vel.x();
  out.vy = vel.y();
  out.wz = v * curvature;
  out.ax = acc.x();
  out.ay = acc.y();
  return out;
}

Trajectory TimeParameterization::trajectory() const {
  Trajectory traj;
  const double dt = options_.sample_period;
  const auto count = static_cast<std::size_t>(std::floor(duration_ / dt));
  for (std::size_t k = 0; k <= count; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (k > 0 && t > duration_ - 1e-9) break;  // the end sample follows
    traj.append(sample(t));
  }
  if (duration_ > 0.0) traj.append(sample(duration_));
  return traj;
}

std::vector<Eigen::Vector2d> planarPoints(const ompl::geometric::PathGeometric& path) {
  namespace ob = ompl::base;
  const ob::StateSpacePtr& space = path.getSpaceInformation()->getStateSpace();
  const bool se2 = dynamic_cast<ob::SE2StateSpace*>(space.get()) != nullptr;
  const auto* rv = dynamic_cast<ob::RealVectorStateSpace*>(space.get());
  if (!se2 && !(rv && rv->getDimension() >= 2))
    throw std::invalid_argument("planarPoints: needs an SE(2) or RealVectorStateSpace path, got state space '" +
                                space->getName() + "'");
  std::vector<Eigen::Vector2d> points;
  points.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const ob::State* s = path.getState(i);
    if (se2) {
      const auto* st = s->as<ob::SE2StateSpace::StateType>();
      points.emplace_back(st->getX(), st->getY());
    } else {
      const auto* st = s->as<ob::RealVectorStateSpace::StateType>();
      points.emplace_back(st->values[0], st->values[1]);
    }
  }
  return points;
}

Trajectory timeParameterize(const ompl::geometric::PathGeometric& path, const SpeedLimits& limits,
                            const TimeParameterizationOptions& options) {
  return TimeParameterization(planarPoints(path), limits, options).trajectory();
}

}  // namespace kinonav
