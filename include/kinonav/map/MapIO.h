#pragma once
/// \file
/// Reading and writing map files: ROS map_server YAML (+ PGM P5/P2 or PNG image) and MovingAI .map.

#include "kinonav/map/OccupancyGrid.h"

#include <string>

namespace kinonav {

/// Loads a map by extension: ".yaml"/".yml" (ROS map_server) or ".map" (MovingAI, 1 m cells
/// unless \p movingAiResolution says otherwise). Thresholds and modes follow map_server
/// (trinary, scale, raw; negate). Every problem is an InputError naming the file and field.
OccupancyGrid loadMap(const std::string& path, double movingAiResolution = 1.0);

OccupancyGrid loadRosMap(const std::string& yamlPath);
OccupancyGrid loadMovingAiMap(const std::string& path, double resolution = 1.0);

/// Writes \p grid as ROS map_server YAML + PGM (P5, trinary: 0 occupied, 254 free, 205 unknown),
/// the image named after the YAML ("name.yaml" -> "name.pgm"); both files written atomically,
/// the image first. A non-empty \p comment (one or more lines) is written as '#' lines at the top
/// of the YAML and in the PGM header (e.g. how the map was made). Failures are InputErrors.
void saveRosMap(const OccupancyGrid& grid, const std::string& yamlPath, const std::string& comment = "");

}  // namespace kinonav
