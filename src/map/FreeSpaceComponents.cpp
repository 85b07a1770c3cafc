#include "kinonav/map/FreeSpaceComponents.h"

namespace kinonav {

FreeSpaceComponents::FreeSpaceComponents(const OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()), labels_(static_cast<std::size_t>(width_) * height_, -1) {
  std::vector<std::size_t> stack;
  for (std::size_t start = 0; start < labels_.size(); ++start) {
    if (labels_[start] >= 0 || grid.cells()[start] != CellState::Free) continue;
    const int label = count();
    std::size_t size = 0;
    labels_[start] = label;
    stack.push_back(start);
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++size;
      const int cx = static_cast<int>(i % width_), cy = static_cast<int>(i / width_);
      const int nx[4] = {cx - 1, cx + 1, cx, cx};
      const int ny[4] = {cy, cy, cy - 1, cy + 1};
      for (int k = 0; k < 4; ++k) {
        if (!grid.inside(nx[k], ny[k])) continue;
        const std::size_t j = static_cast<std::size_t>(ny[k]) * width_ + nx[k];
        if (labels_[j] < 0 && grid.cells()[j] == CellState::Free) {
          labels_[j] = label;
          stack.push_back(j);
        }
      }
    }
    sizes_.push_back(size);
  }
}

int FreeSpaceComponents::largest() const {
  int best = -1;
  for (int i = 0; i < count(); ++i)
    if (best < 0 || sizes_[static_cast<std::size_t>(i)] > sizes_[static_cast<std::size_t>(best)]) best = i;
  return best;
}

}  // namespace kinonav
