// kinonav costmap: builds the Nav2-valued costmap of a map for a robot, prints a summary, answers
// point queries (distance, cost, soft cost F of eq. 15) and draws the costmap.

#include "CommandLine.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/robot/RobotModel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace kinonav::cli {
namespace {

constexpr const char* kDefaultMap = "maps/polygon_world_30m.yaml";
constexpr const char* kDefaultRobot = "robots/jueying_mini.yaml";

// The bundled default map, or else the first map file in maps/ (sorted), or a clear error.
std::string defaultMapPath() {
  namespace fs = std::filesystem;
  const std::string preferred = dataPath(kDefaultMap);
  if (fs::exists(preferred)) return preferred;
  const fs::path dir = fs::path(preferred).parent_path();
  std::vector<std::string> candidates;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml" || ext == ".map")) candidates.push_back(e.path().string());
  }
  if (candidates.empty())
    throw InputError(preferred, "", "default map not found and no other map in " + dir.string() + "; give --map FILE");
  std::sort(candidates.begin(), candidates.end());
  return candidates.front();
}

// Unknown cells are counted as unknown whether the costmap makes them lethal or keeps them 255.
struct CellCounts {
  std::size_t free = 0, inflated = 0, inscribed = 0, lethal = 0, unknown = 0;
};

CellCounts countCells(const Costmap& costmap) {
  CellCounts n;
  for (int cy = 0; cy < costmap.grid().height(); ++cy)
    for (int cx = 0; cx < costmap.grid().width(); ++cx) {
      const std::uint8_t c = costmap.cellCost(cx, cy);
      if (costmap.grid().at(cx, cy) == CellState::Unknown) ++n.unknown;  // lethal or 255, by the parameters
      else if (c == costs::kFree) ++n.free;
      else if (c == costs::kLethal) ++n.lethal;
      else if (c == costs::kInscribed) ++n.inscribed;
      else ++n.inflated;
    }
  return n;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

int run(const std::vector<std::string>& args) {
  CommandLine cl("costmap", "kinonav costmap [--map FILE] [--robot FILE] [--out FILE.png|.svg|.pdf] [--query X,Y] [--json]",
                 "Builds the inflated costmap (Nav2 values: 0 free .. 252 inflated, 253 inscribed, 254 lethal,\n"
                 "255 unknown) of a map for a robot footprint, prints a summary and draws it. --query prints\n"
                 "the distance to the nearest obstacle, the cell cost and the soft cost F (paper eq. 15-16)\n"
                 "at a world point.",
                 {{"map", "FILE", std::string("map file: ROS map_server YAML or MovingAI .map (default ") + kDefaultMap + ")"},
                  {"robot", "FILE", std::string("robot file (default ") + kDefaultRobot + ")"},
                  {"out", "FILE", "write the costmap picture (.png, .svg or .pdf)"},
                  {"query", "X,Y", "report distance, cost and soft_cost at world point (X, Y) [m]"},
                  {"inflation-radius", "M", "l2: inflation radius [m] (default 0.8)"},
                  {"cost-scaling", "L", "lambda_c: cost scaling factor [1/m] (default 3.0)"},
                  {"unknown-free", "", "treat unknown cells as free instead of lethal"},
                  {"json", "", "print the result as JSON instead of text"}});
  if (!cl.parse(args)) return kExitOk;

  const std::string mapPath = cl.has("map") ? cl.value("map") : defaultMapPath();
  const std::string robotPath = cl.has("robot") ? cl.value("robot") : dataPath(kDefaultRobot);
  CostmapParams params;
  params.inflation_radius = cl.number("inflation-radius", params.inflation_radius);
  if (params.inflation_radius < 0.0)
    cl.fail("option '--inflation-radius': must be >= 0, got '" + cl.value("inflation-radius") + "'");
  params.cost_scaling_factor = cl.number("cost-scaling", params.cost_scaling_factor);
  if (params.cost_scaling_factor < 0.0)
    cl.fail("option '--cost-scaling': must be >= 0, got '" + cl.value("cost-scaling") + "'");
  params.unknown_is_obstacle = !cl.has("unknown-free");
  std::optional<std::vector<double>> query;
  if (cl.has("query")) query = cl.numberList("query", cl.value("query"), 2, 2, "X,Y");
  std::string out;
  if (cl.has("out")) {
    out = cl.value("out");
    pictureFormatFor(out);  // reject a bad extension before any work
  }

  const OccupancyGrid grid = loadMap(mapPath);
  const RobotModel robot = RobotModel::fromYaml(robotPath);
  const Costmap costmap(grid, robot, params);
  const CellCounts n = countCells(costmap);

  if (!out.empty()) {
    const std::filesystem::path parent = std::filesystem::path(out).parent_path();
    if (!parent.empty()) ensureDirectory(parent.string());
    MapCanvas canvas(grid, MapCanvas::fitScale(grid, 1000));
    canvas.setTitle("costmap " + std::filesystem::path(mapPath).filename().string() + " for " + robot.name);
    canvas.drawCostmap(costmap);
    if (query) {
      canvas.drawFootprint(robot, (*query)[0], (*query)[1], 0.0, {colors::kBlue, 1.5, {}});
      canvas.drawMarker((*query)[0], (*query)[1], std::nan(""), MarkerKind::Waypoint, "query");
    }
    canvas.save(out);
  }

  const double total = static_cast<double>(grid.width()) * grid.height();
  if (cl.has("json")) {
    nlohmann::json j;
    j["map"] = mapPath;
    j["robot"] = robotPath;
    j["width"] = grid.width();
    j["height"] = grid.height();
    j["resolution"] = grid.resolution();
    j["origin"] = {grid.originX(), grid.originY()};
    j["l1"] = costmap.l1();
    j["l2"] = costmap.l2();
    j["cost_scaling_factor"] = params.cost_scaling_factor;
    j["unknown_is_obstacle"] = params.unknown_is_obstacle;
    j["cells"] = {{"free", n.free}, {"inflated", n.inflated}, {"inscribed", n.inscribed}, {"lethal", n.lethal},
                  {"unknown", n.unknown}};
    if (query) {
      const double x = (*query)[0], y = (*query)[1];
      j["query"] = {{"x", x},
                    {"y", y},
                    {"inside", grid.containsPoint(x, y)},
                    {"distance", costmap.distance(x, y)},
                    {"cost", costmap.cost(x, y)},
                    {"soft_cost", costmap.softCost(x, y)}};
    }
    if (!out.empty()) j["out"] = out;
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }

  auto pct = [&](std::size_t k) { return fixed(100.0 * k / total, 1) + " %"; };
  std::cout << "map      " << mapPath << ": " << grid.width() << " x " << grid.height() << " cells at "
            << fixed(grid.resolution(), 3) << " m (" << fixed(grid.widthMeters(), 1) << " x "
            << fixed(grid.heightMeters(), 1) << " m), origin (" << fixed(grid.originX(), 2) << ", "
            << fixed(grid.originY(), 2) << ")\n"
            << "robot    " << robot.name << ": inscribed radius l1 " << fixed(costmap.l1(), 3)
            << " m, circumscribed radius " << fixed(robot.circumscribedRadius(), 3) << " m\n"
            << "costmap  inflation radius l2 " << fixed(costmap.l2(), 2) << " m, cost scaling lambda_c "
            << fixed(params.cost_scaling_factor, 2) << " 1/m, unknown " << (params.unknown_is_obstacle ? "lethal" : "kept")
            << "\n"
            << "cells    free " << pct(n.free) << ", inflated " << pct(n.inflated) << ", inscribed " << pct(n.inscribed)
            << ", lethal " << pct(n.lethal) << ", unknown " << pct(n.unknown)
            << (params.unknown_is_obstacle ? " (lethal)" : " (255)") << "\n";
  if (query) {
    const double x = (*query)[0], y = (*query)[1];
    std::cout << "query    (" << fixed(x, 3) << ", " << fixed(y, 3) << ")" << (grid.containsPoint(x, y) ? "" : " outside the map")
              << ": distance " << fixed(costmap.distance(x, y), 3) << " m, cost " << int(costmap.cost(x, y))
              << ", soft_cost " << fixed(costmap.softCost(x, y), 4) << "\n";
  }
  if (!out.empty()) std::cout << "wrote    " << out << "\n";
  return kExitOk;
}

const CommandRegistrar registrar("costmap", "inflated costmap of a map for a robot: summary, point queries, picture", run);

}  // namespace
}  // namespace kinonav::cli
