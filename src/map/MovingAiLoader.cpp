// MovingAI grid benchmark maps (https://movingai.com/benchmarks/formats.html):
//   type octile / height H / width W / map / H rows of W characters, row 0 the top of the map.

#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"
#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/MapIO.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace kinonav {

namespace {

std::string lineName(std::size_t index) { return "line " + std::to_string(index + 1); }

bool parseDimension(const std::string& text, int& value) {
  if (text.empty() || text.size() > 7) return false;
  for (const char c : text)
    if (c < '0' || c > '9') return false;
  value = std::stoi(text);
  return value > 0;
}

bool isBlank(const std::string& s) { return s.find_first_not_of(" \t") == std::string::npos; }

}  // namespace

OccupancyGrid loadMovingAiMap(const std::string& path, double resolution) {
  // The resolution is not in the file (the caller's option, 1 m by default) but it makes the extent.
  if (const auto problem = checkResolution(resolution)) throw InputError(path, problem->field, problem->message);
  requireFileSizeWithin(path, InputLimits::current().max_file_bytes, "KINONAV_MAX_FILE_BYTES");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();  // files written on Windows
    lines.push_back(std::move(line));
  }
  if (lines.empty()) throw InputError(path, "", "file is empty");

  auto fail = [&](const std::string& field, std::size_t line, const std::string& problem) -> void {
    throw InputError(path, field, lineName(line) + ": " + problem);
  };
  auto split = [](const std::string& line, std::string& key, std::string& value) {
    std::istringstream is(line);
    std::string extra;
    is >> key >> value;
    return !(is >> extra);
  };

  // Header: "type octile", then "height H" and "width W" (either order), then "map".
  std::size_t i = 0;
  std::string key, value;
  if (!split(lines[0], key, value) || key != "type")
    fail("type", 0, "expected 'type octile', got '" + lines[0] + "'");
  if (value != "octile") fail("type", 0, "only 'octile' maps are supported, got '" + value + "'");
  int width = 0, height = 0;
  for (i = 1; i < lines.size() && lines[i] != "map"; ++i) {
    if (!split(lines[i], key, value) || (key != "height" && key != "width"))
      fail("", i, "expected 'height H', 'width W' or 'map', got '" + lines[i] + "'");
    int& target = key == "height" ? height : width;
    if (target != 0) fail(key, i, "given twice");
    if (!parseDimension(value, target)) fail(key, i, "expected a positive integer, got '" + value + "'");
  }
  if (i >= lines.size()) throw InputError(path, "map", "the 'map' line that starts the grid is missing");
  if (height == 0) fail("height", i, "missing before 'map'");
  if (width == 0) fail("width", i, "missing before 'map'");
  const std::size_t firstRow = i + 1;
  if (const std::string problem = mapCellBudgetProblem(width, height, "header: map"); !problem.empty())
    throw InputError(path, "", problem);
  if (const auto problem = checkGridGeometry(width, height, resolution, 0.0, 0.0))
    throw InputError(path, problem->field, problem->message);

  OccupancyGrid grid(width, height, resolution, 0.0, 0.0, CellState::Free);
  grid.source = path;
  for (int row = 0; row < height; ++row) {
    const std::size_t li = firstRow + row;
    if (li >= lines.size())
      fail("map", li, "truncated: expected " + std::to_string(height) + " rows, got " + std::to_string(row));
    const std::string& text = lines[li];
    if (text.size() != static_cast<std::size_t>(width))
      fail("map", li, "expected " + std::to_string(width) + " characters, got " + std::to_string(text.size()));
    const int cy = height - 1 - row;  // row 0 is the top of the map
    for (int col = 0; col < width; ++col) {
      const char c = text[col];
      CellState s;
      switch (c) {
        case '.': case 'G': case 'S': s = CellState::Free; break;
        case '@': case 'O': case 'T': case 'W': s = CellState::Occupied; break;
        default: {
          const std::string shown = (c >= 32 && c < 127) ? std::string(1, c) : "\\x" + std::to_string(int(static_cast<unsigned char>(c)));
          fail("map", li, "column " + std::to_string(col + 1) + ": unexpected character '" + shown +
                              "' (expected . G S free or @ O T W blocked)");
          s = CellState::Occupied;
        }
      }
      grid.set(col, cy, s);
    }
  }
  for (std::size_t li = firstRow + height; li < lines.size(); ++li)
    if (!isBlank(lines[li])) fail("map", li, "extra data after the " + std::to_string(height) + " rows");
  return grid;
}

}  // namespace kinonav
