#include "kinonav/optimization/BandMerge.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {
/// Largest |w''(u)| of the smoothstep w(u) = 1 - 3u^2 + 2u^3 (at u = 0 and u = 1).
constexpr double kPeakCurvature = 6.0;
}  // namespace

double mergeLength(double speed, double offset, double lateralAcceleration, double minLength, double maxLength) {
  double length = minLength;
  if (lateralAcceleration > 0.0 && speed > 0.0 && offset > 0.0)
    length = speed * std::sqrt(kPeakCurvature * offset / lateralAcceleration);
  return std::clamp(length, minLength, std::max(minLength, maxLength));
}

std::vector<double> mergeWeights(const std::vector<Eigen::Vector2d>& path, double length) {
  std::vector<double> w(path.size(), 0.0);
  if (path.empty()) return w;
  w[0] = 1.0;
  double along = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    along += (path[i] - path[i - 1]).norm();
    if (!(length > 0.0) || along >= length) break;
    const double u = along / length;
    w[i] = 1.0 - u * u * (3.0 - 2.0 * u);
  }
  return w;
}

}  // namespace kinonav
