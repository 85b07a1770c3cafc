#pragma once
/// \file
/// Reading and writing map files: ROS map_server YAML (+ PGM P5/P2 or PNG image) and MovingAI .map.

#include "kinonav/map/OccupancyGrid.h"

#include <string>

namespace kinonav {

/// Loads a map by extension: ".yaml"/".yml" (ROS map_server) or ".map" (MovingAI, 1 m cells
/// unless \p movingAiResolution says otherwise). Every problem is an InputError naming the file
/// and field.
OccupancyGrid loadMap(const std::string& path, double movingAiResolution = 1.0);

/// ROS map_server map. Keys: image (relative to the YAML's folder or absolute; PGM P5/P2 with
/// maxval <= 255 or PNG), resolution (> 0), origin [x, y, 0] (a non-zero yaw is rejected),
/// negate (0/1), occupied_thresh and free_thresh (0 <= free < occupied <= 1), optional mode
/// (trinary default, scale, raw) and map_type (only "occupancy"); any other key is an error.
/// Pixels are read as Nav2's map_server reads them: shade = mean of R, G, B (alpha averaged in
/// for trinary), p = 1 - shade (shade when negated); trinary: p > occupied -> occupied,
/// p < free -> free, else unknown. scale and raw give map_server's value 0..100 or -1, read as
/// Nav2's static layer reads it with its defaults: 100 occupied, -1 unknown, else free. scale:
/// not fully opaque -> -1, p > occupied -> 100, p < free -> 0, else rint(100 (p - free) /
/// (occupied - free)). raw: the pixel value itself (negate ignored), -1 above 100.
/// Image row 0 is the top of the map.
OccupancyGrid loadRosMap(const std::string& yamlPath);
/// MovingAI grid map ("type octile"): '.', 'G', 'S' free; '@', 'O', 'T', 'W' blocked; row 0 is
/// the top; origin (0, 0).
OccupancyGrid loadMovingAiMap(const std::string& path, double resolution = 1.0);

/// Writes \p grid as ROS map_server YAML + PGM (P5, trinary: 0 occupied, 254 free, 205 unknown),
/// the image named after the YAML ("name.yaml" -> "name.pgm"); both files written atomically,
/// the image first. A non-empty \p comment (one or more lines) is written as '#' lines at the top
/// of the YAML and in the PGM header (e.g. how the map was made). Failures are InputErrors.
void saveRosMap(const OccupancyGrid& grid, const std::string& yamlPath, const std::string& comment = "");

}  // namespace kinonav
