#include "kinonav/planning/PrimitiveLattice.h"

#include <algorithm>
#include <cstddef>

namespace kinonav {

std::vector<double> latticeAxis(double lo, double hi, unsigned int mu, double& step) {
  std::vector<double> axis;
  if (lo <= 0.0 && hi >= 0.0) {
    for (unsigned int k = mu; k >= 1; --k) axis.push_back(lo * k / mu);
    axis.push_back(0.0);
    for (unsigned int k = 1; k <= mu; ++k) axis.push_back(hi * k / mu);
    step = std::max(-lo, hi) / mu;
  } else {
    for (unsigned int k = 0; k <= 2 * mu; ++k) axis.push_back(lo + (hi - lo) * k / (2.0 * mu));
    step = (hi - lo) / (2.0 * mu);
  }
  axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
  return axis;
}

std::vector<double> latticeProduct(const std::vector<std::vector<double>>& axes) {
  const std::size_t n = axes.size();
  std::vector<double> out;
  std::vector<std::size_t> digit(n, 0);
  while (true) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(axes[i][digit[i]]);
    std::size_t i = 0;
    while (i < n && ++digit[i] == axes[i].size()) digit[i++] = 0;
    if (i == n) break;
  }
  return out;
}

std::vector<double> boxLattice(const std::vector<double>& low, const std::vector<double>& high, unsigned int mu,
                               std::vector<double>& step) {
  std::vector<std::vector<double>> axes(low.size());
  step.assign(low.size(), 0.0);
  for (std::size_t i = 0; i < low.size(); ++i) axes[i] = latticeAxis(low[i], high[i], mu, step[i]);
  return latticeProduct(axes);
}

}  // namespace kinonav
