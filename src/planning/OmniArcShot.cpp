#include "kinonav/planning/OmniArcShot.h"

#include "kinonav/common/Angles.h"
#include "kinonav/planning/QuantizedRamp.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav {

namespace {
constexpr int kMaxNewtonIterations = 16;
constexpr int kMaxHeadingIterations = 10;
/// Lateral miss at the goal the heading may leave [m] (as OmniLineShot's).
constexpr double kHeadingMiss = 1e-3;
/// Finite-difference step of the heading [rad].
constexpr double kDpsi = 1e-4;
/// How much longer than the turns near the solution the turns whose durations are kept are [rad].
constexpr double kFreezeMargin = 0.01;
constexpr int kMaxRefreeze = 3;
/// The final straight aimed at is the braking distance plus this many seconds at the turning speed [s].
constexpr double kFinalMargin = 0.3;
/// Largest heading step of the refinement with H rounded [rad].
constexpr double kMaxRefineStep = 0.05;
/// Cross-track miss at the goal the rounding of H may leave where the refinement cannot remove it [m].
constexpr double kRoundingMiss = 0.03;
/// Largest heading change of one Newton step [rad].
constexpr double kMaxPsiStep = 0.4;
/// Newton's method gives up after this many clamped heading steps in a row, each against the one
/// before (free goal yaw, goal yaw given).
constexpr int kBouncesFreeYaw = 1;
constexpr int kBouncesGoalYaw = 3;
}  // namespace

OmniArcShot::OmniArcShot(const OmniMotion& motion, double step) : motion_(&motion), step_(step) {
  if (!(step > 0.0)) throw std::invalid_argument("OmniArcShot: step must be > 0");
}

double OmniArcShot::walkingSpeed() const {
  const OmniLimits& l = motion_->limits();
  return l.max_vel_trans > 0.0 ? std::min(l.max_vel_x, l.max_vel_trans) : l.max_vel_x;
}

bool OmniArcShot::approach(const double* x, const OmniTarget& goal, double psi, double hold, double speed,
                           const TurnShapes* shapes, std::vector<OmniPiece>& pieces, double* end) const {
  const OmniLimits& l = motion_->limits();
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(x, vbx, vby);
  OmniAxisProfile& ax = scratch_.ax;
  OmniAxisProfile& ay = scratch_.ay;
  OmniAxisProfile& yaw = scratch_.yaw;
  ax.phases.clear();
  ay.phases.clear();
  yaw.phases.clear();
  ax.phases.reserve(5);   // the speed change and the walk's ramp up, hold and ramp down
  yaw.phases.reserve(7);  // two turns of up to three phases and the hold between: once per object
  if (!appendBrake(vby, l.acc_lim_y, step_, ay)) return false;
  if (vbx != speed) {
    // The speed change lasts at least as long as the lateral brake: the body velocity then moves
    // on the segment between two allowed ones (within max_vel_trans, a convex limit).
    const double T = std::max(ay.duration(),
                              step_ * std::max(1.0, std::ceil(std::fabs(speed - vbx) / l.acc_lim_x / step_ - 1e-9)));
    ax.add(T, (speed - vbx) / T);
  }
  const auto turn = [&](double distance, double w0, const std::vector<RampPhase>* shape, std::vector<RampPhase>& out) {
    if (shape == nullptr) return quantizedRamp(distance, w0, l.max_vel_theta, l.acc_lim_theta, step_, out);
    return shape->empty() ? (out.clear(), true)
                          : rampWithDurations(distance, w0, *shape, l.max_vel_theta, l.acc_lim_theta, out);
  };
  if (!turn(psi - x[2], x[5], shapes != nullptr ? &shapes->first : nullptr, yaw.phases)) return false;
  // A hold long enough walks it at the walking speed: up from v after the first turn, back down
  // to v before the second (when the speed change and the lateral brake are over by then).
  const double turned = yaw.duration(), ramp = speedUpDuration(speed);
  if (ramp > 0.0 && hold >= holdToSpeedUp(speed) && ax.duration() <= turned + 1e-9 && ay.duration() <= turned + 1e-9) {
    const double a = (walkingSpeed() - speed) / ramp;
    ax.add(turned - ax.duration(), 0.0);
    ax.add(ramp, a);
    ax.add(hold - 2.0 * ramp, 0.0);
    ax.add(ramp, -a);
  }
  yaw.add(hold, 0.0);
  if (!goal.yaw_free) {
    std::vector<RampPhase>& second = scratch_.second;
    if (!turn(angleDifference(goal.yaw, psi), 0.0, shapes != nullptr ? &shapes->second : nullptr, second)) return false;
    yaw.phases.insert(yaw.phases.end(), second.begin(), second.end());
  }
  pieces.clear();
  appendMerged(ax, ay, yaw, step_, pieces, &scratch_.cuts);
  endOfPieces(x, pieces, end);
  return true;
}

double OmniArcShot::speedUpDuration(double speed) const {
  const double dv = walkingSpeed() - speed;
  return dv > 1e-9 ? step_ * std::ceil(dv / motion_->limits().acc_lim_x / step_ - 1e-9) : 0.0;
}

double OmniArcShot::holdToSpeedUp(double speed) const {
  const double ramp = speedUpDuration(speed);
  return ramp > 0.0 ? 2.0 * ramp + step_ - 1e-9 : std::numeric_limits<double>::infinity();
}

void OmniArcShot::miss(const double* end, const OmniTarget& goal, double& cross, double& along) {
  const double c = std::cos(end[2]), s = std::sin(end[2]);
  const double dx = goal.x - end[0], dy = goal.y - end[1];
  along = c * dx + s * dy;
  cross = c * dy - s * dx;
}

bool OmniArcShot::plan(const double* x, const OmniTarget& goal, double speed, std::vector<OmniPiece>& pieces) const {
  pieces.clear();
  const OmniLimits& l = motion_->limits();
  if (std::hypot(goal.x - x[0], goal.y - x[1]) < 0.01) return false;
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(x, vbx, vby);
  const double v = speed;
  if (vbx < 0.0 || !(v > 0.0) || v > walkingSpeed() * (1.0 + 1e-9)) return false;
  std::vector<OmniPiece>& pre = scratch_.pieces;
  double end[6], probe[6];
  double cross = 0.0, along = 0.0, cross2 = 0.0, along2 = 0.0;
  double psi = 0.0, hold = 0.0;
  // Newton on (c, L_f - L_t) over (psi, H), H continuous and >= 0 (a free goal yaw: on c over psi,
  // H = 0). The turns are QuantizedRamps: c jumps where their rounding switches, so this only
  // comes near.
  const double target = v * v / (2.0 * l.acc_lim_x) + kFinalMargin * v;
  const double qx = goal.yaw_free ? goal.x : goal.x - target * std::cos(goal.yaw);
  const double qy = goal.yaw_free ? goal.y : goal.y - target * std::sin(goal.yaw);
  psi = x[2] + angleDifference(std::atan2(qy - x[1], qx - x[0]), x[2]);
  // The iterates before: each step is a function of (psi, H) alone, so an iterate equal to the one
  // one or two steps back repeats with that period (the quantized turns make two-cycles common),
  // and the loop would end on the member of the cycle its last step lands on.
  double psi1 = std::numeric_limits<double>::quiet_NaN(), hold1 = psi1, psi2 = psi1, hold2 = psi1;
  const auto same = [](double a, double b) { return a == b && std::signbit(a) == std::signbit(b); };
  int lastClamp = 0;          // the sign of the last step when it was clamped to kMaxPsiStep, else 0
  int reversals = 0;          // clamped steps in a row, each against the one before
  for (int k = 0; k < kMaxNewtonIterations; ++k) {
    if (same(psi, psi1) && same(hold, hold1)) break;
    if (same(psi, psi2) && same(hold, hold2)) {
      if ((kMaxNewtonIterations - k) % 2 != 0) psi = psi1, hold = hold1;
      break;
    }
    psi2 = psi1, hold2 = hold1, psi1 = psi, hold1 = hold;
    if (!approach(x, goal, psi, hold, v, nullptr, pre, end)) return false;
    miss(end, goal, cross, along);
    if (std::fabs(cross) <= kHeadingMiss && (goal.yaw_free || std::fabs(along - target) <= 0.5 * v * step_)) break;
    if (!approach(x, goal, psi + kDpsi, hold, v, nullptr, pre, probe)) return false;
    miss(probe, goal, cross2, along2);
    const double cPsi = (cross2 - cross) / kDpsi, aPsi = (along2 - along) / kDpsi;
    double dPsi = 0.0, dH = 0.0;
    if (goal.yaw_free) {
      if (!(std::fabs(cPsi) > 1e-9)) return false;
      dPsi = -cross / cPsi;
    } else {
      // d(G - B)/dH = -v_H (cos psi, sin psi), v_H the speed the hold is walked at
      const double rel = psi - goal.yaw, vH = hold >= holdToSpeedUp(v) ? walkingSpeed() : v;
      const double cH = -vH * std::sin(rel), aH = -vH * std::cos(rel);
      const double det = cPsi * aH - cH * aPsi;
      if (!(std::fabs(det) > 1e-12)) return false;
      const double rc = -cross, ra = target - along;
      dPsi = (rc * aH - cH * ra) / det;
      dH = (cPsi * ra - aPsi * rc) / det;
    }
    // A clamped step against a clamped one: the iterates bounce (see the file comment).
    const int clamp = dPsi > kMaxPsiStep ? 1 : (dPsi < -kMaxPsiStep ? -1 : 0);
    reversals = clamp != 0 && clamp == -lastClamp ? reversals + 1 : 0;
    if (giveUpOnBounce_ && reversals >= (goal.yaw_free ? kBouncesFreeYaw : kBouncesGoalYaw)) {
      ++bounced_;
      return false;
    }
    lastClamp = clamp;
    psi += std::clamp(dPsi, -kMaxPsiStep, kMaxPsiStep);
    hold = std::max(0.0, hold + dH);
  }
  hold = step_ * std::round(hold / step_);
  // Fix the turns' durations (of turns kFreezeMargin longer).
  TurnShapes& shapes = scratch_.shapes;
  const auto shape = [&](double distance, double w0, std::vector<RampPhase>& out) {
    const double dir = distance > 0.0 || (distance == 0.0 && w0 >= 0.0) ? 1.0 : -1.0;
    return quantizedRamp(distance + dir * kFreezeMargin, w0, l.max_vel_theta, l.acc_lim_theta, step_, out);
  };
  const auto freeze = [&] {
    return shape(psi - x[2], x[5], shapes.first) &&
           (goal.yaw_free || shape(angleDifference(goal.yaw, psi), 0.0, shapes.second));
  };
  if (!freeze()) return false;
  // The heading alone, H fixed (whole steps): c(psi) = 0 by Newton's method while it is well
  // conditioned (steps of at most kMaxRefineStep); where it is not (the heading's effect on the
  // first turn and on the second nearly cancel), the miss the rounding of H left (at most
  // v step / 2) stays, up to kRoundingMiss.
  double bestPsi = psi, bestCross = std::numeric_limits<double>::infinity();
  // The heading whose pieces (with the turn shapes as they are) pre and end hold, else NaN.
  double built = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0, refrozen = 0; k < kMaxHeadingIterations; ++k) {
    built = std::numeric_limits<double>::quiet_NaN();
    if (!approach(x, goal, psi, hold, v, &shapes, pre, end)) {
      if (++refrozen > kMaxRefreeze || !freeze() || !approach(x, goal, psi, hold, v, &shapes, pre, end)) break;
    }
    built = psi;
    miss(end, goal, cross, along);
    if (std::fabs(cross) < std::fabs(bestCross)) bestCross = cross, bestPsi = psi;
    if (std::fabs(cross) <= kHeadingMiss) break;
    built = std::numeric_limits<double>::quiet_NaN();  // the probe's pieces replace them
    if (!approach(x, goal, psi - kDpsi, hold, v, &shapes, pre, probe)) break;
    miss(probe, goal, cross2, along2);
    const double cPsi = (cross - cross2) / kDpsi;
    if (!(std::fabs(cross) < kMaxRefineStep * std::fabs(cPsi))) break;
    psi -= cross / cPsi;
  }
  if (!(std::fabs(bestCross) <= kRoundingMiss)) return false;
  psi = bestPsi;  // its pieces again, unless they are the last ones built (not a probe's)
  if (!same(built, psi) && !approach(x, goal, psi, hold, v, &shapes, pre, end) &&
      !(freeze() && approach(x, goal, psi, hold, v, &shapes, pre, end)))
    return false;
  miss(end, goal, cross, along);
  const bool converged = std::fabs(cross) <= kRoundingMiss;
  if (!converged || !(along > 0.0)) return false;
  // The final straight along the end's yaw: from the forward speed reached to rest over L_f.
  OmniMotion::bodyVelocity(end, vbx, vby);
  std::vector<RampPhase>& ramp = scratch_.ramp;
  if (!quantizedRamp(along, vbx, walkingSpeed(), l.acc_lim_x, step_, ramp)) return false;
  pieces.swap(pre);  // pieces was empty: pre keeps a buffer for the next call
  for (const RampPhase& p : ramp) {
    const double u[3] = {p.acceleration, 0.0, 0.0};
    appendSplit(u, p.duration, step_, pieces);
  }
  return true;
}

}  // namespace kinonav
