// Map loading by file extension.

#include "kinonav/map/MapIO.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"

#include <cctype>
#include <filesystem>

namespace kinonav {

OccupancyGrid loadMap(const std::string& path, double movingAiResolution) {
  if (path.empty()) throw InputError("map", "", "no map file given");
  if (!pathExists(path)) throw InputError(path, "", "map file does not exist");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".yaml" || ext == ".yml") return loadRosMap(path);
  if (ext == ".map") return loadMovingAiMap(path, movingAiResolution);
  throw InputError(path, "", "unknown map format '" + ext +
                                 "' (expected .yaml/.yml for ROS map_server or .map for MovingAI)");
}

}  // namespace kinonav
