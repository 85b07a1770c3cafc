#include "kinonav/navigation/Scenario.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/NumberText.h"
#include "kinonav/common/YamlFields.h"
#include "kinonav/map/GridGeometry.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/planning/HardConstraint.h"

#include <cmath>
#include <filesystem>
#include <sstream>

namespace kinonav {

namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

std::string resolvePath(const std::string& scenarioPath, const std::string& relative) {
  namespace fs = std::filesystem;
  const fs::path p(relative);
  if (p.is_absolute()) return p.lexically_normal().string();
  return (fs::path(scenarioPath).parent_path() / p).lexically_normal().string();
}

/// A required existing file named by \p key.
std::string requireFile(const YamlFields& f, const std::string& key) {
  const std::string value = f.requireString(key);
  const std::string path = resolvePath(f.source(), value);
  if (!isRegularFile(path)) f.fail(key, "no such file '" + value + "' (looked for " + path + ")");
  return path;
}

/// A world point [x, y] within GridGeometryLimits (a point the map layer can convert to cells).
Eigen::Vector2d requirePoint(const YamlFields& f, const std::string& key) {
  const auto v = f.requireDoubleList(key, 2, 2);
  if (const auto problem = checkWorldPoint(v[0], v[1])) f.fail(key, problem->message);
  return {v[0], v[1]};
}

/// A size or radius within GridGeometryLimits.
double requireLength(const YamlFields& f, const std::string& key, double value) {
  if (const auto problem = checkWorldLength(value)) f.fail(key, problem->message);
  return value;
}

/// [length, width] of a box, both within GridGeometryLimits.
std::vector<double> requireBoxSize(const YamlFields& f) {
  const auto size = f.requireDoubleList("size", 2, 2);
  for (const double v : size)
    if (checkWorldLength(v))
      f.fail("size", "must be two lengths in (0, " + shortestDecimal(GridGeometryLimits::kMaxExtent) + "] m, got [" +
                         shortestDecimal(size[0]) + ", " + shortestDecimal(size[1]) + "]");
  return size;
}

/// A sequence field: each element handed to \p each with its index.
template <class Fn>
void forEachElement(const YamlFields& f, const std::string& key, Fn each) {
  const YAML::Node n = f.node()[key];
  if (!n.IsSequence()) f.fail(key, "expected a list, got " + describe(n));
  for (std::size_t i = 0; i < n.size(); ++i) each(n[i], f.fieldName(key) + "[" + std::to_string(i) + "]");
}

/// A list of [x, y] points at field \p key (at least \p minCount).
std::vector<Eigen::Vector2d> requirePointList(const YamlFields& f, const std::string& key, std::size_t minCount) {
  std::vector<Eigen::Vector2d> points;
  const YAML::Node n = f.node()[key];
  if (!n.IsDefined() || n.IsNull()) f.fail(key, "missing");
  if (!n.IsSequence()) f.fail(key, "expected a list of [x, y] points, got " + describe(n));
  if (n.size() < minCount)
    f.fail(key, "expected at least " + std::to_string(minCount) + " points, got " + std::to_string(n.size()));
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node p = n[i];
    double x = 0.0, y = 0.0;
    if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar() ||
        !parseFiniteDouble(p[0].Scalar(), x) || !parseFiniteDouble(p[1].Scalar(), y))
      f.fail(key, "point " + std::to_string(i) + ": expected [x, y] with finite numbers, got " + describe(p));
    if (const auto problem = checkWorldPoint(x, y)) f.fail(key, "point " + std::to_string(i) + ": " + problem->message);
    points.emplace_back(x, y);
  }
  return points;
}

/// Wraps a geometry constructor's InputError (which names no file) with the field.
template <class Fn>
Shape makeShape(const YamlFields& f, const std::string& key, Fn build) {
  try {
    return build();
  } catch (const InputError& e) {
    f.fail(key, e.what());
  }
}

/// {box: {...}} | {disc: {...}} | {polygon: [...]} placed in the world.
Shape parsePlacedShape(const YAML::Node& node, const std::string& source, const std::string& field) {
  const YamlFields f(node, source, field + ".");
  f.rejectUnknownKeys({"box", "disc", "polygon"});
  const int kinds = f.has("box") + f.has("disc") + f.has("polygon");
  if (kinds != 1) throw InputError(source, field, "expected exactly one of 'box', 'disc' or 'polygon'");
  if (f.has("box")) {
    const YamlFields b = f.child("box");
    b.rejectUnknownKeys({"center", "size", "yaw"});
    const Eigen::Vector2d c = requirePoint(b, "center");
    const auto size = requireBoxSize(b);
    const double yaw = b.optionalDouble("yaw", 0.0);
    return makeShape(b, "size", [&] { return Shape::box(c, size[0], size[1], yaw); });
  }
  if (f.has("disc")) {
    const YamlFields d = f.child("disc");
    d.rejectUnknownKeys({"center", "radius"});
    const Eigen::Vector2d c = requirePoint(d, "center");
    const double r = requireLength(d, "radius", d.requirePositive("radius"));
    return Shape::disc(c, r);
  }
  const auto pts = requirePointList(f, "polygon", 3);
  return makeShape(f, "polygon", [&] { return Shape::polygon(pts); });
}

/// The body of a moving obstacle, around its reference point: {disc: {radius}} or {box: {size, yaw}}.
Shape parseBody(const YamlFields& f, const std::string& field) {
  const int kinds = f.has("box") + f.has("disc");
  if (kinds != 1) throw InputError(f.source(), field, "expected exactly one of 'disc' or 'box'");
  if (f.has("disc")) {
    const YamlFields d = f.child("disc");
    d.rejectUnknownKeys({"radius"});
    return Shape::disc({0.0, 0.0}, requireLength(d, "radius", d.requirePositive("radius")));
  }
  const YamlFields b = f.child("box");
  b.rejectUnknownKeys({"size", "yaw"});
  const auto size = requireBoxSize(b);
  return Shape::box({0.0, 0.0}, size[0], size[1], b.optionalDouble("yaw", 0.0));
}

MovingObstacle parseMovingObstacle(const YAML::Node& node, const std::string& source, const std::string& field,
                                   std::size_t index) {
  const YamlFields f(node, source, field + ".");
  f.rejectUnknownKeys({"name", "disc", "box", "start", "velocity", "waypoints", "speed"});
  const std::string name = f.optionalString("name", "obstacle" + std::to_string(index));
  const Shape body = parseBody(f, field);
  const bool straight = f.has("start") || f.has("velocity");
  const bool bouncing = f.has("waypoints") || f.has("speed");
  if (straight == bouncing)
    throw InputError(source, field, "expected either 'start' + 'velocity' or 'waypoints' + 'speed'");
  if (straight) {
    const auto velocity = f.requireDoubleList("velocity", 2, 2);
    return MovingObstacle::constantVelocity(name, body, requirePoint(f, "start"), {velocity[0], velocity[1]});
  }
  const auto waypoints = requirePointList(f, "waypoints", 2);
  const double speed = f.requirePositive("speed");
  try {
    return MovingObstacle::bouncing(name, body, waypoints, speed);
  } catch (const InputError& e) {
    f.fail("waypoints", e.what());
  }
}

NavigationGoal parseGoal(const YAML::Node& node, const std::string& source, const std::string& field,
                         bool allowDwell) {
  const YamlFields f(node, source, field + ".");
  if (allowDwell) f.rejectUnknownKeys({"x", "y", "yaw", "dwell"});
  else f.rejectUnknownKeys({"x", "y", "yaw"});
  NavigationGoal v;
  v.x = f.requireDouble("x");
  v.y = f.requireDouble("y");
  v.yaw = f.requireDouble("yaw");
  v.dwell = allowDwell ? (f.has("dwell") ? f.requireNonNegative("dwell") : 0.0) : 0.0;
  return v;
}

double optionalPositive(const YamlFields& f, const std::string& key, double fallback) {
  return f.has(key) ? f.requirePositive(key) : fallback;
}
double optionalNonNegative(const YamlFields& f, const std::string& key, double fallback) {
  return f.has(key) ? f.requireNonNegative(key) : fallback;
}

std::string scalarString(const YamlFields& f, const std::string& key) {
  const YAML::Node n = f.node()[key];
  if (!n.IsScalar()) f.fail(key, "expected a scalar value, got " + describe(n));
  return n.Scalar();
}

/// start: pose and velocity.
void readStart(const YamlFields& top, Scenario& s) {
  const YamlFields st = top.child("start");
  st.rejectUnknownKeys({"x", "y", "yaw", "vx", "vy", "wz"});
  s.start.x = st.requireDouble("x");
  s.start.y = st.requireDouble("y");
  s.start.yaw = st.optionalDouble("yaw", 0.0);
  s.start.vx = st.optionalDouble("vx", 0.0);
  s.start.vy = st.optionalDouble("vy", 0.0);
  s.start.wz = st.optionalDouble("wz", 0.0);
}

/// goal, or via_points: exactly one of them.
void readGoals(const YamlFields& top, const std::string& path, Scenario& s) {
  if (top.has("goal") == top.has("via_points"))
    throw InputError(path, "goal", "give exactly one of 'goal' or 'via_points'");
  if (top.has("goal")) {
    s.goals.push_back(parseGoal(top.node()["goal"], path, "goal", false));
  } else {
    forEachElement(top, "via_points", [&](const YAML::Node& n, const std::string& field) {
      s.goals.push_back(parseGoal(n, path, field, true));
    });
    if (s.goals.empty()) top.fail("via_points", "expected at least one via point, got an empty list");
  }
}

/// world: what the true world adds to and removes from the map.
void readWorld(const YamlFields& top, const std::string& path, Scenario& s) {
  if (top.has("world")) {
    const YamlFields w = top.child("world");
    w.rejectUnknownKeys({"unknown_cells", "add", "remove"});
    const std::string unknown = w.optionalString("unknown_cells", "occupied");
    if (unknown == "occupied") s.unknown_cells = UnknownTruth::Occupied;
    else if (unknown == "free") s.unknown_cells = UnknownTruth::Free;
    else w.fail("unknown_cells", "expected 'occupied' or 'free', got '" + unknown + "'");
    if (w.has("remove"))
      forEachElement(w, "remove", [&](const YAML::Node& n, const std::string& field) {
        s.edits.push_back({false, parsePlacedShape(n, path, field)});
      });
    if (w.has("add"))
      forEachElement(w, "add", [&](const YAML::Node& n, const std::string& field) {
        s.edits.push_back({true, parsePlacedShape(n, path, field)});
      });
  }
}

/// moving_obstacles.
void readMovingObstacles(const YamlFields& top, const std::string& path, Scenario& s) {
  if (top.has("moving_obstacles"))
    forEachElement(top, "moving_obstacles", [&](const YAML::Node& n, const std::string& field) {
      s.moving_obstacles.push_back(parseMovingObstacle(n, path, field, s.moving_obstacles.size()));
    });
}

/// planner: the global planner.
void readPlanner(const YamlFields& top, const std::string& path, Scenario& s) {
  if (top.has("planner")) {
    const YamlFields p = top.child("planner");
    p.rejectUnknownKeys({"name", "time_limit", "hard_constraint", "hard_margin", "params"});
    s.planner.hard_margin = optionalNonNegative(p, "hard_margin", s.planner.hard_margin);
    s.planner.name = p.optionalString("name", s.planner.name);
    s.planner.hard_constraint = p.optionalString("hard_constraint", s.planner.hard_constraint);
    hardConstraintFromString(s.planner.hard_constraint, p.source(), p.fieldName("hard_constraint"));  // checks the name
    s.planner.time_limit = optionalPositive(p, "time_limit", s.planner.time_limit);
    if (p.has("params")) {
      const YamlFields params = p.child("params");
      for (const auto& kv : params.node()) {
        if (!kv.first.IsScalar())
          throw InputError(path, "planner.params", "a parameter name that is not a plain name (line " +
                                                       std::to_string(kv.first.Mark().line + 1) + ")");
        const std::string key = kv.first.Scalar();
        s.planner.params[key] = scalarString(params, key);
      }
    }
  }
}

/// teb: TEB parameters, checked by TebConfig and reported as 'teb.<name>'.
void readTeb(const YamlFields& top, const std::string& path, Scenario& s) {
  if (top.has("teb")) {
    const YamlFields t = top.child("teb");
    TebConfig config;
    // TebConfig names the field by its own name: report it as 'teb.<name>' of this file.
    auto asTebField = [&](const InputError& e) -> InputError {
      const std::string what = e.what();
      const std::string marker = "field '" + e.field() + "': ";
      const auto at = what.find(marker);
      const std::string problem = at == std::string::npos ? what : what.substr(at + marker.size());
      return InputError(path, "teb." + e.field(), problem);
    };
    for (const auto& kv : t.node()) {
      if (!kv.first.IsScalar()) throw InputError(path, "teb", "a parameter name that is not a plain name");
      const std::string key = kv.first.Scalar();
      s.local.teb[key] = scalarString(t, key);
      try {
        config.set(key, s.local.teb[key], path);
      } catch (const InputError& e) {
        throw asTebField(e);
      }
    }
    try {
      config.validate(path);
    } catch (const InputError& e) {
      throw asTebField(e);
    }
  }
}

/// local_planner.controller: the band tracker's law and gains.
void readController(const YamlFields& l, LocalPlannerSettings& local) {
  if (l.has("controller")) {
    const YamlFields c = l.child("controller");
    c.rejectUnknownKeys({"law", "lookahead", "k_position", "k_yaw"});
    local.controller.law = c.optionalString("law", local.controller.law);
    if (local.controller.law != "carrot" && local.controller.law != "feedforward")
      c.fail("law", "expected 'carrot' or 'feedforward', got '" + local.controller.law + "'");
    local.controller.lookahead = optionalNonNegative(c, "lookahead", local.controller.lookahead);
    local.controller.k_position = optionalNonNegative(c, "k_position", local.controller.k_position);
    local.controller.k_yaw = optionalNonNegative(c, "k_yaw", local.controller.k_yaw);
  }
}

/// local_planner: horizon, budget and controller.
void readLocalPlanner(const YamlFields& top, Scenario& s) {
  if (top.has("local_planner")) {
    const YamlFields l = top.child("local_planner");
    l.rejectUnknownKeys({"kind", "horizon_distance", "horizon_time", "horizon_step", "time_budget", "retime", "controller"});
    s.local.kind = l.optionalString("kind", s.local.kind);
    if (s.local.kind != "teb" && s.local.kind != "none")
      l.fail("kind", "expected 'teb' or 'none', got '" + s.local.kind + "'");
    s.local.horizon_distance = optionalPositive(l, "horizon_distance", s.local.horizon_distance);
    s.local.horizon_time = optionalNonNegative(l, "horizon_time", s.local.horizon_time);
    s.local.horizon_step = optionalNonNegative(l, "horizon_step", s.local.horizon_step);
    if (s.local.horizon_step > s.local.horizon_distance)
      l.fail("horizon_step", "must be at most horizon_distance (" + shortestDecimal(s.local.horizon_distance) +
                                 "), got " + shortestDecimal(s.local.horizon_step));
    s.local.time_budget = optionalPositive(l, "time_budget", s.local.time_budget);
    s.local.retime = l.optionalBool("retime", s.local.retime);
    readController(l, s.local);
  }
}

/// lidar.
void readLidar(const YamlFields& top, Scenario& s) {
  if (top.has("lidar")) {
    const YamlFields l = top.child("lidar");
    l.rejectUnknownKeys({"range_max", "fov_deg", "beams", "noise_std"});
    s.lidar.range_max = optionalPositive(l, "range_max", s.lidar.range_max);
    if (l.has("fov_deg")) {
      const double deg = l.requirePositive("fov_deg");
      if (deg > 360.0) l.fail("fov_deg", "must be in (0, 360], got " + l.node()["fov_deg"].Scalar());
      s.lidar.fov = deg * M_PI / 180.0;
    }
    s.lidar.beams = l.optionalInt("beams", s.lidar.beams);
    const bool full = s.lidar.fov >= 2.0 * M_PI - 1e-9;
    // Every beam is traced through the costmap at every sensor update: more than a real lidar's
    // 20 000 per revolution only makes the simulation crawl.
    constexpr int kMaxBeams = 20000;
    if (s.lidar.beams < (full ? 1 : 2) || s.lidar.beams > kMaxBeams)
      l.fail("beams", std::string("must be in [") + (full ? "1" : "2") + ", " + std::to_string(kMaxBeams) + "], got " +
                          std::to_string(s.lidar.beams));
    s.lidar.noise_std = optionalNonNegative(l, "noise_std", s.lidar.noise_std);
  }
}

/// costmap.
void readCostmap(const YamlFields& top, Scenario& s) {
  if (top.has("costmap")) {
    const YamlFields c = top.child("costmap");
    c.rejectUnknownKeys({"inflation_radius", "cost_scaling_factor", "c_max", "inscribed_radius", "unknown_is_obstacle"});
    s.costmap.inflation_radius = optionalNonNegative(c, "inflation_radius", s.costmap.inflation_radius);
    s.costmap.cost_scaling_factor = optionalNonNegative(c, "cost_scaling_factor", s.costmap.cost_scaling_factor);
    s.costmap.c_max = optionalPositive(c, "c_max", s.costmap.c_max);
    s.costmap.inscribed_radius = c.optionalDouble("inscribed_radius", s.costmap.inscribed_radius);
    s.costmap.unknown_is_obstacle = c.optionalBool("unknown_is_obstacle", s.costmap.unknown_is_obstacle);
  }
}

/// robot_sim: the simulated robot's response and noise.
void readRobotSim(const YamlFields& top, Scenario& s) {
  if (top.has("robot_sim")) {
    const YamlFields r = top.child("robot_sim");
    r.rejectUnknownKeys({"time_constant", "linear_noise", "angular_noise"});
    s.robot_sim.time_constant = optionalNonNegative(r, "time_constant", s.robot_sim.time_constant);
    s.robot_sim.linear_noise = optionalNonNegative(r, "linear_noise", s.robot_sim.linear_noise);
    s.robot_sim.angular_noise = optionalNonNegative(r, "angular_noise", s.robot_sim.angular_noise);
  }
}

/// navigation.evasion: the EvasionPlanner's parameters.
void readEvasion(const YamlFields& n, NavigatorParams& p) {
  if (n.has("evasion")) {
    const YamlFields e = n.child("evasion");
    e.rejectUnknownKeys({"enabled", "horizon", "pose_horizon", "search_radius", "ring_step", "angle_step_deg", "margin", "path_margin",
                         "static_margin", "time_step", "progress_weight", "clearance_weight", "clearance_cap",
                         "retry_period", "trails", "give_way"});
    EvasionParams& v = p.evasion;
    v.enabled = e.optionalBool("enabled", v.enabled);
    v.horizon = optionalPositive(e, "horizon", v.horizon);
    v.pose_horizon = optionalPositive(e, "pose_horizon", v.pose_horizon);
    if (v.pose_horizon < v.horizon)
      e.fail("pose_horizon", "must be >= horizon (" + shortestDecimal(v.horizon) + "), got " + shortestDecimal(v.pose_horizon));
    v.search_radius = optionalPositive(e, "search_radius", v.search_radius);
    v.ring_step = optionalPositive(e, "ring_step", v.ring_step);
    v.angle_step_deg = optionalPositive(e, "angle_step_deg", v.angle_step_deg);
    v.margin = optionalNonNegative(e, "margin", v.margin);
    v.path_margin = optionalNonNegative(e, "path_margin", v.path_margin);
    v.static_margin = optionalNonNegative(e, "static_margin", v.static_margin);
    v.time_step = optionalPositive(e, "time_step", v.time_step);
    v.progress_weight = optionalNonNegative(e, "progress_weight", v.progress_weight);
    v.clearance_weight = optionalNonNegative(e, "clearance_weight", v.clearance_weight);
    v.clearance_cap = optionalNonNegative(e, "clearance_cap", v.clearance_cap);
    v.retry_period = optionalNonNegative(e, "retry_period", v.retry_period);
    v.trails = e.optionalBool("trails", v.trails);
    v.give_way = e.optionalBool("give_way", v.give_way);
  }
}

/// navigation: the navigator's rates, tolerances and evasion.
void readNavigation(const YamlFields& top, Scenario& s) {
  if (top.has("navigation")) {
    const YamlFields n = top.child("navigation");
    n.rejectUnknownKeys({"local_rate", "command_rate", "replan_period", "deviation_tolerance", "blocked_check_distance",
                         "blocked_cost", "progress_timeout", "progress_distance",
                         "goal_tolerance_xy", "goal_tolerance_yaw", "goal_tolerance_speed", "evasion"});
    NavigatorParams& p = s.navigation;
    p.local_rate = optionalPositive(n, "local_rate", p.local_rate);
    p.command_rate = optionalPositive(n, "command_rate", p.command_rate);
    const double ratio = p.command_rate / p.local_rate;
    if (ratio < 1.0 - 1e-9 || std::fabs(ratio - std::round(ratio)) > 1e-9)
      n.fail("command_rate", "must be a whole multiple of local_rate (" + shortestDecimal(p.local_rate) + "), got " +
                                 shortestDecimal(p.command_rate));
    p.replan_period = optionalNonNegative(n, "replan_period", p.replan_period);
    p.deviation_tolerance = optionalPositive(n, "deviation_tolerance", p.deviation_tolerance);
    p.blocked_check_distance = optionalNonNegative(n, "blocked_check_distance", p.blocked_check_distance);
    p.progress_timeout = optionalNonNegative(n, "progress_timeout", p.progress_timeout);
    p.progress_distance = optionalPositive(n, "progress_distance", p.progress_distance);
    p.blocked_cost = n.optionalInt("blocked_cost", p.blocked_cost);
    if (p.blocked_cost < 0 || p.blocked_cost > 255)
      n.fail("blocked_cost", "must be 0 (the planner's own) or a Nav2 cost in [1, 255], got " +
                                 shortestDecimal(p.blocked_cost));
    p.goal_tolerance_xy = optionalPositive(n, "goal_tolerance_xy", p.goal_tolerance_xy);
    p.goal_tolerance_yaw = optionalPositive(n, "goal_tolerance_yaw", p.goal_tolerance_yaw);
    p.goal_tolerance_speed = optionalPositive(n, "goal_tolerance_speed", p.goal_tolerance_speed);
    readEvasion(n, p);
  }
}

/// time_limit and seed.
void readTimeLimitAndSeed(const YamlFields& top, Scenario& s) {
  s.time_limit = top.has("time_limit") ? top.requirePositive("time_limit") : s.time_limit;
  if (top.has("seed")) {
    const int seed = top.requireInt("seed");
    if (seed < 0) top.fail("seed", "must be >= 0, got " + std::to_string(seed));
    s.seed = static_cast<std::uint64_t>(seed);
  }
}

}  // namespace

Scenario Scenario::fromYaml(const std::string& path) {
  const YamlFields top(loadYamlFile(path), path);
  top.rejectUnknownKeys({"map", "robot", "start", "goal", "via_points", "world", "moving_obstacles", "planner", "teb",
                         "local_planner", "lidar", "costmap", "robot_sim", "navigation", "time_limit", "seed"});
  Scenario s;
  s.source = path;
  s.map_path = requireFile(top, "map");
  s.robot_path = requireFile(top, "robot");

  readStart(top, s);
  readGoals(top, path, s);
  readWorld(top, path, s);
  readMovingObstacles(top, path, s);
  readPlanner(top, path, s);
  readTeb(top, path, s);
  readLocalPlanner(top, s);
  readLidar(top, s);
  readCostmap(top, s);
  readRobotSim(top, s);
  readNavigation(top, s);
  readTimeLimitAndSeed(top, s);
  return s;
}

SimWorld Scenario::buildWorld(const OccupancyGrid& known) const {
  SimWorld world(known, unknown_cells);
  for (const auto& e : edits)
    if (!e.add) world.removeRegion(e.shape);
  for (const auto& e : edits)
    if (e.add) world.addObstacle(e.shape);
  for (const auto& m : moving_obstacles) world.addMovingObstacle(m);
  return world;
}

}  // namespace kinonav
