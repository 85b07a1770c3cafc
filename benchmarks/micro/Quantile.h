#pragma once
// The order statistic the micro benchmarks report their medians and p95s with.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace kinonav::bench {

/// The q-quantile of v, interpolated between order statistics (0 for an empty v).
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  return i + 1 < v.size() ? v[i] + (pos - i) * (v[i + 1] - v[i]) : v[i];
}

}  // namespace kinonav::bench
