#pragma once
/// \file
/// Small angle helpers shared by every layer.

#include <cmath>

namespace kinonav {

/// Wraps \p a into (-pi, pi].
inline double normalizeAngle(double a) {
  // Inside one turn fmod returns its argument exactly: the same value without the libm call.
  if (const double shifted = a + M_PI; shifted > 0.0 && shifted < 2.0 * M_PI) return shifted - M_PI;
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

/// Signed shortest rotation from \p from to \p to, in (-pi, pi].
inline double angleDifference(double to, double from) { return normalizeAngle(to - from); }

}  // namespace kinonav
