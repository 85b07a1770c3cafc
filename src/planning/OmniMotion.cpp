#include "kinonav/planning/OmniMotion.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/QueryCheck.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {

constexpr double kEps = 1e-9;
/// 3-point Gauss-Legendre on [0, 1]: exact for polynomials of degree <= 5.
constexpr double kNode3[3] = {0.5 - 0.38729833462074168852, 0.5, 0.5 + 0.38729833462074168852};
constexpr double kWeight3[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
/// 4-point Gauss-Legendre on [0, 1]: exact for polynomials of degree <= 7. The integrand
/// (body velocity, linear, times the heading's cos / sin, whose phase is quadratic in time) has
/// its first non-zero terms beyond degree 5 at degree 7; 3 points left up to 5e-7 m on a 0.8 s
/// turn from rest, more than OMPL's PathControl::check() tolerates between a motion and the same
/// motion re-propagated in steps (float epsilon).
constexpr double kNode4[4] = {0.5 - 0.43056815579702629, 0.5 - 0.16999052179242813, 0.5 + 0.16999052179242813,
                              0.5 + 0.43056815579702629};
constexpr double kWeight4[4] = {0.17392742256872693, 0.32607257743127307, 0.32607257743127307, 0.17392742256872693};
/// Largest turn over one quadrature sub-interval [rad].
constexpr double kMaxTurnPerStep = 0.5;

void requireLimit(const RobotModel& robot, double value, const char* field, bool positive) {
  const std::string source = robot.source.empty() ? "robot '" + robot.name + "'" : robot.source;
  if (!std::isfinite(value) || (positive ? !(value > 0.0) : value < 0.0))
    throw InputError(source, field,
                     std::string("must be ") + (positive ? "> 0" : ">= 0") + " for the omni planning model, got " +
                         numberText(value));
}

/// cos and sin of a turn |d| <= 0.8 rad by their Taylor series (last term d^14 / 14!, remainder
/// below 0.8^15 / 15! < 3e-14); larger turns through libm. Below 2^-27 rad (the rounding residue of
/// a yaw rate braked to 0, on the holds of the shots) the series rounds to exactly (1, d): d^2 / 2
/// is below half an ulp of 1, so it is returned without evaluating it, bit for bit the same.
inline void turnSinCos(double d, double& c, double& s) {
  if (std::fabs(d) < 0x1p-27) {
    c = 1.0;
    s = d;
    return;
  }
  if (std::fabs(d) > 0.8) {
    c = std::cos(d);
    s = std::sin(d);
    return;
  }
  const double d2 = d * d;
  c = 1.0 + d2 * (-1.0 / 2 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 +
      d2 * (1.0 / 479001600 + d2 * (-1.0 / 87178291200.0)))))));
  s = d * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800 +
      d2 * (1.0 / 6227020800.0)))))));
}

/// cos and sin of the frame's heading turned by \p turn.
inline void rotatedHeading(const OmniFrame& f, double turn, double& c, double& s) {
  double ct = 0.0, st = 0.0;
  turnSinCos(turn, ct, st);
  c = f.cos_yaw * ct - f.sin_yaw * st;
  s = f.sin_yaw * ct + f.cos_yaw * st;
}

}  // namespace

OmniFrame OmniFrame::of(const double* x) {
  OmniFrame f;
  f.cos_yaw = std::cos(x[2]);
  f.sin_yaw = std::sin(x[2]);
  f.vbx = f.cos_yaw * x[3] + f.sin_yaw * x[4];
  f.vby = -f.sin_yaw * x[3] + f.cos_yaw * x[4];
  return f;
}

OmniLimits OmniLimits::fromRobot(const RobotModel& robot) {
  requireLimit(robot, robot.max_vel_x, "max_vel_x", true);
  requireLimit(robot, robot.max_vel_x_backwards, "max_vel_x_backwards", false);
  requireLimit(robot, robot.max_vel_y, "max_vel_y", false);
  requireLimit(robot, robot.max_vel_theta, "max_vel_theta", true);
  requireLimit(robot, robot.max_vel_trans, "max_vel_trans", false);
  requireLimit(robot, robot.acc_lim_x, "acc_lim_x", true);
  requireLimit(robot, robot.acc_lim_y, "acc_lim_y", robot.max_vel_y > 0.0);
  requireLimit(robot, robot.acc_lim_theta, "acc_lim_theta", true);
  OmniLimits l;
  l.max_vel_x = robot.max_vel_x;
  l.max_vel_x_backwards = robot.max_vel_x_backwards;
  l.max_vel_y = robot.max_vel_y;
  l.max_vel_theta = robot.max_vel_theta;
  l.max_vel_trans = robot.max_vel_trans;
  l.acc_lim_x = robot.acc_lim_x;
  l.acc_lim_y = robot.acc_lim_y;
  l.acc_lim_theta = robot.acc_lim_theta;
  return l;
}

double OmniLimits::maxPlanarSpeed() const {
  const double box = std::hypot(std::max(max_vel_x, max_vel_x_backwards), max_vel_y);
  return max_vel_trans > 0.0 ? std::min(box, max_vel_trans) : box;
}

OmniMotion::OmniMotion(const OmniLimits& limits) : limits_(limits) {}

void OmniMotion::bodyVelocity(const double* x, double& vbx, double& vby) {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  vbx = c * x[3] + s * x[4];
  vby = -s * x[3] + c * x[4];
}

void OmniMotion::integrate(const double* x, const double* u, double t, double* out) {
  integrate(x, OmniFrame::of(x), u, t, out);
}

void OmniMotion::integrate(const double* x, const OmniFrame& f, const double* u, double t, double* out) {
  integrate(x, f, OmniTurn::of(x, f, u[2], t), u, t, out);
}

OmniTurn OmniTurn::of(const double* x, const OmniFrame& f, double alpha, double t) {
  OmniTurn r;
  const double w0 = x[5];
  const double w1 = w0 + alpha * t;
  r.none = w0 == 0.0 && alpha == 0.0;
  if (!r.none) {
    // |wz| is largest at an end (affine): the turn over the motion is at most max(|w0|, |w1|) t.
    r.steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(w0), std::fabs(w1)) * t / kMaxTurnPerStep)));
    r.h = t / r.steps;
    for (int k = 0; k < std::min(r.steps, kMaxTabled); ++k)
      for (int j = 0; j < 4; ++j) {
        const double s = (k + kNode4[j]) * r.h;
        turnSinCos(w0 * s + 0.5 * alpha * s * s, r.nodeCos[4 * k + j], r.nodeSin[4 * k + j]);
      }
  }
  r.turn = w0 * t + 0.5 * alpha * t * t;
  rotatedHeading(f, r.turn, r.endCos, r.endSin);
  return r;
}

void OmniMotion::integrate(const double* x, const OmniFrame& f, const OmniTurn& turn, const double* u, double t,
                           double* out) {
  const double yaw0 = x[2], w0 = x[5];
  const double w1 = w0 + u[2] * t;
  double px = x[0], py = x[1];
  if (turn.none) {
    // No turn: the body frame is the start's, the motion a world-frame double integrator (exact).
    const double ax = f.cos_yaw * u[0] - f.sin_yaw * u[1], ay = f.sin_yaw * u[0] + f.cos_yaw * u[1];
    px += (x[3] + 0.5 * ax * t) * t;
    py += (x[4] + 0.5 * ay * t) * t;
  } else {
    const double h = turn.h;
    // The displacement in the start's frame (turns relative to the start heading), rotated once.
    double bx = 0.0, by = 0.0;
    for (int k = 0; k < turn.steps; ++k)
      for (int j = 0; j < 4; ++j) {
        const double s = (k + kNode4[j]) * h;
        const double vbx = f.vbx + u[0] * s, vby = f.vby + u[1] * s;
        double c = 0.0, sn = 0.0;
        if (k < OmniTurn::kMaxTabled)
          c = turn.nodeCos[4 * k + j], sn = turn.nodeSin[4 * k + j];
        else
          turnSinCos(w0 * s + 0.5 * u[2] * s * s, c, sn);
        bx += kWeight4[j] * (c * vbx - sn * vby);
        by += kWeight4[j] * (sn * vbx + c * vby);
      }
    px += h * (f.cos_yaw * bx - f.sin_yaw * by);
    py += h * (f.sin_yaw * bx + f.cos_yaw * by);
  }
  const double vbx1 = f.vbx + u[0] * t, vby1 = f.vby + u[1] * t;
  const double c = turn.endCos, sn = turn.endSin;
  out[0] = px;
  out[1] = py;
  out[2] = normalizeAngle(yaw0 + turn.turn);
  out[3] = c * vbx1 - sn * vby1;
  out[4] = sn * vbx1 + c * vby1;
  out[5] = w1;
}

void OmniMotion::sampleBetween(const double* x0, const double* x1, double t, double s, double* out) {
  const double r = s / t, r2 = r * r, r3 = r2 * r;
  // Hermite basis on [0, 1] and its derivative.
  const double h00 = 2 * r3 - 3 * r2 + 1, h10 = r3 - 2 * r2 + r, h01 = -2 * r3 + 3 * r2, h11 = r3 - r2;
  const double d00 = (6 * r2 - 6 * r) / t, d10 = 3 * r2 - 4 * r + 1, d01 = (-6 * r2 + 6 * r) / t, d11 = 3 * r2 - 2 * r;
  for (int i = 0; i < 2; ++i) {
    out[i] = h00 * x0[i] + h10 * t * x0[3 + i] + h01 * x1[i] + h11 * t * x1[3 + i];
    out[3 + i] = d00 * x0[i] + d10 * x0[3 + i] + d01 * x1[i] + d11 * x1[3 + i];
  }
  const double alpha = (x1[5] - x0[5]) / t;
  out[2] = normalizeAngle(x0[2] + x0[5] * s + 0.5 * alpha * s * s);
  out[5] = x0[5] + alpha * s;
}

namespace {
// Largest |wz| and planar speed |v| of the two ends of a primitive (both affine in s).
void largestRates(const double* x0, const double* x1, double& wz, double& v) {
  wz = std::max(std::fabs(x0[5]), std::fabs(x1[5]));
  v = std::max(std::hypot(x0[3], x0[4]), std::hypot(x1[3], x1[4]));
}
}  // namespace

double OmniMotion::maxWorldAcceleration(const double* x0, const double* x1, const double* u) {
  double wz = 0.0, v = 0.0;
  largestRates(x0, x1, wz, v);
  return std::hypot(u[0], u[1]) + wz * v;
}

double OmniMotion::sampleBetweenError(const double* x0, const double* x1, const double* u, double t) {
  double wz = 0.0, v = 0.0;
  largestRates(x0, x1, wz, v);
  const double a = std::hypot(u[0], u[1]), alpha = std::fabs(u[2]);
  const double fourth = 3.0 * alpha * a + 3.0 * wz * alpha * v + 3.0 * wz * wz * a + wz * wz * wz * v;
  const double t2 = t * t;
  return t2 * t2 / 384.0 * fourth;
}

void OmniMotion::worldAcceleration(const double* x, const double* u, double& ax, double& ay) {
  double vbx = 0.0, vby = 0.0;
  bodyVelocity(x, vbx, vby);
  const double bx = u[0] - x[5] * vby, by = u[1] + x[5] * vbx;  // a_b + wz S v_b
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  ax = c * bx - s * by;
  ay = s * bx + c * by;
}

double OmniMotion::effort(const double* x, const double* u, double t) { return effort(x, OmniFrame::of(x), u, t); }

double OmniMotion::effort(const double* x, const OmniFrame& f, const double* u, double t) {
  if (!(t > 0.0)) return 0.0;
  // |a_w|^2 = (ux - wz v_by)^2 + (uy + wz v_bx)^2: degree 4 in s, so 3-point Gauss-Legendre is exact.
  double sum = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double s = kNode3[j] * t;
    const double w = x[5] + u[2] * s;
    const double bx = u[0] - w * (f.vby + u[1] * s), by = u[1] + w * (f.vbx + u[0] * s);
    sum += kWeight3[j] * (bx * bx + by * by);
  }
  return sum * t + u[2] * u[2] * t;
}

OmniVelocityExcess OmniMotion::excess(const double* x) const {
  double vbx = 0.0, vby = 0.0;
  bodyVelocity(x, vbx, vby);
  return excess(vbx, vby, x[5]);
}

OmniVelocityExcess OmniMotion::excess(double vbx, double vby, double wz) const {
  OmniVelocityExcess e;
  e.value[0] = std::max(0.0, vbx - limits_.max_vel_x);
  e.value[1] = std::max(0.0, -vbx - limits_.max_vel_x_backwards);
  e.value[2] = std::max(0.0, std::fabs(vby) - limits_.max_vel_y);
  e.value[3] = std::max(0.0, std::fabs(wz) - limits_.max_vel_theta);
  if (limits_.max_vel_trans > 0.0) e.value[4] = std::max(0.0, std::sqrt(vbx * vbx + vby * vby) - limits_.max_vel_trans);
  return e;
}

namespace {
bool excessAllowed(const OmniVelocityExcess& e, const OmniVelocityExcess& start) {
  for (int i = 0; i < 5; ++i)
    if (e.value[i] > kEps && !(e.value[i] < start.value[i])) return false;
  return true;
}
}  // namespace

bool OmniMotion::velocityAllowed(const double* from, const double* u, double t) const {
  return velocityAllowed(from, OmniFrame::of(from), u, t);
}

bool OmniMotion::velocityAllowed(const double* from, const OmniFrame& f, const double* u, double t) const {
  const OmniVelocityExcess e = excess(f.vbx + u[0] * t, f.vby + u[1] * t, from[5] + u[2] * t);
  bool anyOver = false;
  for (double v : e.value) anyOver = anyOver || v > kEps;
  return !anyOver || excessAllowed(e, excess(f.vbx, f.vby, from[5]));
}

bool OmniMotion::velocityAllowed(const double* from, const double* end) const {
  const OmniVelocityExcess e = excess(end);
  bool anyOver = false;
  for (double v : e.value) anyOver = anyOver || v > kEps;
  if (!anyOver) return true;
  const OmniVelocityExcess s = excess(from);
  for (int i = 0; i < 5; ++i)
    if (e.value[i] > kEps && !(e.value[i] < s.value[i])) return false;
  return true;
}

bool OmniMotion::controlAllowed(const double* u) const {
  const double lim[3] = {limits_.acc_lim_x, limits_.acc_lim_y, limits_.acc_lim_theta};
  for (int i = 0; i < 3; ++i)
    if (std::fabs(u[i]) > lim[i] * (1.0 + kEps) + kEps) return false;
  return true;
}

void OmniMotion::clampControl(double* u) const {
  const double lim[3] = {limits_.acc_lim_x, limits_.acc_lim_y, limits_.acc_lim_theta};
  for (int i = 0; i < 3; ++i) u[i] = std::clamp(u[i], -lim[i], lim[i]);
}

}  // namespace kinonav
