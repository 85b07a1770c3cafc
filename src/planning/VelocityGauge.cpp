#include "kinonav/planning/VelocityGauge.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

namespace {
constexpr double kTolerance = 1e-9;
constexpr double kSqrt2 = 1.4142135623730951;

double cross(const std::array<double, 2>& o, const std::array<double, 2>& a, const std::array<double, 2>& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}
}  // namespace

VelocityGauge::VelocityGauge(const std::vector<std::array<double, 2>>& velocities) {
  // Andrew's monotone chain, collinear points dropped.
  std::vector<std::array<double, 2>> p = velocities;
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() >= 3) {
    std::vector<std::array<double, 2>> h(2 * p.size());
    std::size_t k = 0;
    for (const auto& q : p) {
      while (k >= 2 && cross(h[k - 2], h[k - 1], q) <= 0.0) --k;
      h[k++] = q;
    }
    for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
      while (k >= lower && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
      h[k++] = p[i];
    }
    h.resize(k - 1);
    hull_ = std::move(h);
  }
  for (std::size_t i = 0; i < hull_.size(); ++i) {
    const auto& a = hull_[i];
    const auto& b = hull_[(i + 1) % hull_.size()];
    const double nx = b[1] - a[1], ny = a[0] - b[0];  // outward for a counter-clockwise hull
    const double c = nx * a[0] + ny * a[1];
    if (!(c > kTolerance * std::hypot(nx, ny)))
      throw std::invalid_argument("VelocityGauge: the velocity set must contain the origin strictly inside its hull");
    edges_.push_back({nx, ny, c});
  }
  if (edges_.empty())
    throw std::invalid_argument("VelocityGauge: the velocity set must contain the origin strictly inside its hull");
}

double VelocityGauge::time(double dx, double dy) const {
  double t = 0.0;
  for (const auto& e : edges_) t = std::max(t, (e[0] * dx + e[1] * dy) / e[2]);
  return t;
}

GridGauge VelocityGauge::gridGauge() const {
  GridGauge g;
  g.axisTime = std::min({time(1, 0), time(-1, 0), time(0, 1), time(0, -1)});
  g.diagonalTime = std::min({time(1, 1), time(-1, 1), time(1, -1), time(-1, -1)}) / kSqrt2;
  // The grid's cost of a unit displacement u (axis and diagonal steps; the cheaper decomposition).
  const auto grid = [&g](double ux, double uy) {
    const double a = std::fabs(ux), b = std::fabs(uy);
    return g.axisTime * (std::max(a, b) - std::min(a, b)) + g.diagonalTime * kSqrt2 * std::min(a, b);
  };
  // Both are linear between the grid's directions and between the hull's vertex directions, so
  // their ratio is monotone on each piece: its largest value is at one of those directions.
  std::vector<std::array<double, 2>> directions = hull_;
  for (int k = 0; k < 8; ++k) directions.push_back({std::cos(k * M_PI / 4), std::sin(k * M_PI / 4)});
  for (const auto& d : directions) {
    const double n = std::hypot(d[0], d[1]);
    g.gridRatio = std::max(g.gridRatio, grid(d[0] / n, d[1] / n) / time(d[0] / n, d[1] / n));
  }
  // gamma per metre is largest along an edge's normal, where it is |n| / c.
  for (const auto& e : edges_) g.maxTime = std::max(g.maxTime, std::hypot(e[0], e[1]) / e[2]);
  return g;
}

std::vector<std::array<double, 2>> latticeVelocities(const std::array<double, 2>& v0, const std::array<double, 2>& step,
                                                     const std::array<double, 2>& low,
                                                     const std::array<double, 2>& high, double maxSpeed,
                                                     std::size_t maxCount) {
  std::vector<std::array<double, 2>> out;
  if (!(step[0] > 0.0) || !(step[1] > 0.0)) return out;
  int lo[2], hi[2];
  for (int a = 0; a < 2; ++a) {
    lo[a] = static_cast<int>(std::ceil((low[a] - kTolerance - v0[a]) / step[a]));
    hi[a] = static_cast<int>(std::floor((high[a] + kTolerance - v0[a]) / step[a]));
  }
  if (hi[0] < lo[0] || hi[1] < lo[1]) return out;
  if (static_cast<double>(hi[0] - lo[0] + 1) * (hi[1] - lo[1] + 1) > static_cast<double>(maxCount)) return out;
  for (int i = lo[0]; i <= hi[0]; ++i)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const double vx = v0[0] + i * step[0], vy = v0[1] + j * step[1];
      if (maxSpeed > 0.0 && std::hypot(vx, vy) > maxSpeed + kTolerance) continue;
      out.push_back({vx, vy});
    }
  return out;
}

}  // namespace kinonav
