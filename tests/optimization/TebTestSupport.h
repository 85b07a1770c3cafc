#pragma once
// Helpers for the optimization tests: robots, maps, feasible random inputs and checks that are
// written independently of the optimizer (its own definitions of eq. 21-23 and an exact
// polygon-vs-occupied-cell collision test).

#include "SmallGrids.h"
#include "TestSupport.h"

#include "kinonav/common/Angles.h"
#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace kinonav::test {

inline RobotModel jueyingMini() { return RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml")); }
inline RobotModel jueyingMiniDiff() { return RobotModel::fromYaml(sourcePath("robots/jueying_mini_diff.yaml")); }

/// Marks the cells whose centres lie in the axis-aligned box [x0, x1] x [y0, y1].
inline void fillBox(OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  for (int cy = 0; cy < grid.height(); ++cy)
    for (int cx = 0; cx < grid.width(); ++cx) {
      const Eigen::Vector2d c = grid.cellCenter(cx, cy);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) grid.set(cx, cy, CellState::Occupied);
    }
}

// ---- Independent limit check (eq. 21-23 as documented: segment velocity in the mean-heading frame
// at the segment's mid-time; boundary velocities at the ends; zero at both ends of a standstill) ----

struct Peaks {
  double vx = 0, vxBack = 0, vy = 0, w = 0, trans = 0, ax = 0, ay = 0, alpha = 0;
};

struct TimedVel {
  double t, vx, vy, w;
};

/// Peaks of a trajectory given at the band poses (consecutive identical poses = standing still).
inline Peaks peaksAtPoses(const Trajectory& traj) {
  const auto& s = traj.samples();
  std::vector<TimedVel> knots;
  auto body = [](const TrajectorySample& q) {
    const double c = std::cos(q.yaw), sn = std::sin(q.yaw);
    return TimedVel{q.t, c * q.vx + sn * q.vy, -sn * q.vx + c * q.vy, q.wz};
  };
  knots.push_back(body(s.front()));
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    const double dt = s[i + 1].t - s[i].t;
    const double dx = s[i + 1].x - s[i].x, dy = s[i + 1].y - s[i].y;
    const double dyaw = angleDifference(s[i + 1].yaw, s[i].yaw);
    if (std::hypot(dx, dy) < 1e-12 && std::fabs(dyaw) < 1e-12 && dt > 0.5) {  // a dwell
      knots.push_back({s[i].t, 0, 0, 0});
      knots.push_back({s[i + 1].t, 0, 0, 0});
      continue;
    }
    const double mid = s[i].yaw + 0.5 * dyaw;
    const double c = std::cos(mid), sn = std::sin(mid);
    knots.push_back({s[i].t + 0.5 * dt, (c * dx + sn * dy) / dt, (-sn * dx + c * dy) / dt, dyaw / dt});
  }
  knots.push_back(body(s.back()));
  Peaks p;
  for (const auto& k : knots) {
    p.vx = std::max(p.vx, k.vx);
    p.vxBack = std::max(p.vxBack, -k.vx);
    p.vy = std::max(p.vy, std::fabs(k.vy));
    p.w = std::max(p.w, std::fabs(k.w));
    p.trans = std::max(p.trans, std::hypot(k.vx, k.vy));
  }
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double span = knots[i + 1].t - knots[i].t;
    if (span <= 1e-12) continue;
    p.ax = std::max(p.ax, std::fabs(knots[i + 1].vx - knots[i].vx) / span);
    p.ay = std::max(p.ay, std::fabs(knots[i + 1].vy - knots[i].vy) / span);
    p.alpha = std::max(p.alpha, std::fabs(knots[i + 1].w - knots[i].w) / span);
  }
  return p;
}

/// Peaks of the velocity fields of a (dense) trajectory: body velocity from each sample's fields,
/// body acceleration as the finite difference of consecutive body velocities.
inline Peaks peaksOfFields(const Trajectory& traj) {
  Peaks p;
  const auto& s = traj.samples();
  std::vector<TimedVel> b;
  for (const auto& q : s) {
    const BodyVelocity v = toBodyFrame(q);
    b.push_back({q.t, v.vx, v.vy, v.wz});
    p.vx = std::max(p.vx, v.vx);
    p.vxBack = std::max(p.vxBack, -v.vx);
    p.vy = std::max(p.vy, std::fabs(v.vy));
    p.w = std::max(p.w, std::fabs(v.wz));
    p.trans = std::max(p.trans, std::hypot(v.vx, v.vy));
  }
  for (std::size_t i = 0; i + 1 < b.size(); ++i) {
    const double span = b[i + 1].t - b[i].t;
    if (span <= 1e-9) continue;
    p.ax = std::max(p.ax, std::fabs(b[i + 1].vx - b[i].vx) / span);
    p.ay = std::max(p.ay, std::fabs(b[i + 1].vy - b[i].vy) / span);
    p.alpha = std::max(p.alpha, std::fabs(b[i + 1].w - b[i].w) / span);
  }
  return p;
}

/// Largest relative excess over the robot's limits, and its name. For the diff-drive model the
/// lateral speed limit is 0: its excess is measured relative to max_vel_x (a lateral slip of 2% of
/// the forward speed limit counts as 2%), and the lateral acceleration - the rate of change of a
/// slip that should not exist - is not a limit of its own.
inline double worstExcess(const Peaks& p, const RobotModel& r, std::string* which = nullptr, bool diff = false) {
  const double trans = r.max_vel_trans > 0 ? r.max_vel_trans : 1e9;
  struct Item {
    const char* name;
    double peak, limit, scale;
  };
  std::vector<Item> items = {{"max_vel_x", p.vx, r.max_vel_x, r.max_vel_x},
                             {"max_vel_x_backwards", p.vxBack, r.max_vel_x_backwards, r.max_vel_x_backwards},
                             {"max_vel_y", p.vy, diff ? 0.0 : r.max_vel_y, diff ? r.max_vel_x : r.max_vel_y},
                             {"max_vel_theta", p.w, r.max_vel_theta, r.max_vel_theta},
                             {"max_vel_trans", p.trans, trans, trans},
                             {"acc_lim_x", p.ax, r.acc_lim_x, r.acc_lim_x},
                             {"acc_lim_theta", p.alpha, r.acc_lim_theta, r.acc_lim_theta}};
  if (!diff) items.push_back({"acc_lim_y", p.ay, r.acc_lim_y, r.acc_lim_y});
  double worst = 0.0;
  for (const auto& it : items) {
    const double excess = std::max(0.0, it.peak - it.limit);
    const double rel = excess / it.scale;
    if (rel > worst) {
      worst = rel;
      if (which) *which = it.name;
    }
  }
  return worst;
}

// ---- Exact footprint test: separating axes between the convex footprint and each occupied square ----

inline bool convexOverlapsSquare(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& c, double half) {
  std::vector<Eigen::Vector2d> axes = {{1, 0}, {0, 1}};
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d e = poly[(i + 1) % poly.size()] - poly[i];
    axes.emplace_back(-e.y(), e.x());
  }
  for (const auto& a : axes) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& v : poly) lo = std::min(lo, v.dot(a)), hi = std::max(hi, v.dot(a));
    const double r = half * (std::fabs(a.x()) + std::fabs(a.y()));
    if (hi < c.dot(a) - r || lo > c.dot(a) + r) return false;
  }
  return true;
}

/// Number of samples of \p dense whose footprint overlaps an occupied cell (or leaves the map).
inline int collidingSamples(const Trajectory& dense, const RobotModel& robot, const OccupancyGrid& grid) {
  int hits = 0;
  const double res = grid.resolution();
  for (const auto& s : dense.samples()) {
    const auto poly = robot.footprintAt(s.x, s.y, s.yaw);
    Eigen::Vector2d lo = poly[0], hi = poly[0];
    for (const auto& v : poly) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    int cx0, cy0, cx1, cy1;
    grid.worldToCell(lo.x(), lo.y(), cx0, cy0);
    grid.worldToCell(hi.x(), hi.y(), cx1, cy1);
    bool hit = false;
    for (int cy = cy0; cy <= cy1 && !hit; ++cy)
      for (int cx = cx0; cx <= cx1 && !hit; ++cx)
        if (grid.at(cx, cy) != CellState::Free)
          hit = convexOverlapsSquare(poly, Eigen::Vector2d(grid.originX() + (cx + 0.5) * res, grid.originY() + (cy + 0.5) * res),
                                     0.5 * res);
    hits += hit ? 1 : 0;
  }
  return hits;
}

/// Samples every dt of a trajectory given at band poses: positions and yaw linear between samples.
inline Trajectory densePoses(const Trajectory& traj, double dt) { return traj.resampled(dt); }

// ---- Feasible random inputs ----

/// A straight or curved timed path from points with headings, at rest at both ends: trapezoidal
/// speed along the arc length, then slowed uniformly until every limit (measured by peaksAtPoses)
/// has 10% to spare.
inline Trajectory timeFeasibly(const std::vector<Eigen::Vector3d>& poses, const RobotModel& robot) {
  std::vector<double> arc(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i)
    arc[i] = arc[i - 1] + std::max(std::hypot(poses[i].x() - poses[i - 1].x(), poses[i].y() - poses[i - 1].y()),
                                   0.3 * std::fabs(poses[i].z() - poses[i - 1].z()));
  const double L = arc.back();
  // Unit trapezoid: accelerate at 1 to speed 1 (or a triangle when short).
  auto timeAt = [&](double s) {
    const double ramp = 0.5;  // distance to reach speed 1 at acceleration 1
    if (L <= 2 * ramp) {
      const double h = L / 2;
      return s <= h ? std::sqrt(2 * s) : 2 * std::sqrt(2 * h) - std::sqrt(2 * (L - s));
    }
    if (s <= ramp) return std::sqrt(2 * s);
    if (s <= L - ramp) return 1.0 + (s - ramp);
    return 2.0 + (L - 2 * ramp) - std::sqrt(2 * (L - s));
  };
  Trajectory traj;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    TrajectorySample s;
    s.t = timeAt(arc[i]);
    s.x = poses[i].x(), s.y = poses[i].y(), s.yaw = normalizeAngle(poses[i].z());
    traj.append(s);
  }
  const Peaks p = peaksAtPoses(traj);
  double scale = 1.0;
  const double trans = robot.max_vel_trans > 0 ? robot.max_vel_trans : 1e9;
  for (const auto& [v, lim] : std::vector<std::pair<double, double>>{
           {p.vx, robot.max_vel_x}, {p.vxBack, robot.max_vel_x_backwards}, {p.vy, robot.max_vel_y},
           {p.w, robot.max_vel_theta}, {p.trans, trans}})
    if (v > 0 && lim > 0) scale = std::max(scale, v / (0.9 * lim));
  for (const auto& [a, lim] : std::vector<std::pair<double, double>>{
           {p.ax, robot.acc_lim_x}, {p.ay, robot.acc_lim_y}, {p.alpha, robot.acc_lim_theta}})
    if (a > 0 && lim > 0) scale = std::max(scale, std::sqrt(a / (0.9 * lim)));
  for (auto& s : traj.samples()) s.t *= scale;
  return traj;
}

}  // namespace kinonav::test

namespace kinonav::test {

/// A random smooth path: heading integrates a piecewise-linear random curvature (|kappa| <= 0.6/m).
/// Body yaw per \p mode: 0 facing the motion, 1 a constant heading (side-stepping / diagonal),
/// 2 facing the motion with a constant offset.
inline std::vector<Eigen::Vector3d> randomSmoothPath(std::mt19937& rng, double x0, double y0, double length, int mode) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double psi0 = 2 * M_PI * unit(rng) - M_PI;
  const int knots = static_cast<int>(std::ceil(length)) + 1;
  std::vector<double> kappa(knots + 1);
  for (auto& k : kappa) k = 1.2 * unit(rng) - 0.6;
  const double offset = mode == 1 ? 2 * M_PI * unit(rng) - M_PI : (mode == 2 ? unit(rng) - 0.5 : 0.0);
  const double step = 0.05;
  const int n = static_cast<int>(std::ceil(length / step));
  std::vector<Eigen::Vector3d> poses;
  double x = x0, y = y0, psi = psi0;
  for (int i = 0; i <= n; ++i) {
    const double s = i * step;
    const double yaw = mode == 1 ? psi0 + offset : psi + offset;
    poses.emplace_back(x, y, yaw);
    const int k = std::min(static_cast<int>(s), knots - 1);
    const double u = s - k;
    psi += step * (kappa[k] + u * (kappa[k + 1] - kappa[k]));
    x += step * std::cos(psi);
    y += step * std::sin(psi);
  }
  // Unwrap the yaw sequence.
  for (std::size_t i = 1; i < poses.size(); ++i) poses[i].z() = poses[i - 1].z() + angleDifference(poses[i].z(), poses[i - 1].z());
  return poses;
}

/// A copy of \p robot whose footprint is grown by \p margin on every side (rectangles / convex polygons
/// about the origin).
inline RobotModel grownRobot(RobotModel robot, double margin) {
  for (auto& v : robot.footprint) {
    v.x() += v.x() > 0 ? margin : -margin;
    v.y() += v.y() > 0 ? margin : -margin;
  }
  return robot;
}

}  // namespace kinonav::test
