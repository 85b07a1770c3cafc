// kinonav map-info: loads a map (ROS map_server YAML or MovingAI .map) and summarises it.

#include "CommandLine.h"

#include "kinonav/map/FreeSpaceComponents.h"
#include "kinonav/map/MapIO.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace kinonav::cli {

namespace {

constexpr const char* kDefaultMap = "maps/polygon_world_30m.yaml";

std::string number(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string percent(std::size_t part, std::size_t total) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << (total ? 100.0 * part / total : 0.0) << " %";
  return os.str();
}

int runMapInfo(const std::vector<std::string>& args) {
  CommandLine cl("map-info", "kinonav map-info [--map FILE] [--resolution M] [--json]",
                 "Loads a map and prints its size, resolution, origin and how many cells are free, occupied\n"
                 "and unknown. Reads ROS map_server YAML (PGM or PNG image) and MovingAI .map files.",
                 {{"map", "FILE", std::string("map file (default ") + kDefaultMap + ")"},
                  {"resolution", "M", "cell size of a MovingAI .map in metres (default 1)"},
                  {"json", "", "print the summary as JSON"}});
  if (!cl.parse(args)) return kExitOk;
  const std::string path = cl.has("map") ? cl.value("map") : dataPath(kDefaultMap);
  const bool movingAi = path.size() >= 4 && path.compare(path.size() - 4, 4, ".map") == 0;
  if (cl.has("resolution") && !movingAi)
    cl.fail("option '--resolution' applies to MovingAI .map files only (a ROS map gives its own)");
  const double resolution = cl.positiveNumber("resolution", 1.0);

  const OccupancyGrid g = loadMap(path, resolution);
  const std::size_t cells = static_cast<std::size_t>(g.width()) * g.height();
  const std::size_t free = g.count(CellState::Free), occupied = g.count(CellState::Occupied),
                    unknown = g.count(CellState::Unknown);
  const FreeSpaceComponents components(g);
  const int largest = components.largest();
  const std::size_t largestSize = largest >= 0 ? components.size(largest) : 0;

  if (cl.has("json")) {
    nlohmann::json j;
    j["map"] = path;
    j["format"] = movingAi ? "movingai" : "ros";
    j["width"] = g.width();
    j["height"] = g.height();
    j["resolution"] = g.resolution();
    j["origin"] = {g.originX(), g.originY(), 0.0};
    j["size_m"] = {g.widthMeters(), g.heightMeters()};
    j["free"] = free;
    j["occupied"] = occupied;
    j["unknown"] = unknown;
    j["free_components"] = components.count();
    j["largest_free_component"] = largestSize;
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << path << " (" << (movingAi ? "MovingAI" : "ROS map_server") << ")\n"
            << "  " << g.width() << " x " << g.height() << " cells of " << number(g.resolution()) << " m = "
            << number(g.widthMeters()) << " x " << number(g.heightMeters()) << " m, origin (" << number(g.originX())
            << ", " << number(g.originY()) << ", 0)\n"
            << "  free " << free << " (" << percent(free, cells) << "), occupied " << occupied << " ("
            << percent(occupied, cells) << "), unknown " << unknown << " (" << percent(unknown, cells) << ")\n"
            << "  " << components.count() << (components.count() == 1 ? " connected free region" : " free regions");
  if (components.count() > 1) std::cout << ", the largest holds " << percent(largestSize, free) << " of the free cells";
  std::cout << "\n";
  return kExitOk;
}

const CommandRegistrar registrar("map-info", "summarise a map file (size, resolution, origin, cell counts)", runMapInfo);

}  // namespace

}  // namespace kinonav::cli
