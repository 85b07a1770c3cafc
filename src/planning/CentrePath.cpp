#include "kinonav/planning/CentrePath.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

double chordTolerance(double resolution) { return std::min(1e-3, 0.125 * resolution); }

bool centreIntervalValid(const DoubleIntegratorValidityChecker& checker, const double* p0, double r0, const double* p1,
                         double r1, double s0, double dt, double vmax, const ChordBend& bend,
                         const MotionStateAt& stateAt) {
  // The samples' own error (offset, per axis) moves both ends: the radii must cover it too.
  if (r0 + r1 > vmax * dt + 2.0 * std::sqrt(2.0) * bend.offset) return true;
  const double tolerance = chordTolerance(checker.costmap().resolution());
  const int k = std::max(1, static_cast<int>(std::ceil(dt * std::sqrt(bend.accel / (8.0 * tolerance)))));
  const double h = dt / k;
  const double margin = bend.accel * h * h / 8.0 + bend.offset;
  double a[2] = {p0[0], p0[1]};
  double x[16];  // a state of either model
  for (int j = 1; j <= k; ++j) {
    if (j == k)
      std::copy(p1, p1 + 2, x);
    else
      stateAt(s0 + h * j, x);
    if (!checker.centreSegmentValid(a[0], a[1], x[0], x[1], margin)) return false;
    a[0] = x[0], a[1] = x[1];
  }
  return true;
}

}  // namespace kinonav
