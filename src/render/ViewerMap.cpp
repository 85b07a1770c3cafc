#include "kinonav/render/ViewerMap.h"

#include <nlohmann/json.hpp>

namespace kinonav {

std::uint8_t viewerCostLevel(std::uint8_t cost) {
  if (cost == 0 || cost >= 253) return cost;
  const int level = (cost / 16) * 16;
  return static_cast<std::uint8_t>(level == 0 ? 1 : level);
}

std::vector<int> runLengthEncode(const std::vector<std::uint8_t>& values) {
  std::vector<int> out;
  for (std::size_t i = 0; i < values.size();) {
    std::size_t j = i + 1;
    while (j < values.size() && values[j] == values[i]) ++j;
    out.push_back(values[i]);
    out.push_back(static_cast<int>(j - i));
    i = j;
  }
  return out;
}

std::string viewerMapJson(const Costmap& costmap) {
  const OccupancyGrid& grid = costmap.grid();
  std::vector<std::uint8_t> levels;
  levels.reserve(static_cast<std::size_t>(grid.width()) * static_cast<std::size_t>(grid.height()));
  for (int cy = 0; cy < grid.height(); ++cy)
    for (int cx = 0; cx < grid.width(); ++cx) levels.push_back(viewerCostLevel(costmap.cellCost(cx, cy)));
  nlohmann::json j;
  j["width"] = grid.width();
  j["height"] = grid.height();
  j["resolution"] = grid.resolution();
  j["origin"] = {grid.originX(), grid.originY()};
  j["rle"] = runLengthEncode(levels);
  return j.dump();
}

}  // namespace kinonav
