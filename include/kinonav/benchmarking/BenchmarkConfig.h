#pragma once
/// \file
/// A benchmark experiment as written in a YAML file (`kinonav bench FILE.yaml`): robot, maps,
/// start/goal queries (explicit or seeded random reachable pairs), planners from the
/// PlannerRegistry with their parameters, time limits and run counts. Parsing is strict: unknown
/// keys and bad values are InputErrors naming the file, the field and the value.

#include "kinonav/map/Costmap.h"
#include "kinonav/planning/TimeParameterization.h"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kinonav {

/// A pose on the map; yaw matters for SE(2) problems and footprint checks only.
struct PlanarPose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

struct BenchmarkMap {
  std::string name;           ///< label (defaults to the file's stem); unique
  std::string path;           ///< resolved path of the map file
  double movingai_resolution = 1.0;  ///< cell size for MovingAI .map files
};

/// Seeded random start/goal pairs that can reach each other (flood fill on the costmap).
struct RandomQueries {
  int count = 0;               ///< pairs to draw (> 0)
  std::uint64_t seed = 1;
  double min_distance = 0.0;   ///< straight-line start-goal distance bounds [m]
  double max_distance = 0.0;   ///< 0 = no upper bound
  double min_clearance = 0.0;  ///< least costmap distance to an obstacle at start and goal [m]
};

/// Start/goal pairs on one map: explicit ones, or a random generator.
struct BenchmarkQuery {
  std::string map;  ///< BenchmarkMap::name
  std::optional<PlanarPose> start, goal;  ///< explicit pair (both set) ...
  std::optional<RandomQueries> random;    ///< ... or random pairs
  std::string field;  ///< "queries[3]" (for messages)
};

/// One planner configuration; `name` is its label in logs, databases and tables.
struct BenchmarkPlanner {
  std::string name;     ///< unique label (defaults to `planner`)
  std::string planner;  ///< PlannerRegistry name
  std::map<std::string, std::string> params;  ///< ParamSet parameters as strings
  std::optional<double> time_limit;  ///< overrides the experiment's time_limit [s]
  std::optional<int> runs;           ///< overrides the experiment's runs
  std::string field;  ///< "planners[2]" (for messages)
};

enum class GeometricSpaceKind { R2, SE2 };
enum class CollisionCheckKind { Centre, Footprint };

/// How every planner's problem is built and how every solution is measured.
struct BenchmarkProblemSettings {
  double rho = 1.0;    ///< time weight (eq. 5)
  double rho_c = 1.0;  ///< soft collision weight (eq. 13)
  std::uint8_t cost_threshold = costs::kInscribed;  ///< centre cost must stay below it
  double goal_tolerance = 0.1;           ///< [m]
  double goal_velocity_tolerance = 0.1;  ///< [m/s], control problems
  double propagation_step = 0.0;         ///< [s]; 0 = costmap resolution / max_vel_x
  unsigned int min_control_steps = 1;
  unsigned int max_control_steps = 10;
  GeometricSpaceKind geometric_space = GeometricSpaceKind::R2;
  bool simplify = false;  ///< OMPL's path simplification of geometric solutions before measuring
  /// Time parameterisation of geometric paths: the limits of tp_model (SpeedLimits::forModel; the
  /// default is Kinodynamic A*'s isotropic double integrator: |v| <= max_vel_x, |a_x|, |a_y| <=
  /// acc_lim_x per world axis); a tp_max_* value > 0 replaces that limit (see docs/benchmarking.md).
  TimingModel tp_model = TimingModel::Isotropic;
  double tp_max_speed = 0.0;
  double tp_max_acceleration = 0.0;
  double tp_max_lateral_acceleration = 0.0;
  double tp_max_yaw_rate = 0.0;
  double tp_max_corner_deviation = 0.05;
  CollisionCheckKind collision_check = CollisionCheckKind::Centre;
  double metrics_dt = 1e-3;  ///< sampling step of the measured trajectories [s]
};

/// What the summary compares.
struct BenchmarkReportSettings {
  std::string reference;  ///< planner label the others are compared with ("" = none)
  double comparable_cost_tolerance = 0.1;  ///< "comparable" = median cost within this fraction of the reference's
};

struct BenchmarkConfig {
  std::string source;  ///< the YAML file
  std::string name;    ///< experiment name: letters, digits, '_' and '-'
  std::string description;
  std::string robot_path;  ///< resolved
  std::vector<BenchmarkMap> maps;
  CostmapParams costmap;
  BenchmarkProblemSettings problem;
  std::vector<BenchmarkQuery> queries;
  std::vector<BenchmarkPlanner> planners;
  int runs = 10;
  double time_limit = 5.0;       ///< [s]
  double memory_limit = 4096.0;  ///< [MB]
  std::optional<std::uint32_t> seed;  ///< OMPL's random seed
  BenchmarkReportSettings report;

  /// Reads and validates \p path. Relative file names inside it (robot, maps) are looked up beside
  /// the YAML file first, then in the current directory. Every problem is an InputError naming the
  /// file, the field and the value. Planner names are checked against the PlannerRegistry here,
  /// their parameters when the benchmark is prepared (validatePlanners() in BenchmarkRunner.h).
  static BenchmarkConfig fromYaml(const std::string& path);

  const BenchmarkMap& map(const std::string& name) const;
  const BenchmarkPlanner& planner(const std::string& name) const;
  /// Effective values of a planner (its override or the experiment's).
  double timeLimitOf(const BenchmarkPlanner& p) const { return p.time_limit ? *p.time_limit : time_limit; }
  int runsOf(const BenchmarkPlanner& p) const { return p.runs ? *p.runs : runs; }
  /// Replaces every time limit (the experiment's and the planners' own) / run count.
  void overrideTimeLimit(double seconds);
  void overrideRuns(int runs);
};

}  // namespace kinonav
