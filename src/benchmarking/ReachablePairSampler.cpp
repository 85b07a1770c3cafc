#include "kinonav/benchmarking/ReachablePairSampler.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/InputError.h"

#include <cmath>
#include <random>

namespace kinonav {

TraversableComponents::TraversableComponents(const Costmap& costmap, std::uint8_t costThreshold)
    : costmap_(&costmap), width_(costmap.grid().width()), height_(costmap.grid().height()) {
  labels_.assign(static_cast<std::size_t>(width_) * height_, -1);
  std::vector<int> stack;
  for (int start = 0; start < width_ * height_; ++start) {
    if (labels_[start] != -1 || costmap.cellCost(start % width_, start / width_) >= costThreshold) continue;
    const int label = count_++;
    labels_[start] = label;
    stack.assign(1, start);
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      const int cx = c % width_, cy = c / width_;
      const int nx[4] = {cx + 1, cx - 1, cx, cx};
      const int ny[4] = {cy, cy, cy + 1, cy - 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= width_ || ny[k] >= height_) continue;
        const int n = ny[k] * width_ + nx[k];
        if (labels_[n] != -1 || costmap.cellCost(nx[k], ny[k]) >= costThreshold) continue;
        labels_[n] = label;
        stack.push_back(n);
      }
    }
  }
}

int TraversableComponents::label(int cx, int cy) const {
  if (cx < 0 || cy < 0 || cx >= width_ || cy >= height_) return -1;
  return labels_[static_cast<std::size_t>(cy) * width_ + cx];
}

int TraversableComponents::labelAt(double x, double y) const {
  int cx = 0, cy = 0;
  if (!costmap_->grid().worldToCell(x, y, cx, cy)) return -1;
  return label(cx, cy);
}

std::vector<std::pair<PlanarPose, PlanarPose>> sampleReachablePairs(const Costmap& costmap,
                                                                   const TraversableComponents& components,
                                                                   const RandomQueries& spec,
                                                                   std::uint8_t costThreshold,
                                                                   const FootprintChecker* footprint,
                                                                   const std::string& source,
                                                                   const std::string& field) {
  const OccupancyGrid& grid = costmap.grid();
  // Candidate cells: traversable with enough clearance at the centre.
  std::vector<int> candidates;
  for (int cy = 0; cy < grid.height(); ++cy)
    for (int cx = 0; cx < grid.width(); ++cx) {
      if (components.label(cx, cy) < 0 || costmap.cellCost(cx, cy) >= costThreshold) continue;
      const Eigen::Vector2d c = grid.cellCenter(cx, cy);
      if (costmap.distance(c.x(), c.y()) < spec.min_clearance) continue;
      candidates.push_back(cy * grid.width() + cx);
    }
  if (candidates.empty())
    throw InputError(source, field + ".random",
                     "no traversable cell (cost below " + std::to_string(costThreshold) + ", clearance >= " +
                         std::to_string(spec.min_clearance) + " m) on the map");

  std::mt19937_64 rng(spec.seed);
  const auto pick = [&]() -> int { return candidates[static_cast<std::size_t>(rng() % candidates.size())]; };
  const auto yaw = [&]() { return -M_PI + 2.0 * M_PI * (static_cast<double>(rng() >> 11) * 0x1.0p-53); };
  const auto pose = [&](int cell, double theta) {
    const Eigen::Vector2d c = grid.cellCenter(cell % grid.width(), cell / grid.width());
    PlanarPose p;
    p.x = c.x();
    p.y = c.y();
    p.yaw = theta;
    return p;
  };

  std::vector<std::pair<PlanarPose, PlanarPose>> pairs;
  const std::size_t maxAttempts = 2000 * static_cast<std::size_t>(spec.count);
  std::size_t attempts = 0;
  while (pairs.size() < static_cast<std::size_t>(spec.count) && attempts < maxAttempts) {
    ++attempts;
    const int a = pick(), b = pick();
    const PlanarPose start = pose(a, yaw()), goal = pose(b, yaw());
    if (a == b || components.label(a % grid.width(), a / grid.width()) !=
                      components.label(b % grid.width(), b / grid.width()))
      continue;
    const double d = std::hypot(goal.x - start.x, goal.y - start.y);
    if (d < spec.min_distance || (spec.max_distance > 0.0 && d > spec.max_distance)) continue;
    if (footprint != nullptr &&
        (footprint->inCollision(start.x, start.y, start.yaw) || footprint->inCollision(goal.x, goal.y, goal.yaw)))
      continue;
    pairs.emplace_back(start, goal);
  }
  if (pairs.size() < static_cast<std::size_t>(spec.count))
    throw InputError(source, field + ".random",
                     "found only " + std::to_string(pairs.size()) + " of " + std::to_string(spec.count) +
                         " reachable pairs in " + std::to_string(attempts) +
                         " attempts (distance in [" + std::to_string(spec.min_distance) + ", " +
                         (spec.max_distance > 0.0 ? std::to_string(spec.max_distance) : std::string("inf")) +
                         "] m, clearance >= " + std::to_string(spec.min_clearance) + " m); relax the bounds");
  return pairs;
}

}  // namespace kinonav
