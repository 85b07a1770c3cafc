#pragma once
/// \file
/// Seeded random start/goal pairs that can reach each other on a costmap: traversable cells
/// (cost below the planners' threshold) labelled by 4-connected flood fill, pairs drawn from the
/// same component.

#include "kinonav/benchmarking/BenchmarkConfig.h"
#include "kinonav/map/Costmap.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace kinonav {

class FootprintChecker;

/// Connected components of the cells whose cost is below a threshold. 4-connectivity is the
/// conservative choice: it gives the same components as 8-connected moves that do not cut corners
/// (GridAStar's), and a continuous path between 4-adjacent cell centres stays inside the two cells.
class TraversableComponents {
public:
  TraversableComponents(const Costmap& costmap, std::uint8_t costThreshold);

  /// Component of cell (cx, cy), -1 when not traversable or outside the grid.
  int label(int cx, int cy) const;
  /// Component of the cell containing world point (x, y), -1 when none.
  int labelAt(double x, double y) const;
  int count() const { return count_; }
  bool connected(double ax, double ay, double bx, double by) const {
    const int a = labelAt(ax, ay);
    return a >= 0 && a == labelAt(bx, by);
  }

private:
  const Costmap* costmap_;
  int width_ = 0, height_ = 0, count_ = 0;
  std::vector<int> labels_;
};

/// Draws \p spec.count pairs with the spec's seed (a 64-bit Mersenne twister: the same pairs on
/// every machine): start and goal at cell centres of one component, each with cost below
/// \p costThreshold and costmap distance >= min_clearance, straight-line distance within
/// [min_distance, max_distance], yaw uniform in [-pi, pi); with \p footprint, both poses must also
/// be footprint-free at their yaw. Throws InputError naming \p source and \p field when the
/// pairs cannot be found (after 2000 attempts per pair).
std::vector<std::pair<PlanarPose, PlanarPose>> sampleReachablePairs(const Costmap& costmap,
                                                                   const TraversableComponents& components,
                                                                   const RandomQueries& spec,
                                                                   std::uint8_t costThreshold,
                                                                   const FootprintChecker* footprint,
                                                                   const std::string& source,
                                                                   const std::string& field);

}  // namespace kinonav
