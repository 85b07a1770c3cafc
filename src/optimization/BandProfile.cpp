#include "kinonav/optimization/BandProfile.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

BandProfile::BandProfile(const TimedElasticBand& band, const BodyVelocity& start, const BodyVelocity& goal, double t0,
                         bool goalFree)
    : band_(&band), t0_(t0), times_(band.times()) {
  knots_.push_back({0.0, start});
  for (std::size_t i = 0; i < band.segmentCount(); ++i) {
    if (band.isDwell(i)) {
      knots_.push_back({times_[i], BodyVelocity{}});
      knots_.push_back({times_[i + 1], BodyVelocity{}});
      continue;
    }
    const auto v = residuals::segmentVelocity(band.pose(i).data(), band.pose(i + 1).data(), band.dt(i));
    knots_.push_back({times_[i] + 0.5 * band.dt(i), BodyVelocity{v.vx, v.vy, v.omega}});
  }
  const bool holdLast = goalFree && band.segmentCount() > 0 && !band.isDwell(band.segmentCount() - 1);
  knots_.push_back({times_.empty() ? 0.0 : times_.back(), holdLast ? knots_.back().v : goal});
}

BodyVelocity BandProfile::bodyVelocity(double t, BodyVelocity* slope) const {
  const double rel = std::clamp(t - t0_, 0.0, times_.empty() ? 0.0 : times_.back());
  // Knot interval [k, k+1] containing rel (the last one of positive length at the very end).
  const auto after = std::upper_bound(knots_.begin(), knots_.end(), rel,
                                      [](double value, const Knot& knot) { return value < knot.t; });
  std::size_t k = after == knots_.begin() ? 0 : static_cast<std::size_t>(after - knots_.begin()) - 1;
  k = std::min(k, knots_.size() - 2);
  while (k > 0 && knots_[k + 1].t - knots_[k].t <= 0.0) --k;
  const Knot& a = knots_[k];
  const Knot& b = knots_[std::min(k + 1, knots_.size() - 1)];
  const double span = b.t - a.t;
  const double w = span > 0.0 ? std::clamp((rel - a.t) / span, 0.0, 1.0) : 1.0;
  if (slope) {
    *slope = span > 0.0 ? BodyVelocity{(b.v.vx - a.v.vx) / span, (b.v.vy - a.v.vy) / span, (b.v.wz - a.v.wz) / span}
                        : BodyVelocity{};
  }
  return {a.v.vx + w * (b.v.vx - a.v.vx), a.v.vy + w * (b.v.vy - a.v.vy), a.v.wz + w * (b.v.wz - a.v.wz)};
}

TrajectorySample BandProfile::at(double t) const {
  TrajectorySample s;
  if (band_->empty()) return s;
  const double rel = std::clamp(t - t0_, 0.0, times_.back());
  s.t = t0_ + rel;
  // Pose: linear within the segment containing rel.
  const auto after = std::upper_bound(times_.begin(), times_.end(), rel);
  std::size_t i = after == times_.begin() ? 0 : static_cast<std::size_t>(after - times_.begin()) - 1;
  if (band_->segmentCount() > 0) i = std::min(i, band_->segmentCount() - 1);
  const auto& p0 = band_->pose(i);
  double yawRate = 0.0;  // of the pose interpolation (the knots' wz is its smoothed version)
  if (band_->segmentCount() == 0) {
    s.x = p0[0], s.y = p0[1], s.yaw = normalizeAngle(p0[2]);
  } else {
    const auto& p1 = band_->pose(i + 1);
    const double w = band_->dt(i) > 0.0 ? std::clamp((rel - times_[i]) / band_->dt(i), 0.0, 1.0) : 1.0;
    s.x = p0[0] + w * (p1[0] - p0[0]);
    s.y = p0[1] + w * (p1[1] - p0[1]);
    s.yaw = p0[2] + w * (p1[2] - p0[2]);
    yawRate = band_->dt(i) > 0.0 ? (p1[2] - p0[2]) / band_->dt(i) : 0.0;
  }
  BodyVelocity slope;
  const BodyVelocity v = bodyVelocity(s.t, &slope);
  const PlaneRotation frame(s.yaw);
  const Eigen::Vector2d velocity = frame.toWorld(v.vx, v.vy);
  s.vx = velocity.x();
  s.vy = velocity.y();
  s.wz = v.wz;
  // d/dt (R v_body) = R (dv_body/dt + omega x v_body), omega the rate R turns at.
  const Eigen::Vector2d acceleration = frame.toWorld(slope.vx - yawRate * v.vy, slope.vy + yawRate * v.vx);
  s.ax = acceleration.x();
  s.ay = acceleration.y();
  s.yaw = normalizeAngle(s.yaw);
  return s;
}

Trajectory BandProfile::atPoses() const {
  Trajectory out;
  for (double rel : times_) out.append(at(t0_ + rel));
  return out;
}

Trajectory BandProfile::resampled(double dt) const {
  Trajectory out;
  if (band_->empty()) return out;
  const double total = times_.back();
  const long steps = dt > 0.0 ? static_cast<long>(std::floor(total / dt + 1e-9)) : 0;
  for (long k = 0; k <= steps; ++k) out.append(at(t0_ + k * dt));
  if (out.back().t < t0_ + total - 1e-9) out.append(at(t0_ + total));
  return out;
}

}  // namespace kinonav
