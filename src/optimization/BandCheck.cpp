#include "kinonav/optimization/BandCheck.h"


#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace kinonav {

std::vector<LimitCheck> checkLimits(const BandProfile& profile, const RobotModel& robot, TebModel model) {
  LimitCheck vxF{"max_vel_x", robot.max_vel_x, 0.0}, vxB{"max_vel_x_backwards", robot.max_vel_x_backwards, 0.0};
  LimitCheck vy{"max_vel_y", robot.max_vel_y, 0.0}, w{"max_vel_theta", robot.max_vel_theta, 0.0};
  LimitCheck trans{"max_vel_trans", robot.max_vel_trans > 0.0 ? robot.max_vel_trans : robot.maxSpeed(), 0.0};
  LimitCheck ax{"acc_lim_x", robot.acc_lim_x, 0.0}, ay{"acc_lim_y", robot.acc_lim_y, 0.0};
  LimitCheck alpha{"acc_lim_theta", robot.acc_lim_theta, 0.0};
  const auto& knots = profile.knots();
  for (const auto& k : knots) {
    vxF.peak = std::max(vxF.peak, k.v.vx);
    vxB.peak = std::max(vxB.peak, -k.v.vx);
    vy.peak = std::max(vy.peak, std::fabs(k.v.vy));
    w.peak = std::max(w.peak, std::fabs(k.v.wz));
    trans.peak = std::max(trans.peak, std::hypot(k.v.vx, k.v.vy));
  }
  for (std::size_t i = 0; i + 1 < knots.size(); ++i) {
    const double span = knots[i + 1].t - knots[i].t;
    if (!(span > 0.0)) {
      // Coincident knots with different velocities: an instantaneous jump (e.g. moving into a dwell
      // at the very start). Report it as unbounded rather than skip it.
      const bool jump = knots[i + 1].v.vx != knots[i].v.vx || knots[i + 1].v.vy != knots[i].v.vy ||
                        knots[i + 1].v.wz != knots[i].v.wz;
      if (jump) ax.peak = ay.peak = alpha.peak = std::numeric_limits<double>::infinity();
      continue;
    }
    ax.peak = std::max(ax.peak, std::fabs(knots[i + 1].v.vx - knots[i].v.vx) / span);
    ay.peak = std::max(ay.peak, std::fabs(knots[i + 1].v.vy - knots[i].v.vy) / span);
    alpha.peak = std::max(alpha.peak, std::fabs(knots[i + 1].v.wz - knots[i].v.wz) / span);
  }
  std::vector<LimitCheck> out{vxF, vxB, vy, w, trans, ax, ay, alpha};
  if (model == TebModel::Diff) out.push_back({"diff_lateral", 0.0, vy.peak});
  return out;
}

ClearanceCheck checkClearance(const TimedElasticBand& band, const FootprintChecker& checker, const ObstacleGrid& grid,
                              const std::vector<FootprintCircle>& circles, double cap) {
  ClearanceCheck result;
  result.checked = true;
  result.cap = cap;
  result.min_clearance = cap;
  if (band.empty()) return result;
  const double res = grid.resolution();
  const double step = 0.5 * res;
  const double reach = checker.circumscribedRadius();
  const std::vector<double> times = band.times();

  // Dense poses: every `step` of translation or of the footprint's outermost point's sweep.
  struct Sample {
    double x, y, yaw, t, bound;
  };
  std::vector<Sample> samples;
  const double cells = std::sqrt(2.0) * res;
  auto add = [&](double x, double y, double yaw, double t) {
    // Lower bound of the clearance: a point's cell centre is within res/sqrt2 of it, the nearest
    // obstacle square within res/sqrt2 of its centre; the footprint lies within `reach` of the
    // origin, and within the union of the covering circles.
    double bound = grid.field().distance(x, y) - cells - reach;
    if (!circles.empty()) {
      const double c = std::cos(yaw), s = std::sin(yaw);
      double cover = std::numeric_limits<double>::infinity();
      for (const FootprintCircle& circle : circles) {
        const double cx = x + c * circle.centre.x() - s * circle.centre.y();
        const double cy = y + s * circle.centre.x() + c * circle.centre.y();
        cover = std::min(cover, grid.field().distance(cx, cy) - cells - circle.radius);
      }
      bound = std::max(bound, cover);
    }
    samples.push_back({x, y, yaw, t, bound});
  };
  add(band.pose(0)[0], band.pose(0)[1], band.pose(0)[2], times[0]);
  for (std::size_t i = 0; i < band.segmentCount(); ++i) {
    const auto& a = band.pose(i);
    const auto& b = band.pose(i + 1);
    const double sweep = std::max(std::hypot(b[0] - a[0], b[1] - a[1]), std::fabs(b[2] - a[2]) * reach);
    const int n = std::max(1, static_cast<int>(std::ceil(sweep / step)));
    for (int k = 1; k <= n; ++k) {
      const double u = double(k) / n;
      add(a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2]), times[i] + u * band.dt(i));
    }
  }
  result.samples = static_cast<int>(samples.size());

  // Exact distances, most threatened samples first, until no remaining sample can do better.
  std::vector<std::size_t> order(samples.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return samples[p].bound < samples[q].bound; });
  for (std::size_t idx : order) {
    const Sample& s = samples[idx];
    if (s.bound > 0.0 && s.bound >= result.min_clearance) break;
    if (result.min_clearance <= 0.0) {  // only counting overlaps now: the cheaper query
      if (checker.inCollision(s.x, s.y, s.yaw)) ++result.colliding_samples;
      continue;
    }
    const double nearest = checker.clearance(s.x, s.y, s.yaw, result.min_clearance);
    if (nearest <= 0.0) ++result.colliding_samples;
    if (nearest < result.min_clearance) {
      result.min_clearance = std::max(nearest, 0.0);
      result.at_time = s.t;
    }
  }
  return result;
}

}  // namespace kinonav
