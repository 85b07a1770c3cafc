#include "kinonav/planning/CentrePath.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

double chordTolerance(double resolution) { return std::min(1e-3, 0.125 * resolution); }

namespace {
// How often a piece whose widened chord meets an invalid cell is halved before it counts as
// invalid: the bend shrinks four times per halving, and the path's own points come closer.
constexpr int kMaxHalvings = 4;

// The piece of the path from \p a (time s0) to \p b (time s0 + h): its chord widened by its bend,
// else its two halves.
bool pieceValid(const DoubleIntegratorValidityChecker& checker, const double* a, const double* b, double s0, double h,
                const ChordBend& bend, const MotionStateAt& stateAt, int halvings) {
  const double margin = bend.accel * h * h / 8.0 + bend.offset;
  if (checker.centreSegmentValid(a[0], a[1], b[0], b[1], margin)) return true;
  if (halvings == 0) return false;
  double mid[16];  // a state of either model
  stateAt(s0 + 0.5 * h, mid);
  return pieceValid(checker, a, mid, s0, 0.5 * h, bend, stateAt, halvings - 1) &&
         pieceValid(checker, mid, b, s0 + 0.5 * h, 0.5 * h, bend, stateAt, halvings - 1);
}
}  // namespace

bool centreIntervalValid(const DoubleIntegratorValidityChecker& checker, const double* p0, double r0, const double* p1,
                         double r1, double s0, double dt, double vmax, const ChordBend& bend,
                         const MotionStateAt& stateAt) {
  // The samples' own error (offset, per axis) moves both ends: the radii must cover it too.
  if (r0 + r1 > vmax * dt + 2.0 * std::sqrt(2.0) * bend.offset) return true;
  const double tolerance = chordTolerance(checker.costmap().resolution());
  const int k = std::max(1, static_cast<int>(std::ceil(dt * std::sqrt(bend.accel / (8.0 * tolerance)))));
  const double h = dt / k;
  double a[2] = {p0[0], p0[1]};
  double x[16];  // a state of either model
  for (int j = 1; j <= k; ++j) {
    if (j == k)
      std::copy(p1, p1 + 2, x);
    else
      stateAt(s0 + h * j, x);
    if (!pieceValid(checker, a, x, s0 + h * (j - 1), h, bend, stateAt, kMaxHalvings)) return false;
    a[0] = x[0], a[1] = x[1];
  }
  return true;
}

}  // namespace kinonav
