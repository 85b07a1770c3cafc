#include "kinonav/trajectory/TrapezoidalProfile.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

TrapezoidalProfile::TrapezoidalProfile(double length, double speed, double accel)
    : length_(length), speed_(speed), accel_(accel) {
  if (!(length > 0.0)) return;
  if (length >= speed * speed / accel) {  // reaches the speed: accelerate, cruise, decelerate
    ta_ = speed / accel;
    tc_ = (length - speed * speed / accel) / speed;
    peak_ = speed;
  } else {  // triangular
    ta_ = std::sqrt(length / accel);
    peak_ = accel * ta_;
  }
}

void TrapezoidalProfile::at(double t, double& s, double& sd, double& sdd) const {
  t = std::clamp(t, 0.0, total());
  if (t < ta_) {
    s = 0.5 * accel_ * t * t;
    sd = accel_ * t;
    sdd = accel_;
  } else if (t < ta_ + tc_) {
    s = 0.5 * accel_ * ta_ * ta_ + peak_ * (t - ta_);
    sd = peak_;
    sdd = 0.0;
  } else {
    const double td = t - ta_ - tc_;
    s = 0.5 * accel_ * ta_ * ta_ + peak_ * tc_ + peak_ * td - 0.5 * accel_ * td * td;
    sd = std::max(0.0, peak_ - accel_ * td);
    sdd = td < ta_ ? -accel_ : 0.0;
    if (t >= total()) s = length_;
  }
}

}  // namespace kinonav
