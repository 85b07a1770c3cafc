#pragma once
/// \file
/// A benchmark ready to run: its configuration with the robot, the maps' costmaps and the list of
/// problems (every start/goal pair on every map, in a fixed order).

#include "kinonav/benchmarking/BenchmarkConfig.h"
#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include <memory>
#include <string>
#include <vector>

namespace kinonav {

/// One planning query: a start and a goal pose on one map.
struct BenchmarkProblem {
  std::size_t index = 0;      ///< position in the experiment's problem list (0-based)
  std::size_t map_index = 0;  ///< into BenchmarkConfig::maps
  std::string map;            ///< map name
  std::size_t query = 0;      ///< index of the query entry in the YAML file
  std::size_t pair = 0;       ///< index within a random query (0 for explicit ones)
  PlanarPose start, goal;
  std::string field;          ///< "queries[2]" or "queries[2].random #1" (for messages)

  double straightDistance() const;
};

class BenchmarkExperiment {
public:
  /// Loads the robot and the maps, builds their costmaps (and footprint checkers when the problem
  /// settings need them) and the problems: explicit pairs are checked (inside the map, below the
  /// cost threshold, goal reachable from the start by flood fill), random ones drawn. Problems come
  /// in the order of the `queries` list. InputError on any problem, naming file and field.
  explicit BenchmarkExperiment(BenchmarkConfig config);

  const BenchmarkConfig& config() const { return config_; }
  const RobotModel& robot() const { return robot_; }
  const std::vector<BenchmarkProblem>& problems() const { return problems_; }
  std::shared_ptr<const Costmap> costmap(std::size_t mapIndex) const { return costmaps_.at(mapIndex); }
  /// The footprint checker of a map (built on first use; not thread-safe).
  std::shared_ptr<const FootprintChecker> footprint(std::size_t mapIndex) const;

private:
  BenchmarkConfig config_;
  RobotModel robot_;
  std::vector<std::shared_ptr<const Costmap>> costmaps_;
  mutable std::vector<std::shared_ptr<const FootprintChecker>> footprints_;
  std::vector<BenchmarkProblem> problems_;
};

}  // namespace kinonav
