#include "kinonav/planning/QuantizedRamp.h"

#include <cmath>
#include <limits>

namespace kinonav {

namespace {

constexpr double kRelTol = 1e-12;

struct Continuous {
  double t1 = 0.0, t2 = 0.0, t3 = 0.0, peak = 0.0;
};

/// The time-optimal profile for D >= 0 (v0 signed along D); false when it cannot stop in D.
bool continuousRamp(double D, double v0, double vMax, double aMax, Continuous& c) {
  if (v0 > 0.0 && v0 * v0 / (2.0 * aMax) > D * (1.0 + 1e-9) + 1e-12) return false;
  // Speed up (or down) to the peak, hold, brake: distance (2 v_p^2 - v0^2) / (2 a) without the hold.
  c.peak = std::min(vMax, std::sqrt(std::max(0.0, aMax * D + 0.5 * v0 * v0)));
  c.t1 = std::fabs(c.peak - v0) / aMax;
  c.t3 = c.peak / aMax;
  const double ramps = (2.0 * c.peak * c.peak - v0 * v0) / (2.0 * aMax);
  c.t2 = c.peak > 0.0 ? std::max(0.0, (D - ramps) / c.peak) : 0.0;
  return true;
}

}  // namespace

double timeOptimalRampDuration(double distance, double v0, double vMax, double aMax) {
  const double s = distance < 0.0 ? -1.0 : 1.0;
  Continuous c;
  if (!continuousRamp(std::fabs(distance), s * v0, vMax, aMax, c)) return std::numeric_limits<double>::infinity();
  return c.t1 + c.t2 + c.t3;
}

bool quantizedRamp(double distance, double v0, double vMax, double aMax, double step, std::vector<RampPhase>& phases) {
  phases.clear();
  if (!(vMax > 0.0) || !(aMax > 0.0) || !(step > 0.0) || !std::isfinite(distance) || !std::isfinite(v0)) return false;
  if (std::fabs(v0) > vMax * (1.0 + kRelTol)) return false;
  if (distance == 0.0 && v0 == 0.0) return true;
  // Work along +D; with D = 0 along the motion (it has to come back).
  const double s = distance > 0.0 || (distance == 0.0 && v0 > 0.0) ? 1.0 : -1.0;
  const double D = s * distance, w0 = s * v0;
  Continuous c;
  if (!continuousRamp(D, w0, vMax, aMax, c)) return false;
  const auto steps = [&](double t) { return std::max(1.0, std::ceil(t / step - 1e-9)); };
  const double k1 = steps(c.t1), k3 = steps(c.t3), k2 = c.t2 > 0.0 ? std::ceil(c.t2 / step - 1e-9) : 0.0;
  // Rounding one phase up can need another one shorter (a start close to its braking distance):
  // T1 = (k1 + i) step, T3 = (k3 + j) step, T2 = (k2 + m) step for i in [0, 3], j in [-2, 2],
  // m in [-3, 3]; kept is the shortest that works, the first in (i, j, m) order among equally
  // short ones. They are visited by i + j + m (the total in steps) from the fewest up, so that the
  // search ends at the first total that works instead of solving for all 140.
  double bestTotal = std::numeric_limits<double>::infinity();
  int bestIndex = -1;
  double best[5] = {0.0, 0.0, 0.0, 0.0, 0.0};  // T1, T2, T3, a1, a3
  for (int sum = -5; sum <= 6; ++sum) {
    for (int i = 0; i <= 3; ++i)
      for (int j = -2; j <= 2; ++j) {
        const int m = sum - i - j;
        if (m < -3 || m > 3) continue;
        if (k3 + j < 1.0 || k2 + m < 0.0) continue;
        const double T1 = (k1 + i) * step, T3 = (k3 + j) * step, T2 = (k2 + m) * step;
        const double total = T1 + T2 + T3;
        const int index = (i * 5 + (j + 2)) * 7 + (m + 3);
        if (total > bestTotal || (total == bestTotal && index > bestIndex)) continue;
        const double peak = (D - 0.5 * w0 * T1) / (0.5 * T1 + T2 + 0.5 * T3);
        if (!(peak >= 0.0) || peak > vMax * (1.0 + kRelTol)) continue;
        const double a1 = (peak - w0) / T1, a3 = -peak / T3;
        if (std::fabs(a1) > aMax * (1.0 + kRelTol) || std::fabs(a3) > aMax * (1.0 + kRelTol)) continue;
        bestTotal = total;
        bestIndex = index;
        best[0] = T1, best[1] = T2, best[2] = T3, best[3] = a1, best[4] = a3;
      }
    // Every total of a larger sum is at least one step longer, far beyond the totals' rounding.
    if (bestIndex >= 0 && step > 1e-6 * bestTotal) break;
  }
  if (bestIndex >= 0) {
    phases.reserve(3);  // one allocation for a new vector, not one per phase
    phases.push_back({best[0], s * best[3]});
    if (best[1] > 0.0) phases.push_back({best[1], 0.0});
    phases.push_back({best[2], s * best[4]});
  }
  return !phases.empty();
}

bool rampWithDurations(double distance, double v0, const std::vector<RampPhase>& shape, double vMax, double aMax,
                       std::vector<RampPhase>& phases) {
  phases.clear();
  if (shape.size() < 2) return false;
  const double T1 = shape.front().duration, T3 = shape.back().duration, T2 = shape.size() == 3 ? shape[1].duration : 0.0;
  // D = v0 T1 / 2 + v_p (T1 / 2 + T2 + T3 / 2), signed.
  const double peak = (distance - 0.5 * v0 * T1) / (0.5 * T1 + T2 + 0.5 * T3);
  const double a1 = (peak - v0) / T1, a3 = -peak / T3;
  if (std::fabs(peak) > vMax * (1.0 + kRelTol) || std::fabs(a1) > aMax * (1.0 + kRelTol) ||
      std::fabs(a3) > aMax * (1.0 + kRelTol))
    return false;
  phases.reserve(3);
  phases.push_back({T1, a1});
  if (T2 > 0.0) phases.push_back({T2, 0.0});
  phases.push_back({T3, a3});
  return true;
}

}  // namespace kinonav
