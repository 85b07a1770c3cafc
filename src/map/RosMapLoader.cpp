// ROS map_server maps: a YAML description plus a PGM or PNG picture.
//
// Pixels are read exactly as Nav2's map_server (nav2_map_server/src/map_io.cpp) reads them:
//   shade = mean of R, G, B (a gray pixel counts three times), with the alpha channel (255 =
//           opaque) averaged in as a fourth channel in trinary mode only; shade in [0, 1];
//   p     = negate ? shade : 1 - shade                      (how occupied, before thresholds)
//   trinary: p > occupied_thresh -> occupied, p < free_thresh -> free, else unknown.
//   scale:   a pixel that is not fully opaque -> unknown, p > occupied_thresh -> occupied,
//            p < free_thresh -> free, else the value rint(100 (p - free) / (occupied - free)).
//   raw:     the value round(255 shade) itself (negate and alpha ignored), unknown outside 0..100.
// Our grid has three states, so scale's and raw's 0..100 values are read the way Nav2's static
// layer reads them with its defaults (trinary_costmap, lethal_cost_threshold 100): 100 ->
// occupied, -1 -> unknown, anything else -> free.

#include "RasterImage.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/NumberText.h"
#include "kinonav/common/YamlFields.h"
#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/MapIO.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace kinonav {

namespace {

enum class MapMode { Trinary, Scale, Raw };

struct RosMapDescription {
  std::string imagePath;
  double resolution = 0.0;
  double originX = 0.0, originY = 0.0;
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  MapMode mode = MapMode::Trinary;
};

constexpr int kOccupancyUnknown = -1;

bool parseNegate(const YamlFields& f) {
  const YAML::Node n = f.node()["negate"];
  if (!f.has("negate")) f.fail("negate", "missing (expected 0 or 1)");
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "0" || s == "false" || s == "False" || s == "FALSE") return false;
    if (s == "1" || s == "true" || s == "True" || s == "TRUE") return true;
  }
  f.fail("negate", "expected 0 or 1, got " + (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a non-scalar")));
}

RosMapDescription readDescription(const std::string& yamlPath) {
  const YamlFields f(loadYamlFile(yamlPath), yamlPath);
  // map_type is written by some map generators (e.g. Nav2's test maps); only "occupancy" makes sense here.
  f.rejectUnknownKeys({"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode", "map_type"});
  RosMapDescription d;

  const std::string image = f.requireString("image");
  if (image.empty()) f.fail("image", "is empty");
  namespace fs = std::filesystem;
  const fs::path imagePath(image);
  d.imagePath = imagePath.is_absolute() ? image : (fs::path(yamlPath).parent_path() / imagePath).string();

  d.resolution = f.requirePositive("resolution");
  if (const auto problem = checkResolution(d.resolution)) f.fail(problem->field, problem->message);
  const std::vector<double> origin = f.requireDoubleList("origin", 3, 3);
  d.originX = origin[0];
  d.originY = origin[1];
  if (const auto problem = checkOrigin(d.originX, d.originY)) f.fail(problem->field, problem->message);
  if (std::fabs(origin[2]) > 1e-9) {
    std::ostringstream os;
    os << "yaw " << origin[2] << " rad is not zero: rotated maps are not supported (rotate the image instead)";
    f.fail("origin", os.str());
  }
  d.negate = parseNegate(f);
  d.occupiedThresh = f.requireDouble("occupied_thresh");
  d.freeThresh = f.requireDouble("free_thresh");
  auto show = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  if (d.occupiedThresh < 0.0 || d.occupiedThresh > 1.0)
    f.fail("occupied_thresh", "must be between 0 and 1, got " + show(d.occupiedThresh));
  if (d.freeThresh < 0.0 || d.freeThresh > 1.0)
    f.fail("free_thresh", "must be between 0 and 1, got " + show(d.freeThresh));
  if (!(d.freeThresh < d.occupiedThresh))
    f.fail("free_thresh", "must be below occupied_thresh (" + show(d.occupiedThresh) + "), got " + show(d.freeThresh));

  const std::string mode = f.optionalString("mode", "trinary");
  if (mode == "trinary") d.mode = MapMode::Trinary;
  else if (mode == "scale") d.mode = MapMode::Scale;
  else if (mode == "raw") d.mode = MapMode::Raw;
  else f.fail("mode", "expected trinary, scale or raw, got '" + mode + "'");

  if (f.has("map_type")) {
    const std::string type = f.requireString("map_type");
    if (type != "occupancy") f.fail("map_type", "only 'occupancy' maps are supported, got '" + type + "'");
  }
  return d;
}

/// map_server's occupancy value of one pixel: 0..100, or -1 unknown.
int occupancyValue(const detail::RasterImage& img, const std::uint16_t* px, const RosMapDescription& d) {
  const bool alpha = img.hasAlpha();
  const int colorChannels = alpha ? img.channels - 1 : img.channels;
  double sum;
  double count = 3.0;
  if (colorChannels == 1) sum = 3.0 * px[0];  // gray: R = G = B
  else sum = double(px[0]) + px[1] + px[2];
  if (d.mode == MapMode::Trinary && alpha) {
    sum += px[img.channels - 1];
    count = 4.0;
  }
  const double shade = sum / count / img.maxval;
  const double p = d.negate ? shade : 1.0 - shade;
  switch (d.mode) {
    case MapMode::Trinary:
      if (d.occupiedThresh < p) return 100;
      if (p < d.freeThresh) return 0;
      return kOccupancyUnknown;
    case MapMode::Scale:
      if (alpha && px[img.channels - 1] != img.maxval) return kOccupancyUnknown;
      if (d.occupiedThresh < p) return 100;
      if (p < d.freeThresh) return 0;
      return static_cast<int>(std::rint((p - d.freeThresh) / (d.occupiedThresh - d.freeThresh) * 100.0));
    case MapMode::Raw: {
      const double value = std::round(shade * 255.0);
      return (value >= 0.0 && value <= 100.0) ? static_cast<int>(value) : kOccupancyUnknown;
    }
  }
  return kOccupancyUnknown;
}

CellState toCellState(int occupancy) {
  if (occupancy == kOccupancyUnknown) return CellState::Unknown;
  return occupancy >= 100 ? CellState::Occupied : CellState::Free;
}

std::string yamlQuoted(const std::string& s) {
  bool plain = !s.empty();
  for (const char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-' || c == '/')) plain = false;
  if (plain && s[0] != '-' && s[0] != '.') return s;
  std::string out = "'";
  for (const char c : s) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

bool hasYamlExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".yaml" || ext == ".yml";
}

}  // namespace

OccupancyGrid loadRosMap(const std::string& yamlPath) {
  const RosMapDescription d = readDescription(yamlPath);
  detail::RasterImage img;
  try {
    img = detail::readRasterImage(d.imagePath);
  } catch (const InputError& e) {
    throw InputError(yamlPath, "image", e.what());
  }
  if (const auto problem = checkGridGeometry(img.width, img.height, d.resolution, d.originX, d.originY))
    throw InputError(yamlPath, "resolution", "image " + problem->field + ": " + problem->message);
  OccupancyGrid grid(img.width, img.height, d.resolution, d.originX, d.originY, CellState::Unknown);
  grid.source = yamlPath;
  for (int row = 0; row < img.height; ++row) {
    const int cy = img.height - 1 - row;  // image row 0 is the top of the map
    for (int col = 0; col < img.width; ++col) grid.set(col, cy, toCellState(occupancyValue(img, img.pixel(col, row), d)));
  }
  return grid;
}

void saveRosMap(const OccupancyGrid& grid, const std::string& yamlPath, const std::string& comment) {
  namespace fs = std::filesystem;
  if (!hasYamlExtension(yamlPath)) throw InputError(yamlPath, "", "map file name must end in .yaml or .yml");
  if (grid.width() <= 0 || grid.height() <= 0) throw InputError(yamlPath, "", "cannot save an empty grid");
  const fs::path imagePath = fs::path(yamlPath).replace_extension(".pgm");

  // map_saver's trinary values: 0 occupied, 254 free, 205 unknown. With the thresholds below they
  // read back unchanged (205 -> p = 0.196078... lies between free_thresh 0.196 and occupied_thresh).
  std::vector<std::uint8_t> gray(static_cast<std::size_t>(grid.width()) * grid.height());
  for (int row = 0; row < grid.height(); ++row) {
    const int cy = grid.height() - 1 - row;
    for (int cx = 0; cx < grid.width(); ++cx) {
      const CellState s = grid.at(cx, cy);
      gray[static_cast<std::size_t>(row) * grid.width() + cx] =
          s == CellState::Occupied ? 0 : (s == CellState::Free ? 254 : 205);
    }
  }
  std::ostringstream yaml;
  std::string pgmComment = "kinonav occupancy grid";
  if (!comment.empty()) {
    std::istringstream lines(comment);
    for (std::string line; std::getline(lines, line);) {
      std::replace(line.begin(), line.end(), '\r', ' ');  // a CR would end the PGM comment early
      yaml << "# " << line << "\n";
      pgmComment += "\n# " + line;
    }
  }
  yaml << "image: " << yamlQuoted(imagePath.filename().string()) << "\n"
       << "mode: trinary\n"
       << "resolution: " << shortestDecimal(grid.resolution()) << "\n"
       << "origin: [" << shortestDecimal(grid.originX()) << ", " << shortestDecimal(grid.originY()) << ", 0]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  try {
    // Image first: a YAML never names a picture that is not there.
    writeFileAtomically(imagePath.string(),
                        detail::encodePgm(grid.width(), grid.height(), gray, pgmComment));
    writeFileAtomically(yamlPath, yaml.str());
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(yamlPath, "", std::string("cannot save map: ") + e.what());
  }
}

}  // namespace kinonav
