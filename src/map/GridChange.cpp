#include "kinonav/map/GridChange.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace kinonav {

CellBox CellBox::clipped(int width, int height) const {
  return {std::max(x0, 0), std::max(y0, 0), std::min(x1, width - 1), std::min(y1, height - 1)};
}

CellBox CellBox::united(const CellBox& o) const {
  if (empty()) return o;
  if (o.empty()) return *this;
  return {std::min(x0, o.x0), std::min(y0, o.y0), std::max(x1, o.x1), std::max(y1, o.y1)};
}

int CellBox::gap(const CellBox& o) const {
  const int gx = std::max({0, o.x0 - x1 - 1, x0 - o.x1 - 1});
  const int gy = std::max({0, o.y0 - y1 - 1, y0 - o.y1 - 1});
  return std::max(gx, gy);
}

std::vector<CellBox> changedCellBoxes(const OccupancyGrid& before, const OccupancyGrid& after, int mergeGap) {
  if (before.width() != after.width() || before.height() != after.height())
    throw std::invalid_argument("changedCellBoxes: the grids differ in size");
  const int w = after.width(), h = after.height();
  const CellState* a = before.cells().data();
  const CellState* b = after.cells().data();
  std::vector<CellBox> boxes;
  for (int cy = 0; cy < h; ++cy) {
    const std::size_t row = static_cast<std::size_t>(cy) * w;
    if (std::memcmp(a + row, b + row, static_cast<std::size_t>(w) * sizeof(CellState)) == 0) continue;  // most rows do not change
    for (int cx = 0; cx < w; ++cx) {
      if (a[row + cx] == b[row + cx]) continue;
      const CellBox cell{cx, cy, cx, cy};
      auto near = std::find_if(boxes.begin(), boxes.end(), [&](const CellBox& box) { return box.gap(cell) <= mergeGap; });
      if (near != boxes.end())
        *near = near->united(cell);
      else
        boxes.push_back(cell);
    }
  }
  // Growing boxes may have brought two of them within the gap.
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size() && !merged; ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j)
        if (boxes[i].gap(boxes[j]) <= mergeGap) {
          boxes[i] = boxes[i].united(boxes[j]);
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          break;
        }
  }
  return boxes;
}

void mergeWhereCheaper(std::vector<CellBox>& boxes, int margin) {
  boxes.erase(std::remove_if(boxes.begin(), boxes.end(), [](const CellBox& b) { return b.empty(); }), boxes.end());
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const CellBox both = boxes[i].united(boxes[j]);
        if (both.grown(margin).area() <= boxes[i].grown(margin).area() + boxes[j].grown(margin).area()) {
          boxes[i] = both;
          boxes.erase(boxes.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
          --j;
        }
      }
  }
}

}  // namespace kinonav
