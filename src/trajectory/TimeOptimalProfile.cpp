#include "kinonav/trajectory/TimeOptimalProfile.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {
constexpr double kEps = 1e-9;
}

TimeOptimalProfile::TimeOptimalProfile(double D, double v0, double vPos, double vNeg, double A) : accel_(A) {
  if (!(A > 0.0)) {
    ok_ = std::fabs(D) < kEps && std::fabs(v0) < kEps;
    return;
  }
  const double stop = v0 * std::fabs(v0) / (2.0 * A);
  sigma_ = D - stop >= 0.0 ? 1.0 : -1.0;
  w0_ = sigma_ * v0;
  const double du = sigma_ * D;  // > w0 |w0| / (2 A)
  const double limit = sigma_ > 0.0 ? vPos : vNeg;
  if (!(limit > 0.0) && du - w0_ * std::fabs(w0_) / (2.0 * A) > kEps) {
    ok_ = false;  // it would have to move a way it cannot
    return;
  }
  wp_ = std::max(0.0, limit);
  if (w0_ <= wp_ && (wp_ * wp_ - w0_ * w0_) / (2.0 * A) + wp_ * wp_ / (2.0 * A) > du)
    wp_ = std::sqrt(std::max(0.0, (2.0 * A * du + w0_ * w0_) / 2.0));  // triangular
  a1_ = wp_ >= w0_ ? A : -A;
  t1_ = std::fabs(wp_ - w0_) / A;
  d1_ = 0.5 * (wp_ + w0_) * t1_;
  t3_ = wp_ / A;
  d2_ = std::max(0.0, du - d1_ - 0.5 * wp_ * t3_);
  t2_ = wp_ > kEps ? d2_ / wp_ : 0.0;
}

void TimeOptimalProfile::at(double t, double& x, double& v, double& a) const {
  double u, w, acc;
  if (t < t1_) {
    w = w0_ + a1_ * t;
    u = w0_ * t + 0.5 * a1_ * t * t;
    acc = a1_;
  } else if (t < t1_ + t2_) {
    w = wp_;
    u = d1_ + wp_ * (t - t1_);
    acc = 0.0;
  } else {
    const double tau = std::clamp(t - t1_ - t2_, 0.0, t3_);
    w = std::max(0.0, wp_ - accel_ * tau);
    u = d1_ + d2_ + wp_ * tau - 0.5 * accel_ * tau * tau;
    acc = tau < t3_ ? -accel_ : 0.0;
  }
  x = sigma_ * u;
  v = sigma_ * w;
  a = sigma_ * acc;
}

}  // namespace kinonav
