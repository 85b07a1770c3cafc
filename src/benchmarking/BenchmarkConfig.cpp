#include "kinonav/benchmarking/BenchmarkConfig.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/YamlFields.h"
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/planning/PlannerRegistry.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

namespace kinonav {

namespace fs = std::filesystem;

namespace {

std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "nothing";
}

bool goodName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
  });
}

/// A relative path is looked up beside the YAML file first, then in the current directory.
std::string resolvePath(const YamlFields& f, const std::string& key, const std::string& yamlPath) {
  const std::string given = f.requireString(key);
  if (given.empty()) f.fail(key, "expected a file name, got ''");
  const fs::path p(given);
  if (p.is_absolute()) {
    if (!pathExists(p)) f.fail(key, "file '" + given + "' not found");
    return p.lexically_normal().string();
  }
  const fs::path besideYaml = (fs::path(yamlPath).parent_path() / p).lexically_normal();
  if (isRegularFile(besideYaml)) return besideYaml.string();
  if (isRegularFile(p)) return p.lexically_normal().string();
  f.fail(key, "file '" + given + "' not found beside the benchmark file (" + besideYaml.string() +
                  ") nor in the current directory (" + (fs::current_path() / p).lexically_normal().string() + ")");
}

double optionalPositive(const YamlFields& f, const std::string& key, double fallback) {
  if (!f.has(key)) return fallback;
  return f.requirePositive(key);
}

double optionalNonNegative(const YamlFields& f, const std::string& key, double fallback) {
  if (!f.has(key)) return fallback;
  return f.requireNonNegative(key);
}

/// [x, y] or [x, y, yaw].
PlanarPose readPose(const YamlFields& f, const std::string& key) {
  const std::vector<double> v = f.requireDoubleList(key, 2, 3);
  PlanarPose p;
  p.x = v[0];
  p.y = v[1];
  p.yaw = v.size() > 2 ? v[2] : 0.0;
  return p;
}

YamlFields element(const YAML::Node& list, std::size_t i, const std::string& source, const std::string& name) {
  const std::string field = name + "[" + std::to_string(i) + "]";
  if (!list[i].IsMap()) throw InputError(source, field, "expected a mapping, got " + describe(list[i]));
  return YamlFields(list[i], source, field + ".");
}

const YAML::Node requireList(const YamlFields& top, const std::string& key) {
  if (!top.has(key)) top.fail(key, "missing");
  const YAML::Node n = top.node()[key];
  if (!n.IsSequence() || n.size() == 0) top.fail(key, "expected a non-empty list, got " + describe(n));
  return n;
}

void readCostmap(const YamlFields& c, CostmapParams& p) {
  c.rejectUnknownKeys({"inflation_radius", "cost_scaling_factor", "c_max", "inscribed_radius", "unknown_is_obstacle"});
  p.inflation_radius = optionalNonNegative(c, "inflation_radius", p.inflation_radius);
  p.cost_scaling_factor = optionalNonNegative(c, "cost_scaling_factor", p.cost_scaling_factor);
  p.c_max = optionalPositive(c, "c_max", p.c_max);
  p.inscribed_radius = c.optionalDouble("inscribed_radius", p.inscribed_radius);
  p.unknown_is_obstacle = c.optionalBool("unknown_is_obstacle", p.unknown_is_obstacle);
}

void readProblem(const YamlFields& f, BenchmarkProblemSettings& p) {
  f.rejectUnknownKeys({"rho", "rho_c", "cost_threshold", "goal_tolerance", "goal_velocity_tolerance", "propagation_step",
                       "min_control_steps", "max_control_steps", "geometric_space", "simplify",
                       "time_parameterization", "collision_check", "metrics_dt"});
  p.rho = optionalPositive(f, "rho", p.rho);
  p.rho_c = optionalNonNegative(f, "rho_c", p.rho_c);
  if (f.has("cost_threshold")) {
    const int t = f.requireInt("cost_threshold");
    if (t < 1 || t > 255) f.fail("cost_threshold", "must be in [1, 255], got " + std::to_string(t));
    p.cost_threshold = static_cast<std::uint8_t>(t);
  }
  p.goal_tolerance = optionalPositive(f, "goal_tolerance", p.goal_tolerance);
  p.goal_velocity_tolerance = optionalPositive(f, "goal_velocity_tolerance", p.goal_velocity_tolerance);
  p.propagation_step = optionalNonNegative(f, "propagation_step", p.propagation_step);
  if (f.has("min_control_steps")) {
    const int v = f.requireInt("min_control_steps");
    if (v < 1) f.fail("min_control_steps", "must be >= 1, got " + std::to_string(v));
    p.min_control_steps = static_cast<unsigned int>(v);
  }
  if (f.has("max_control_steps")) {
    const int v = f.requireInt("max_control_steps");
    if (v < 1) f.fail("max_control_steps", "must be >= 1, got " + std::to_string(v));
    p.max_control_steps = static_cast<unsigned int>(v);
  }
  if (p.max_control_steps < p.min_control_steps)
    f.fail("max_control_steps", "must be >= min_control_steps (" + std::to_string(p.min_control_steps) + "), got " +
                                    std::to_string(p.max_control_steps));
  if (f.has("geometric_space")) {
    const std::string s = f.requireString("geometric_space");
    if (s == "r2") p.geometric_space = GeometricSpaceKind::R2;
    else if (s == "se2") p.geometric_space = GeometricSpaceKind::SE2;
    else f.fail("geometric_space", "expected 'r2' or 'se2', got '" + s + "'");
  }
  p.simplify = f.optionalBool("simplify", p.simplify);
  if (f.has("time_parameterization")) {
    const YamlFields t = f.child("time_parameterization");
    t.rejectUnknownKeys({"model", "max_speed", "max_acceleration", "max_lateral_acceleration", "max_yaw_rate",
                         "max_corner_deviation"});
    if (t.has("model")) {
      const std::string model = t.requireString("model");
      if (model != "isotropic" && model != "omni") t.fail("model", "expected isotropic or omni, got '" + model + "'");
      p.tp_model = model == "omni" ? TimingModel::Omni : TimingModel::Isotropic;
    }
    p.tp_max_speed = optionalNonNegative(t, "max_speed", p.tp_max_speed);
    p.tp_max_acceleration = optionalNonNegative(t, "max_acceleration", p.tp_max_acceleration);
    p.tp_max_lateral_acceleration = optionalNonNegative(t, "max_lateral_acceleration", p.tp_max_lateral_acceleration);
    p.tp_max_yaw_rate = optionalNonNegative(t, "max_yaw_rate", p.tp_max_yaw_rate);
    p.tp_max_corner_deviation = optionalNonNegative(t, "max_corner_deviation", p.tp_max_corner_deviation);
  }
  if (f.has("collision_check")) {
    const std::string s = f.requireString("collision_check");
    if (s == "centre" || s == "center") p.collision_check = CollisionCheckKind::Centre;
    else if (s == "footprint") p.collision_check = CollisionCheckKind::Footprint;
    else f.fail("collision_check", "expected 'centre' or 'footprint', got '" + s + "'");
  }
  p.metrics_dt = optionalPositive(f, "metrics_dt", p.metrics_dt);
  if (p.metrics_dt > 0.1) f.fail("metrics_dt", "must be <= 0.1 s, got " + std::to_string(p.metrics_dt));
}

BenchmarkQuery readQuery(const YamlFields& q, const BenchmarkConfig& c, const std::string& field) {
  q.rejectUnknownKeys({"map", "start", "goal", "random"});
  BenchmarkQuery out;
  out.field = field;
  if (q.has("map")) {
    out.map = q.requireString("map");
    const bool known = std::any_of(c.maps.begin(), c.maps.end(), [&](const BenchmarkMap& m) { return m.name == out.map; });
    if (!known) {
      std::string names;
      for (const auto& m : c.maps) names += (names.empty() ? "" : ", ") + m.name;
      q.fail("map", "unknown map '" + out.map + "'; maps: " + names);
    }
  } else if (c.maps.size() == 1) {
    out.map = c.maps.front().name;
  } else {
    q.fail("map", "missing (the benchmark has several maps)");
  }
  const bool explicitPair = q.has("start") || q.has("goal");
  if (explicitPair && q.has("random")) q.fail("random", "give either start and goal or random, not both");
  if (explicitPair) {
    if (!q.has("start")) q.fail("start", "missing (goal is given)");
    if (!q.has("goal")) q.fail("goal", "missing (start is given)");
    out.start = readPose(q, "start");
    out.goal = readPose(q, "goal");
  } else if (q.has("random")) {
    const YamlFields r = q.child("random");
    r.rejectUnknownKeys({"count", "seed", "min_distance", "max_distance", "min_clearance"});
    RandomQueries rq;
    rq.count = r.requireInt("count");
    if (rq.count < 1 || rq.count > 100000) r.fail("count", "must be in [1, 100000], got " + std::to_string(rq.count));
    if (r.has("seed")) {
      const double s = r.requireNonNegative("seed");
      if (s != std::floor(s) || s > 4e9) r.fail("seed", "expected an integer in [0, 4e9], got " + r.node()["seed"].Scalar());
      rq.seed = static_cast<std::uint64_t>(s);
    }
    rq.min_distance = optionalNonNegative(r, "min_distance", 0.0);
    rq.max_distance = optionalNonNegative(r, "max_distance", 0.0);
    if (rq.max_distance > 0.0 && rq.max_distance < rq.min_distance)
      r.fail("max_distance", "must be >= min_distance (" + std::to_string(rq.min_distance) + "), got " +
                                 r.node()["max_distance"].Scalar());
    rq.min_clearance = optionalNonNegative(r, "min_clearance", 0.0);
    out.random = rq;
  } else {
    throw InputError(q.source(), field, "expected start and goal, or random");
  }
  return out;
}

BenchmarkPlanner readPlanner(const YamlFields& p, const std::string& field) {
  p.rejectUnknownKeys({"planner", "name", "params", "time_limit", "runs"});
  BenchmarkPlanner out;
  out.field = field;
  out.planner = p.requireString("planner");
  registerPipelinePlanners();  // teb_refine, geometric_teb_refine
  if (!PlannerRegistry::instance().has(out.planner)) {
    std::string known;
    for (const auto& n : PlannerRegistry::instance().names()) known += (known.empty() ? "" : ", ") + n;
    p.fail("planner", "unknown planner '" + out.planner + "'; known planners: " + known);
  }
  out.name = p.optionalString("name", out.planner);
  if (!goodName(out.name))
    p.fail("name", "expected letters, digits, '_', '-' or '.', got '" + out.name + "'");
  if (p.has("params")) {
    const YAML::Node params = p.node()["params"];
    if (!params.IsMap()) p.fail("params", "expected a mapping of parameter: value, got " + describe(params));
    for (const auto& kv : params) {
      const std::string key = kv.first.as<std::string>();
      if (!kv.second.IsScalar())
        p.fail("params." + key, "expected a single value, got " + describe(kv.second));
      out.params[key] = kv.second.Scalar();
    }
  }
  if (p.has("time_limit")) out.time_limit = p.requirePositive("time_limit");
  if (p.has("runs")) {
    const int r = p.requireInt("runs");
    if (r < 1) p.fail("runs", "must be >= 1, got " + std::to_string(r));
    out.runs = r;
  }
  return out;
}

}  // namespace

BenchmarkConfig BenchmarkConfig::fromYaml(const std::string& path) {
  const YamlFields top(loadYamlFile(path), path);
  top.rejectUnknownKeys({"name", "description", "robot", "maps", "costmap", "problem", "queries", "planners", "runs",
                         "time_limit", "memory_limit", "seed", "report"});
  BenchmarkConfig c;
  c.source = path;
  c.name = top.requireString("name");
  if (!goodName(c.name)) top.fail("name", "expected letters, digits, '_', '-' or '.', got '" + c.name + "'");
  c.description = top.optionalString("description", "");
  c.robot_path = resolvePath(top, "robot", path);

  const YAML::Node maps = requireList(top, "maps");
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const YamlFields m = element(maps, i, path, "maps");
    m.rejectUnknownKeys({"name", "file", "resolution"});
    BenchmarkMap bm;
    bm.path = resolvePath(m, "file", path);
    bm.name = m.optionalString("name", fs::path(bm.path).stem().string());
    if (!goodName(bm.name)) m.fail("name", "expected letters, digits, '_', '-' or '.', got '" + bm.name + "'");
    bm.movingai_resolution = optionalPositive(m, "resolution", 1.0);
    for (const auto& other : c.maps)
      if (other.name == bm.name) m.fail("name", "duplicate map name '" + bm.name + "' (set 'name' to tell them apart)");
    c.maps.push_back(bm);
  }

  if (top.has("costmap")) readCostmap(top.child("costmap"), c.costmap);
  if (top.has("problem")) readProblem(top.child("problem"), c.problem);

  const YAML::Node queries = requireList(top, "queries");
  for (std::size_t i = 0; i < queries.size(); ++i) {
    const std::string field = "queries[" + std::to_string(i) + "]";
    c.queries.push_back(readQuery(element(queries, i, path, "queries"), c, field));
  }

  const YAML::Node planners = requireList(top, "planners");
  for (std::size_t i = 0; i < planners.size(); ++i) {
    const std::string field = "planners[" + std::to_string(i) + "]";
    BenchmarkPlanner bp = readPlanner(element(planners, i, path, "planners"), field);
    for (const auto& other : c.planners)
      if (other.name == bp.name)
        throw InputError(path, field + ".name",
                         "duplicate planner name '" + bp.name + "' (give each configuration its own 'name')");
    c.planners.push_back(std::move(bp));
  }

  if (top.has("runs")) {
    c.runs = top.requireInt("runs");
    if (c.runs < 1) top.fail("runs", "must be >= 1, got " + std::to_string(c.runs));
  }
  c.time_limit = optionalPositive(top, "time_limit", c.time_limit);
  c.memory_limit = optionalPositive(top, "memory_limit", c.memory_limit);
  if (top.has("seed")) {
    const double s = top.requireNonNegative("seed");
    if (s != std::floor(s) || s > 4294967295.0 || s == 0.0)
      top.fail("seed", "expected an integer in [1, 4294967295], got " + top.node()["seed"].Scalar());
    c.seed = static_cast<std::uint32_t>(s);
  }
  if (top.has("report")) {
    const YamlFields r = top.child("report");
    r.rejectUnknownKeys({"reference", "comparable_cost_tolerance"});
    c.report.reference = r.optionalString("reference", "");
    if (!c.report.reference.empty()) {
      const bool known = std::any_of(c.planners.begin(), c.planners.end(),
                                     [&](const BenchmarkPlanner& p) { return p.name == c.report.reference; });
      if (!known) r.fail("reference", "no planner is named '" + c.report.reference + "'");
    }
    c.report.comparable_cost_tolerance = optionalNonNegative(r, "comparable_cost_tolerance", 0.1);
  }
  return c;
}

const BenchmarkMap& BenchmarkConfig::map(const std::string& name) const {
  for (const auto& m : maps)
    if (m.name == name) return m;
  throw InputError(source, "maps", "no map named '" + name + "'");
}

const BenchmarkPlanner& BenchmarkConfig::planner(const std::string& name) const {
  for (const auto& p : planners)
    if (p.name == name) return p;
  throw InputError(source, "planners", "no planner named '" + name + "'");
}

void BenchmarkConfig::overrideTimeLimit(double seconds) {
  time_limit = seconds;
  for (auto& p : planners) p.time_limit.reset();
}

void BenchmarkConfig::overrideRuns(int count) {
  runs = count;
  for (auto& p : planners) p.runs.reset();
}

}  // namespace kinonav
