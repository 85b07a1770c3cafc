#include "kinonav/optimization/FootprintCircles.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

namespace kinonav {

namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// Points on the boundary (dense) and inside (a grid) of the polygon: what the circles must cover.
std::vector<Eigen::Vector2d> coverageSamples(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<Eigen::Vector2d> samples;
  const std::size_t n = polygon.size();
  double perimeter = 0.0;
  for (std::size_t i = 0; i < n; ++i) perimeter += (polygon[(i + 1) % n] - polygon[i]).norm();
  const double step = perimeter / 600.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = polygon[i], b = polygon[(i + 1) % n];
    const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < m; ++k) samples.push_back(a + (b - a) * (double(k) / m));
  }
  Eigen::Vector2d lo = polygon[0], hi = polygon[0];
  for (const auto& v : polygon) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  constexpr int kGrid = 24;
  for (int i = 1; i < kGrid; ++i)
    for (int j = 1; j < kGrid; ++j) {
      const Eigen::Vector2d p(lo.x() + (hi.x() - lo.x()) * i / kGrid, lo.y() + (hi.y() - lo.y()) * j / kGrid);
      bool inside = false;
      pointPolygonDistance(p, polygon, &inside);
      if (inside) samples.push_back(p);
    }
  return samples;
}

// Circles with centres spread along the axis; radii cover the samples nearest to each centre.
std::vector<FootprintCircle> circlesFor(const std::vector<Eigen::Vector2d>& samples, const Eigen::Vector2d& axis,
                                        const Eigen::Vector2d& normal, double sMin, double sMax, int count,
                                        double inset) {
  std::vector<FootprintCircle> circles(count);
  std::vector<double> s(count), t(count, 0.0);
  for (int j = 0; j < count; ++j)
    s[j] = count == 1 ? 0.5 * (sMin + sMax) : (sMin + inset) + (sMax - sMin - 2 * inset) * j / (count - 1);
  // Two rounds: put each centre mid-way across the part of the polygon it covers.
  for (int round = 0; round < 2; ++round) {
    std::vector<double> tLo(count, std::numeric_limits<double>::infinity()), tHi(count, -std::numeric_limits<double>::infinity());
    std::vector<double> radius(count, 0.0);
    for (const auto& p : samples) {
      const double ps = p.dot(axis), pt = p.dot(normal);
      int best = 0;
      double bestD = std::numeric_limits<double>::infinity();
      for (int j = 0; j < count; ++j) {
        const double d = std::hypot(ps - s[j], pt - t[j]);
        if (d < bestD) bestD = d, best = j;
      }
      tLo[best] = std::min(tLo[best], pt);
      tHi[best] = std::max(tHi[best], pt);
      radius[best] = std::max(radius[best], bestD);
    }
    for (int j = 0; j < count; ++j) {
      if (round == 0 && std::isfinite(tLo[j])) t[j] = 0.5 * (tLo[j] + tHi[j]);
      circles[j].centre = s[j] * axis + t[j] * normal;
      circles[j].radius = radius[j];
    }
  }
  return circles;
}

}  // namespace

double pointPolygonDistance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon, bool* inside) {
  double best = std::numeric_limits<double>::infinity();
  bool in = false;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[j];
    best = std::min(best, segmentDistance(p, a, b));
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  if (inside) *inside = in;
  return best;
}

double footprintCoverExcess(const std::vector<Eigen::Vector2d>& polygon, const std::vector<FootprintCircle>& circles) {
  if (polygon.size() < 3) return 0.0;
  double excess = 0.0;
  constexpr int kRim = 180;
  for (const auto& c : circles)
    for (int k = 0; k < kRim; ++k) {
      const double a = 2.0 * M_PI * k / kRim;
      const Eigen::Vector2d p = c.centre + c.radius * Eigen::Vector2d(std::cos(a), std::sin(a));
      bool inside = false;
      const double d = pointPolygonDistance(p, polygon, &inside);
      if (!inside) excess = std::max(excess, d);
    }
  return excess;
}

std::vector<FootprintCircle> coverFootprint(const RobotModel& robot, int count) {
  if (robot.footprint.size() < 3) return {FootprintCircle{Eigen::Vector2d::Zero(), robot.footprint_radius}};
  // The search takes milliseconds; optimizers are built per robot, often for the same footprint.
  static std::mutex mutex;
  static std::map<std::pair<std::vector<std::pair<double, double>>, int>, std::vector<FootprintCircle>> cache;
  std::vector<std::pair<double, double>> key;
  for (const auto& v : robot.footprint) key.emplace_back(v.x(), v.y());
  {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find({key, count});
    if (it != cache.end()) return it->second;
  }
  const std::vector<Eigen::Vector2d>& polygon = robot.footprint;
  const std::vector<Eigen::Vector2d> samples = coverageSamples(polygon);

  // Long axis: principal direction of the covered points.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : samples) mean += p;
  mean /= double(samples.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : samples) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  Eigen::Vector2d axis = eig.eigenvectors().col(1).normalized();
  if (axis.x() < 0.0) axis = -axis;
  const Eigen::Vector2d normal(-axis.y(), axis.x());
  double sMin = std::numeric_limits<double>::infinity(), sMax = -sMin;
  for (const auto& p : samples) {
    sMin = std::min(sMin, p.dot(axis));
    sMax = std::max(sMax, p.dot(axis));
  }
  const double length = sMax - sMin;

  constexpr double kCostPerCircle = 0.01;  // [m] of overshoot one more circle must save
  std::vector<FootprintCircle> best;
  double bestScore = std::numeric_limits<double>::infinity();
  const int kFrom = count > 0 ? count : 1, kTo = count > 0 ? count : 6;
  for (int k = kFrom; k <= kTo; ++k) {
    const int insets = k == 1 ? 1 : 24;
    for (int i = 0; i < insets; ++i) {
      const double inset = 0.5 * length * i / insets;
      std::vector<FootprintCircle> circles = circlesFor(samples, axis, normal, sMin, sMax, k, inset);
      const double score = footprintCoverExcess(polygon, circles) + kCostPerCircle * k;
      if (score < bestScore) bestScore = score, best = std::move(circles);
    }
  }
  std::lock_guard<std::mutex> lock(mutex);
  cache[{key, count}] = best;
  return best;
}

}  // namespace kinonav
