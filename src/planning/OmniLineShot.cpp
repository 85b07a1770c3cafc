#include "kinonav/planning/OmniLineShot.h"

#include "kinonav/common/Angles.h"
#include "kinonav/planning/QuantizedRamp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

namespace {

constexpr int kMaxHeadingIterations = 12;
/// Lateral miss at the goal the align stage's heading may leave [m].
constexpr double kHeadingMiss = 1e-3;

}  // namespace

OmniLineShot::OmniLineShot(const OmniMotion& motion, double step) : motion_(&motion), step_(step) {
  if (!(step > 0.0)) throw std::invalid_argument("OmniLineShot: step must be > 0");
}

void OmniLineShot::endOf(const double* x, const std::vector<OmniPiece>& pieces, double* end) {
  endOfPieces(x, pieces, end);
}

bool OmniLineShot::align(const double* x, double psi, bool keepSpeed, std::vector<OmniPiece>& pieces) const {
  const OmniLimits& l = motion_->limits();
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(x, vbx, vby);
  OmniAxisProfile ax, ay, yaw;
  if (!(keepSpeed && vbx >= 0.0) && !appendBrake(vbx, l.acc_lim_x, step_, ax)) return false;
  if (!appendBrake(vby, l.acc_lim_y, step_, ay)) return false;
  if (!quantizedRamp(psi - x[2], x[5], l.max_vel_theta, l.acc_lim_theta, step_, yaw.phases)) return false;
  appendMerged(ax, ay, yaw, step_, pieces);
  return true;
}

bool OmniLineShot::plan(const double* x, const OmniTarget& goal, bool keepSpeed, std::vector<OmniPiece>& pieces) const {
  pieces.clear();
  const OmniLimits& l = motion_->limits();
  if (std::hypot(goal.x - x[0], goal.y - x[1]) < 0.01) return false;
  // 1. Align: the heading psi that points from the stage's end at the goal (fixed point).
  double psi = x[2] + angleDifference(std::atan2(goal.y - x[1], goal.x - x[0]), x[2]);
  double a[6];
  bool converged = false;
  for (int k = 0; k < kMaxHeadingIterations && !converged; ++k) {
    pieces.clear();
    if (!align(x, psi, keepSpeed, pieces)) return false;
    endOf(x, pieces, a);
    const double distance = std::hypot(goal.x - a[0], goal.y - a[1]);
    const double miss = angleDifference(std::atan2(goal.y - a[1], goal.x - a[0]), psi);
    if (std::fabs(miss) * distance <= kHeadingMiss) converged = true;
    else psi += miss;
  }
  if (!converged) return false;
  // 2. Walk forward along psi to rest.
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(a, vbx, vby);
  const double walkSpeed = l.max_vel_trans > 0.0 ? std::min(l.max_vel_x, l.max_vel_trans) : l.max_vel_x;
  std::vector<RampPhase> ramp;
  if (!quantizedRamp(std::hypot(goal.x - a[0], goal.y - a[1]), std::max(0.0, vbx), walkSpeed, l.acc_lim_x, step_, ramp))
    return false;
  for (const RampPhase& p : ramp) {
    const double u[3] = {p.acceleration, 0.0, 0.0};
    appendSplit(u, p.duration, step_, pieces);
  }
  // 3. Turn to the goal yaw at rest.
  if (!goal.yaw_free) {
    if (!quantizedRamp(angleDifference(goal.yaw, psi), 0.0, l.max_vel_theta, l.acc_lim_theta, step_, ramp)) return false;
    for (const RampPhase& p : ramp) {
      const double u[3] = {0.0, 0.0, p.acceleration};
      appendSplit(u, p.duration, step_, pieces);
    }
  }
  return true;
}

}  // namespace kinonav
