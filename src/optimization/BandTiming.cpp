#include "kinonav/optimization/BandTiming.h"

#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace kinonav {

namespace {

// A limit of zero means the axis is not timed: the diff-drive model has no lateral limits to time,
// its kinematics keep the lateral motion at zero (a tiny floor would stall the band on the
// discretisation's residual sideways slip).
constexpr double kNegligible = 1e-9;
constexpr double kRotationScale = TimedElasticBand::kRotationScale;  // [m] per rad of path parameter

using Vec3 = std::array<double, 3>;

// Body-frame displacement (dx, dy, dtheta) in the segment's mean-heading frame, as the residuals see it.
Vec3 bodyDisplacement(const TimedElasticBand::Pose& a, const TimedElasticBand::Pose& b) {
  const residuals::SegmentDisplacement<double> d = residuals::segmentDisplacement(a.data(), b.data());
  return {d.dx, d.dy, d.dtheta};
}

// Largest rate sigma = 1/dT of a segment with displacement d the velocity limits allow.
double maxRate(const Vec3& d, const BandLimits& l, double dtMin) {
  double rate = 1.0 / dtMin;
  auto cap = [&](double limit, double amount) {
    if (limit > 0.0 && amount > kNegligible) rate = std::min(rate, limit / amount);
  };
  cap(l.max_vel_x, d[0]);
  cap(l.max_vel_x_backwards, -d[0]);
  cap(l.max_vel_y, std::fabs(d[1]));
  cap(l.max_vel_theta, std::fabs(d[2]));
  const double planar = std::hypot(d[0], d[1]);
  if (l.max_vel_trans > 0.0 && planar > kNegligible) rate = std::min(rate, l.max_vel_trans / planar);
  return rate;
}

// Constraint a x + b u <= c on (x = sdot^2, u = sddot).
struct HalfPlane {
  double a, b, c;
};

// Range of x over the polygon {(x, u) : all half-planes}; empty -> {+inf, -inf}.
std::pair<double, double> xRange(const std::vector<HalfPlane>& h) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t p = 0; p < h.size(); ++p)
    for (std::size_t q = p + 1; q < h.size(); ++q) {
      const double det = h[p].a * h[q].b - h[q].a * h[p].b;
      if (std::fabs(det) < 1e-14) continue;
      const double x = (h[p].c * h[q].b - h[q].c * h[p].b) / det;
      if (x >= lo && x <= hi) continue;  // feasible or not, it cannot widen the range
      const double u = (h[p].a * h[q].c - h[q].a * h[p].c) / det;
      bool ok = true;
      for (const auto& k : h)
        if (k.a * x + k.b * u > k.c + 1e-9 * (1.0 + std::fabs(k.c))) {
          ok = false;
          break;
        }
      if (ok) lo = std::min(lo, x), hi = std::max(hi, x);
    }
  return {lo, hi};
}

}  // namespace

double velocityLimitedInterval(const TimedElasticBand::Pose& a, const TimedElasticBand::Pose& b, const BandLimits& limits,
                               double dtMin) {
  return 1.0 / maxRate(bodyDisplacement(a, b), limits, dtMin);
}

// Time-optimal parameterisation of the fixed pose path (TOPP by reachability, as TOPP-RA): path
// parameter s (|(dx, dy, kRotationScale dtheta)| per segment), x = sdot^2 at every pose, constant
// sddot = u within a segment. The body velocity is c sdot with c = d(body displacement)/ds of the
// segment; its rate of change c u + c' x, with c' the change of c at the pose, is what eq. 23 bounds.
std::vector<double> fastestIntervals(const std::vector<TimedElasticBand::Pose>& poses, const BandLimits& limits,
                                     const std::optional<BodyVelocity>& start, const std::optional<BodyVelocity>& goal,
                                     double dtMin, const std::vector<double>& fixedIntervals) {
  const std::size_t n = poses.size() < 2 ? 0 : poses.size() - 1;
  std::vector<double> dt(n, dtMin);
  auto fixedAt = [&](std::size_t i) { return i < fixedIntervals.size() && fixedIntervals[i] > 0.0; };
  const Vec3 acc{limits.acc_lim_x, limits.acc_lim_y, limits.acc_lim_theta};

  // Runs of moving segments between stops (dwells) and the band's ends.
  std::size_t first = 0;
  while (first < n) {
    if (fixedAt(first)) {
      dt[first] = fixedIntervals[first];
      ++first;
      continue;
    }
    std::size_t last = first;  // one past the run's final segment
    while (last < n && !fixedAt(last)) ++last;
    const bool fromStop = first > 0, toStop = last < n;

    // Segments of the run: length ds and direction c (zero-length ones take no time worth timing).
    const std::size_t m = last - first;
    std::vector<double> ds(m);
    std::vector<Vec3> c(m);
    for (std::size_t j = 0; j < m; ++j) {
      const Vec3 d = bodyDisplacement(poses[first + j], poses[first + j + 1]);
      ds[j] = std::sqrt(d[0] * d[0] + d[1] * d[1] + kRotationScale * kRotationScale * d[2] * d[2]);
      for (int k = 0; k < 3; ++k) c[j][k] = ds[j] > kNegligible ? d[k] / ds[j] : 0.0;
    }
    // Speed caps at every pose of the run (both adjacent segments must respect them).
    std::vector<double> xMax(m + 1, std::numeric_limits<double>::infinity());
    for (std::size_t j = 0; j < m; ++j) {
      if (ds[j] <= kNegligible) continue;
      const double rate = maxRate(c[j], limits, dtMin / std::max(ds[j], kNegligible));  // sdot cap
      xMax[j] = std::min(xMax[j], rate * rate);
      xMax[j + 1] = std::min(xMax[j + 1], rate * rate);
    }
    // Boundary speeds along the path (the start / goal velocity projected on the direction).
    auto projected = [&](const BodyVelocity& v, const Vec3& dir) {
      const double speed = v.vx * dir[0] + v.vy * dir[1] + v.wz * dir[2];
      const double norm2 = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
      return norm2 > 0.0 ? std::max(0.0, speed / norm2) : 0.0;
    };
    double xStart = -1.0, xGoal = -1.0;  // -1: free
    if (fromStop) xStart = 0.0;
    else if (start) xStart = std::pow(projected(*start, c.front()), 2);
    if (toStop) xGoal = 0.0;
    else if (goal) xGoal = std::pow(projected(*goal, c.back()), 2);

    // Acceleration half-planes of segment j at its first pose: |c_k u + c'_k x| <= A_k.
    auto accelerationPlanes = [&](std::size_t j, std::vector<HalfPlane>& h) {
      Vec3 dc{0.0, 0.0, 0.0};
      if (j > 0 && ds[j] > kNegligible && ds[j - 1] > kNegligible)
        for (int k = 0; k < 3; ++k) dc[k] = (c[j][k] - c[j - 1][k]) / (0.5 * (ds[j] + ds[j - 1]));
      for (int k = 0; k < 3; ++k) {
        if (!(acc[k] > 0.0)) continue;
        h.push_back({dc[k], c[j][k], acc[k]});
        h.push_back({-dc[k], -c[j][k], acc[k]});
      }
    };
    // Backward: the speeds^2 from which the rest of the run can still be followed.
    std::vector<std::pair<double, double>> K(m + 1);
    K[m] = xGoal >= 0.0 ? std::make_pair(std::min(xGoal, xMax[m]), std::min(xGoal, xMax[m])) : std::make_pair(0.0, xMax[m]);
    std::vector<HalfPlane> h;  // one segment's polygon, its storage reused along the run
    h.reserve(10);
    for (std::size_t j = m; j-- > 0;) {
      if (ds[j] <= kNegligible) {
        K[j] = {std::max(K[j + 1].first, 0.0), std::min(K[j + 1].second, xMax[j])};
        continue;
      }
      h.clear();
      accelerationPlanes(j, h);
      h.push_back({-1.0, 0.0, 0.0});                                      // x >= 0
      h.push_back({1.0, 0.0, std::min(xMax[j], 1e12)});                   // x <= cap
      h.push_back({1.0, 2.0 * ds[j], std::min(K[j + 1].second, 1e12)});   // next x <= K.hi
      h.push_back({-1.0, -2.0 * ds[j], -K[j + 1].first});                 // next x >= K.lo
      K[j] = xRange(h);
      if (!(K[j].first <= K[j].second)) K[j] = {0.0, 0.0};  // nothing follows: stop (best effort)
    }
    // Forward: as fast as the controllable sets allow.
    std::vector<double> x(m + 1, 0.0);
    x[0] = xStart >= 0.0 ? std::clamp(xStart, K[0].first, K[0].second) : K[0].second;
    for (std::size_t j = 0; j < m; ++j) {
      double ulo = -std::numeric_limits<double>::infinity(), uhi = -ulo;
      if (ds[j] > kNegligible) {
        Vec3 dc{0.0, 0.0, 0.0};
        if (j > 0 && ds[j - 1] > kNegligible)
          for (int k = 0; k < 3; ++k) dc[k] = (c[j][k] - c[j - 1][k]) / (0.5 * (ds[j] + ds[j - 1]));
        for (int k = 0; k < 3; ++k) {
          if (std::fabs(c[j][k]) < 1e-12 || !(acc[k] > 0.0)) continue;
          double a = (-acc[k] - dc[k] * x[j]) / c[j][k], b = (acc[k] - dc[k] * x[j]) / c[j][k];
          if (a > b) std::swap(a, b);
          ulo = std::max(ulo, a), uhi = std::min(uhi, b);
        }
        const double reachLo = x[j] + 2.0 * ds[j] * ulo, reachHi = x[j] + 2.0 * ds[j] * uhi;
        double next = std::min(reachHi, K[j + 1].second);
        if (next < std::max(reachLo, K[j + 1].first)) next = std::max(K[j + 1].first, std::min(reachHi, K[j + 1].second));
        x[j + 1] = std::max(next, 0.0);
      } else {
        x[j + 1] = std::clamp(x[j], K[j + 1].first, K[j + 1].second);
      }
    }
    // Segment times. Constant sddot within a segment would make a slow segment entered from rest
    // take twice as long as it must (accelerating over the whole segment); where the speed cap
    // binds, accelerate at the segment's sddot bound, cruise at the cap, brake into the next speed.
    for (std::size_t j = 0; j < m; ++j) {
      const double v0 = std::sqrt(x[j]), v1 = std::sqrt(x[j + 1]);
      double t;
      if (ds[j] <= kNegligible) {
        t = dtMin;
      } else {
        double ua = std::numeric_limits<double>::infinity();  // sddot bound (straight-line part)
        for (int k = 0; k < 3; ++k)
          if (acc[k] > 0.0 && std::fabs(c[j][k]) > 1e-12) ua = std::min(ua, acc[k] / std::fabs(c[j][k]));
        const double cap = std::sqrt(std::min(xMax[j], xMax[j + 1]));
        const double dA = (cap * cap - v0 * v0) / (2.0 * ua), dD = (cap * cap - v1 * v1) / (2.0 * ua);
        if (std::isfinite(ua) && std::isfinite(cap) && dA >= 0.0 && dD >= 0.0 && dA + dD <= ds[j]) {
          t = (cap - v0) / ua + (cap - v1) / ua + (ds[j] - dA - dD) / cap;
        } else if (v0 + v1 > 1e-9) {
          t = 2.0 * ds[j] / (v0 + v1);
        } else {
          t = 2.0 * std::sqrt(ds[j] / (std::isfinite(ua) ? ua : 1e6));  // rest to rest
        }
      }
      dt[first + j] = std::max(t, dtMin);
    }
    first = last;
  }
  return dt;
}

}  // namespace kinonav

namespace kinonav {

int slowDownToLimits(TimedElasticBand& band, const BandLimits& limits, const BodyVelocity& start, const BodyVelocity& goal,
                     bool goalFree) {
  const std::size_t n = band.segmentCount();
  std::vector<Vec3> d(n);
  std::vector<double> rate(n), original(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = bodyDisplacement(band.pose(i), band.pose(i + 1));
    rate[i] = original[i] = 1.0 / band.dt(i);
  }
  const Vec3 acc{limits.acc_lim_x, limits.acc_lim_y, limits.acc_lim_theta};
  constexpr double kShrink = 1.0 - 1e-9;  // land strictly inside
  // Velocity scale factor <= 1 that brings segment i within the velocity limits.
  auto velocityFactor = [&](std::size_t i) {
    double k = 1.0;
    const double vx = d[i][0] * rate[i], vy = d[i][1] * rate[i], w = d[i][2] * rate[i];
    if (vx > limits.max_vel_x && limits.max_vel_x > 0.0) k = std::min(k, limits.max_vel_x / vx);
    if (-vx > limits.max_vel_x_backwards && limits.max_vel_x_backwards > 0.0) k = std::min(k, limits.max_vel_x_backwards / -vx);
    if (std::fabs(vy) > limits.max_vel_y && limits.max_vel_y > 0.0) k = std::min(k, limits.max_vel_y / std::fabs(vy));
    if (std::fabs(w) > limits.max_vel_theta && limits.max_vel_theta > 0.0) k = std::min(k, limits.max_vel_theta / std::fabs(w));
    const double planar = std::hypot(vx, vy);
    if (limits.max_vel_trans > 0.0 && planar > limits.max_vel_trans) k = std::min(k, limits.max_vel_trans / planar);
    return k;
  };
  // Acceleration between a boundary velocity v and segment i (half an interval apart) is within the
  // limits at rate s.
  auto boundaryOk = [&](std::size_t i, const Vec3& v, double s) {
    for (int k = 0; k < 3; ++k)
      if (acc[k] > 0.0 && std::fabs(d[i][k] * s - v[k]) > acc[k] * 0.5 / s) return false;
    return true;
  };
  const Vec3 startV{start.vx, start.vy, start.wz}, goalV{goal.vx, goal.vy, goal.wz}, rest{0.0, 0.0, 0.0};

  for (int sweep = 0; sweep < 1000; ++sweep) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (band.isDwell(i)) continue;
      const double k = velocityFactor(i);
      if (k < 1.0) rate[i] *= k * kShrink, changed = true;
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
      if (band.isDwell(i) || band.isDwell(i + 1)) continue;
      // Scaling both rates by k scales the velocity jump by k and the span by 1/k.
      double worst = 1.0;
      for (int k = 0; k < 3; ++k) {
        if (!(acc[k] > 0.0)) continue;
        const double jump = std::fabs(d[i + 1][k] * rate[i + 1] - d[i][k] * rate[i]);
        const double allowed = acc[k] * 0.5 * (1.0 / rate[i] + 1.0 / rate[i + 1]);
        if (jump > allowed) worst = std::min(worst, allowed / jump);
      }
      if (worst < 1.0) {
        const double k = std::sqrt(worst) * kShrink;
        rate[i] *= k, rate[i + 1] *= k;
        changed = true;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (band.isDwell(i)) continue;
      const bool first = i == 0 || band.isDwell(i - 1), last = i + 1 == n || band.isDwell(i + 1);
      for (int side = 0; side < 2; ++side) {
        if (side == 0 && !first) continue;
        if (side == 1 && (!last || (goalFree && i + 1 == n))) continue;
        const Vec3& v = side == 0 ? (i == 0 ? startV : rest) : (i + 1 == n ? goalV : rest);
        if (boundaryOk(i, v, rate[i])) continue;
        // Small rates always pass (the half interval grows without bound): bisect for the largest.
        double lo = rate[i], hi = rate[i];
        for (int q = 0; q < 200 && !boundaryOk(i, v, lo); ++q) hi = lo, lo *= 0.8;
        for (int q = 0; q < 40; ++q) {
          const double mid = 0.5 * (lo + hi);
          (boundaryOk(i, v, mid) ? lo : hi) = mid;
        }
        rate[i] = lo;
        changed = true;
      }
    }
    if (!changed) break;
  }
  int stretched = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!band.isDwell(i) && rate[i] < original[i]) {
      band.dt(i) = 1.0 / rate[i];
      ++stretched;
    }
  return stretched;
}

BodyVelocity absorbStartMismatch(const BodyVelocity& measured, const TimedElasticBand& band, const BandLimits& limits,
                                 double tolerance) {
  if (!(tolerance > 0.0) || band.segmentCount() == 0 || band.isDwell(0) || !(band.dt(0) > 0.0)) return measured;
  const Vec3 d = bodyDisplacement(band.pose(0), band.pose(1));
  const Vec3 acc{limits.acc_lim_x, limits.acc_lim_y, limits.acc_lim_theta};
  Vec3 v{measured.vx, measured.vy, measured.wz};
  for (int k = 0; k < 3; ++k) {
    if (!(acc[k] > 0.0)) continue;
    const double slack = std::sqrt(2.0 * acc[k] * tolerance);  // dv^2 / (2 a) <= tolerance
    v[k] += std::clamp(d[k] / band.dt(0) - v[k], -slack, slack);
  }
  return {v[0], v[1], v[2]};
}

}  // namespace kinonav
