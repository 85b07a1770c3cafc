#include "kinonav/collision/OccupiedRectangles.h"

#include <map>
#include <utility>

namespace kinonav {

std::vector<CellRect> occupiedRectangles(const OccupancyGrid& grid, bool unknownIsObstacle) {
  auto obstacle = [&](int cx, int cy) {
    const CellState s = grid.at(cx, cy);
    return s == CellState::Occupied || (unknownIsObstacle && s == CellState::Unknown);
  };
  std::vector<CellRect> done;
  // Rectangles still growing upwards, by their column span [x0, x1): index into `done`.
  std::map<std::pair<int, int>, std::size_t> open, next;
  for (int cy = 0; cy < grid.height(); ++cy) {
    next.clear();
    for (int cx = 0; cx < grid.width();) {
      if (!obstacle(cx, cy)) {
        ++cx;
        continue;
      }
      const int x0 = cx;
      while (cx < grid.width() && obstacle(cx, cy)) ++cx;
      const auto span = std::make_pair(x0, cx);
      const auto it = open.find(span);
      if (it != open.end()) {
        done[it->second].y1 = cy + 1;
        next.emplace(span, it->second);
      } else {
        done.push_back({x0, cy, cx, cy + 1});
        next.emplace(span, done.size() - 1);
      }
    }
    open.swap(next);
  }
  return done;
}

}  // namespace kinonav
