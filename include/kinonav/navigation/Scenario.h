#pragma once
/// \file
/// A closed-loop navigation scenario read from YAML: the known map and the true world's
/// differences, moving obstacles, the robot, start state, goal or via points, planner, TEB, lidar,
/// costmap, rates and limits. Parsing is strict: a missing or malformed field, or any key the
/// schema does not know, is an InputError naming the file, the field and the value.
///
/// \code{.yaml}
/// map: ../maps/polygon_world_30m.yaml     # paths are relative to the scenario file
/// robot: ../robots/jueying_mini.yaml
/// start: {x: 2, y: 2, yaw: 0, vx: 0, vy: 0, wz: 0}   # velocity in the body frame
/// goal: {x: 27, y: 27, yaw: 1.57}                    # or via_points: [{x, y, yaw, dwell}, ...]
/// world:
///   unknown_cells: occupied                  # what the known map's Unknown cells really are
///   add:    [{box: {center: [x, y], size: [l, w], yaw: 0}}, {disc: {center: [x, y], radius: r}},
///            {polygon: [[x, y], [x, y], [x, y]]}]
///   remove: [{box: {center: [x, y], size: [l, w]}}]
/// moving_obstacles:
///   - {name: walker, disc: {radius: 0.3}, start: [x, y], velocity: [vx, vy]}
///   - {name: pacer, box: {size: [0.6, 0.6]}, waypoints: [[x, y], [x, y]], speed: 0.5}
/// planner: {name: kinodynamic_astar, time_limit: 1.0, params: {rho: 10}}
/// teb: {...}                                 # TebOptimizer settings (see TebSettings)
/// lidar: {range_max: 10, fov_deg: 360, beams: 360, noise_std: 0.01}
/// costmap: {inflation_radius: 0.8, cost_scaling_factor: 3.0, unknown_is_obstacle: true}
/// robot_sim: {time_constant: 0.15, linear_noise: 0.0, angular_noise: 0.0}
/// navigation: {local_rate: 10, horizon_distance: 10, replan_period: 5, ...,
///              evasion: {enabled: true, horizon: 6, search_radius: 3, margin: 0.15, ...}}  # EvasionParams
/// time_limit: 120
/// seed: 1
/// \endcode

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/LidarSensor.h"
#include "kinonav/navigation/MovingObstacle.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/navigation/Shape.h"
#include "kinonav/navigation/SimWorld.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace kinonav {

/// One edit of the true world relative to the known map.
struct WorldEdit {
  bool add = true;  ///< true: obstacle added; false: region removed (made free)
  Shape shape;
};

/// Parameters of the simulated base (mirrors SimulatedQuadrupedParams of the robot layer).
struct RobotSimSettings {
  double time_constant = 0.15;  ///< first-order velocity lag T [s]
  double linear_noise = 0.0;    ///< [m/s per sqrt(s)]
  double angular_noise = 0.0;   ///< [rad/s per sqrt(s)]
};

struct Scenario {
  std::string source;      ///< the scenario file
  std::string map_path;    ///< resolved against the scenario's folder
  std::string robot_path;  ///< resolved against the scenario's folder
  UnknownTruth unknown_cells = UnknownTruth::Occupied;
  std::vector<WorldEdit> edits;               ///< applied in order: removals first, then additions
  std::vector<MovingObstacle> moving_obstacles;
  StartState start;
  std::vector<NavigationGoal> goals;          ///< one goal, or the via points in order
  GlobalPlannerSettings planner;
  LocalPlannerSettings local;                 ///< TEB, horizon, controller
  NavigatorParams navigation;
  LidarParams lidar;
  CostmapParams costmap;
  RobotSimSettings robot_sim;
  double time_limit = 120.0;                  ///< simulated seconds before the run counts as a timeout
  std::uint64_t seed = 1;

  /// Reads and validates \p path (every problem is an InputError naming file, field and value).
  static Scenario fromYaml(const std::string& path);
  /// Builds the hidden true world: the known map (loaded from map_path) plus edits and movers.
  SimWorld buildWorld(const OccupancyGrid& known) const;
};

}  // namespace kinonav
