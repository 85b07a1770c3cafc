#include "kinonav/navigation/Scenario.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>

using namespace kinonav;

namespace {
/// A scenario folder with a 10 m x 8 m map and a copy-free reference to a bundled robot.
class ScenarioFiles {
public:
  ScenarioFiles() : dir_("scenario") {
    saveRosMap(OccupancyGrid(200, 160, 0.05), dir_.file("map.yaml"));
    robot_ = test::sourcePath("robots/jueying_mini.yaml");
  }
  std::string write(const std::string& body) const {
    return dir_.write("s.yaml", "map: map.yaml\nrobot: " + robot_ + "\n" + body);
  }
  const test::TempDir& dir() const { return dir_; }

private:
  test::TempDir dir_;
  std::string robot_;
};

const char* kMinimal = "start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n";
}  // namespace

TEST(Scenario, ParsesEverySection) {
  ScenarioFiles files;
  const std::string path = files.write(R"(
start: {x: 1, y: 1.5, yaw: 0.5, vx: 0.4, vy: -0.1, wz: 0.2}
via_points:
  - {x: 5, y: 2, yaw: 1.0, dwell: 2}
  - {x: 8, y: 6, yaw: -1.0}
world:
  unknown_cells: free
  add:
    - box: {center: [4, 4], size: [1, 0.5], yaw: 0.3}
    - disc: {center: [6, 2], radius: 0.4}
    - polygon: [[7, 7], [8, 7], [7.5, 7.8]]
  remove:
    - box: {center: [2, 2], size: [0.5, 0.5]}
moving_obstacles:
  - {name: walker, disc: {radius: 0.3}, start: [3, 3], velocity: [0.2, 0]}
  - {box: {size: [0.6, 0.4], yaw: 0.1}, waypoints: [[1, 6], [9, 6]], speed: 0.5}
planner: {name: grid_astar, time_limit: 2.5, params: {rho: 10, weight: 1.5}}
teb: {dt_ref: 0.25, weight_obstacle: 50}
local_planner:
  horizon_distance: 6
  horizon_time: 8
  time_budget: 0.03
  controller: {law: feedforward, lookahead: 0.2, k_position: 0.8, k_yaw: 2}
lidar: {range_max: 8, fov_deg: 270, beams: 271, noise_std: 0.01}
costmap: {inflation_radius: 0.6, cost_scaling_factor: 4, unknown_is_obstacle: false}
robot_sim: {time_constant: 0.2, linear_noise: 0.01, angular_noise: 0.02}
navigation: {local_rate: 5, command_rate: 25, replan_period: 4, deviation_tolerance: 0.7,
             blocked_check_distance: 5, goal_tolerance_xy: 0.2, goal_tolerance_yaw: 0.1, goal_tolerance_speed: 0.03,
             evasion: {enabled: false, horizon: 4.5, search_radius: 2, margin: 0.2, retry_period: 1}}
time_limit: 90
seed: 7
)");
  const Scenario s = Scenario::fromYaml(path);
  EXPECT_EQ(s.map_path, files.dir().file("map.yaml"));
  EXPECT_DOUBLE_EQ(s.start.vx, 0.4);
  EXPECT_DOUBLE_EQ(s.start.wz, 0.2);
  ASSERT_EQ(s.goals.size(), 2u);
  EXPECT_DOUBLE_EQ(s.goals[0].dwell, 2.0);
  EXPECT_DOUBLE_EQ(s.goals[1].dwell, 0.0);
  EXPECT_EQ(s.unknown_cells, UnknownTruth::Free);
  ASSERT_EQ(s.edits.size(), 4u);
  EXPECT_FALSE(s.edits[0].add);  // removals first
  EXPECT_EQ(s.edits[2].shape.kind(), Shape::Kind::Disc);
  ASSERT_EQ(s.moving_obstacles.size(), 2u);
  EXPECT_EQ(s.moving_obstacles[0].name(), "walker");
  EXPECT_EQ(s.moving_obstacles[1].name(), "obstacle1");
  EXPECT_TRUE(s.moving_obstacles[1].isBouncing());
  EXPECT_EQ(s.planner.name, "grid_astar");
  EXPECT_EQ(s.planner.params.at("weight"), "1.5");
  EXPECT_DOUBLE_EQ(s.local.horizon_time, 8.0);
  EXPECT_EQ(s.local.teb.at("dt_ref"), "0.25");
  EXPECT_DOUBLE_EQ(s.local.controller.k_yaw, 2.0);
  EXPECT_EQ(s.local.controller.law, "feedforward");
  EXPECT_NEAR(s.lidar.fov, 1.5 * M_PI, 1e-12);
  EXPECT_EQ(s.lidar.beams, 271);
  EXPECT_FALSE(s.costmap.unknown_is_obstacle);
  EXPECT_DOUBLE_EQ(s.robot_sim.time_constant, 0.2);
  EXPECT_DOUBLE_EQ(s.navigation.command_rate, 25.0);
  EXPECT_DOUBLE_EQ(s.navigation.goal_tolerance_speed, 0.03);
  EXPECT_FALSE(s.navigation.evasion.enabled);
  EXPECT_DOUBLE_EQ(s.navigation.evasion.horizon, 4.5);
  EXPECT_DOUBLE_EQ(s.navigation.evasion.search_radius, 2.0);
  EXPECT_DOUBLE_EQ(s.navigation.evasion.margin, 0.2);
  EXPECT_DOUBLE_EQ(s.navigation.evasion.retry_period, 1.0);
  EXPECT_DOUBLE_EQ(s.navigation.evasion.path_margin, EvasionParams{}.path_margin);
  EXPECT_DOUBLE_EQ(s.time_limit, 90.0);
  EXPECT_EQ(s.seed, 7u);

  const SimWorld world = s.buildWorld(loadMap(s.map_path));
  int cx, cy;
  world.trueGrid().worldToCell(4.0, 4.0, cx, cy);
  EXPECT_EQ(world.trueGrid().at(cx, cy), CellState::Occupied);
  EXPECT_EQ(world.movingObstacles().size(), 2u);
}

TEST(Scenario, DefaultsForOptionalSections) {
  ScenarioFiles files;
  const Scenario s = Scenario::fromYaml(files.write(kMinimal));
  EXPECT_EQ(s.planner.name, "kinodynamic_astar");
  EXPECT_EQ(s.goals.size(), 1u);
  EXPECT_TRUE(s.edits.empty());
  EXPECT_DOUBLE_EQ(s.navigation.local_rate, 10.0);
  EXPECT_EQ(s.planner.hard_constraint, "circumscribed");  // the paper's
}

TEST(Scenario, HardConstraintByName) {
  ScenarioFiles files;
  for (const char* name : {"circumscribed", "inscribed", "footprint"}) {
    const Scenario s = Scenario::fromYaml(
        files.write(std::string(kMinimal) + "planner: {hard_constraint: " + name + ", hard_margin: 0.08}\n"));
    EXPECT_EQ(s.planner.hard_constraint, name);
    EXPECT_DOUBLE_EQ(s.planner.hard_margin, 0.08);
  }
}

struct BadCase {
  const char* body;   // appended after map/robot
  const char* field;  // the field the message must name
  const char* value;  // text (e.g. the offending value) the message must contain
};

TEST(Scenario, ErrorsNameFileFieldAndValue) {
  const BadCase cases[] = {
      {"start: {x: 1, y: 1}\n", "goal", "exactly one of"},
      {"start: {x: 1, y: 1}\ngoal: {x: 1, y: 1, yaw: 0}\nvia_points: []\n", "goal", "exactly one of"},
      {"start: {x: 1, y: 1}\nvia_points: []\n", "via_points", "empty"},
      {"goal: {x: 8, y: 6, yaw: 0}\n", "start", "missing"},
      {"start: {x: one, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n", "start.x", "'one'"},
      {"start: {x: 1, y: 1, speed: 3}\ngoal: {x: 8, y: 6, yaw: 0}\n", "start.speed", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6}\n", "goal.yaw", "missing"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0, dwell: 1}\n", "goal.dwell", "unknown"},
      {"start: {x: 1, y: 1}\nvia_points: [{x: 1, y: 2, yaw: 0, dwell: -1}]\n", "via_points[0].dwell", "-1"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nspeed_limit: 3\n", "speed_limit", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {unknown_cells: maybe}\n", "world.unknown_cells",
       "'maybe'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {add: [{box: {center: [1, 2], size: [0, 1]}}]}\n",
       "world.add[0].box.size", "got [0, 1]"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {add: [{box: {center: [1], size: [1, 1]}}]}\n",
       "world.add[0].box.center", "expected 2"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {add: [{circle: {center: [1, 2]}}]}\n",
       "world.add[0].circle", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {remove: [{polygon: [[0, 0], [1, 1]]}]}\n",
       "world.remove[0].polygon", "at least 3"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {remove: [{polygon: [[0, 0], [1, 1], [2, 2]]}]}\n",
       "world.remove[0].polygon", "zero area"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nworld: {add: {box: {}}}\n", "world.add", "expected a list"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nmoving_obstacles: [{disc: {radius: 0.3}, start: [1, 1]}]\n",
       "moving_obstacles[0].velocity", "missing"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n"
       "moving_obstacles: [{disc: {radius: 0.3}, start: [1, 1], velocity: [1, 0], speed: 1}]\n",
       "moving_obstacles[0]", "either"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n"
       "moving_obstacles: [{disc: {radius: -2}, start: [1, 1], velocity: [1, 0]}]\n",
       "moving_obstacles[0].disc.radius", "-2"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n"
       "moving_obstacles: [{start: [1, 1], velocity: [1, 0]}]\n",
       "moving_obstacles[0]", "'disc' or 'box'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\n"
       "moving_obstacles: [{disc: {radius: 1}, waypoints: [[1, 1], [1, 1]], speed: 1}]\n",
       "moving_obstacles[0].waypoints", "coincide"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nplanner: {time_limit: 0}\n", "planner.time_limit", "got 0"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nplanner: {params: {rho: [1, 2]}}\n", "planner.params.rho",
       "a list"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nlidar: {fov_deg: 400}\n", "lidar.fov_deg", "400"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nlidar: {beams: 2.5}\n", "lidar.beams", "'2.5'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nlidar: {beams: 0}\n", "lidar.beams", "got 0"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\ncostmap: {unknown_is_obstacle: perhaps}\n",
       "costmap.unknown_is_obstacle", "'perhaps'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nnavigation: {local_rate: -10}\n", "navigation.local_rate",
       "got -10"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nnavigation: {local_rate: 20, command_rate: 10}\n",
       "navigation.command_rate", "local_rate"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nnavigation: {evasion: {horizon: 0}}\n",
       "navigation.evasion.horizon", "got 0"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nnavigation: {evasion: {enabled: sometimes}}\n",
       "navigation.evasion.enabled", "'sometimes'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nnavigation: {evasion: {dodge: 1}}\n",
       "navigation.evasion.dodge", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nteb: {warp_factor: 9}\n", "teb.warp_factor", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nteb: {dt_ref: fast}\n", "teb.dt_ref", "fast"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nteb: {dt_ref: -0.3}\n", "teb.dt_ref", "-0.3"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nlocal_planner: {kind: magic}\n", "local_planner.kind",
       "'magic'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nlocal_planner: {controller: {gain: 1}}\n",
       "local_planner.controller.gain", "unknown"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nrobot_sim: {time_constant: .nan}\n",
       "robot_sim.time_constant", "'.nan'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\ntime_limit: forever\n", "time_limit", "'forever'"},
      {"start: {x: 1, y: 1}\ngoal: {x: 8, y: 6, yaw: 0}\nseed: -3\n", "seed", "-3"},
  };
  ScenarioFiles files;
  for (const BadCase& c : cases) {
    const std::string path = files.write(c.body);
    try {
      Scenario::fromYaml(path);
      ADD_FAILURE() << "accepted:\n" << c.body;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(path), std::string::npos) << msg;
      // Field problems read "field 'a.b': ..."; unknown keys are listed as "unknown field(s): a.b".
      const bool named = msg.find(std::string("field '") + c.field + "'") != std::string::npos ||
                         msg.find(std::string("unknown field(s): ") + c.field) != std::string::npos;
      EXPECT_TRUE(named) << "field " << c.field << ": " << msg;
      EXPECT_NE(msg.find(c.value), std::string::npos) << "value " << c.value << ": " << msg;
    }
  }
}

TEST(Scenario, MissingFilesAreNamed) {
  test::TempDir dir("scenario-missing");
  const std::string path = dir.write("s.yaml", std::string("map: nowhere.yaml\nrobot: r.yaml\n") + kMinimal);
  try {
    Scenario::fromYaml(path);
    FAIL() << "accepted a missing map";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'map'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nowhere.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Scenario::fromYaml(dir.file("absent.yaml")), InputError);
  const std::string broken = dir.write("b.yaml", "map: [unclosed\n");
  EXPECT_THROW(Scenario::fromYaml(broken), InputError);
}

// Found by fuzz_scenario: a non-scalar planner parameter name threw YAML::TypedBadConversion.
TEST(Scenario, NonScalarPlannerParameterNameIsAnInputError) {
  const ScenarioFiles files;
  const std::string path = files.write(std::string(kMinimal) + "planner: {params: {[a, b]: 1}}\n");
  try {
    Scenario::fromYaml(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner.params");
    EXPECT_NE(std::string(e.what()).find("not a plain name"), std::string::npos) << e.what();
  }
}

// Found by fuzz_scenario: a file name longer than the OS allows made std::filesystem throw
// filesystem_error ("File name too long") instead of the field's InputError.
TEST(Scenario, FileNameTooLongForTheOsIsAnInputError) {
  test::TempDir dir("scenario-long-name");
  const std::string path = dir.write("s.yaml", "map: " + std::string(5000, 'm') + ".yaml\nrobot: r.yaml\n" + kMinimal);
  try {
    Scenario::fromYaml(path);
    FAIL() << "accepted a map name of 5000 characters";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "map");
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
}
