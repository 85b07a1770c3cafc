#include "kinonav/navigation/RunView.h"

#include "kinonav/render/ViewerData.h"
#include "kinonav/render/ViewerMap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {

nlohmann::json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e4) / 1e4;
}

nlohmann::json shapeJson(const Shape& shape) {
  if (shape.kind() == Shape::Kind::Disc)
    return {{"disc", {rounded(shape.centre().x()), rounded(shape.centre().y())}}, {"radius", shape.radius()}};
  nlohmann::json vertices = nlohmann::json::array();
  for (const auto& v : shape.vertices()) vertices.push_back({rounded(v.x()), rounded(v.y())});
  return {{"polygon", vertices}};
}

/// A plan's path as t, x, y columns, thinned to at most \p maxPoints samples (the ends kept).
nlohmann::json planJson(const Trajectory& plan, std::size_t maxPoints = 400) {
  const auto& s = plan.samples();
  const std::size_t step = std::max<std::size_t>(1, (s.size() + maxPoints - 1) / maxPoints);
  nlohmann::json t = nlohmann::json::array(), x = t, y = t;
  for (std::size_t i = 0; i < s.size(); i += step) {
    t.push_back(rounded(s[i].t)), x.push_back(rounded(s[i].x)), y.push_back(rounded(s[i].y));
    if (i + step >= s.size() && i + 1 != s.size()) i = s.size() - 1 - step;  // then the last sample
  }
  return {{"t0", rounded(plan.startTime())},
          {"duration_s", rounded(plan.duration())},
          {"length_m", rounded(plan.length())},
          {"t", t},
          {"x", x},
          {"y", y}};
}

}  // namespace

std::string runViewJson(const ScenarioRun& run, const std::string& title, const std::string& summaryJson) {
  const SimulationReport& r = run.report;
  nlohmann::json j;
  j["kind"] = "run";
  j["title"] = title;
  const std::string result = r.success ? "success"
                             : r.arrived ? "arrived with collisions"
                             : r.timeout ? "timeout"
                                         : "stopped";
  j["outcome"] = {{"result", result},         {"success", r.success},       {"arrived", r.arrived},
                  {"timeout", r.timeout},     {"collisions", r.collisions}, {"error", r.error},
                  {"total_time_s", rounded(r.total_time_s)}, {"replans", r.replans},
                  {"planner_failures", r.planner_failures}};
  const Costmap known(run.world.knownMap(), run.robot, run.scenario.costmap);
  j["map"] = nlohmann::json::parse(viewerMapJson(known));
  j["robot"] = nlohmann::json::parse(viewerRobotJson(run.robot));
  j["executed"] = nlohmann::json::parse(viewerTrajectoryJson(r.executed));
  nlohmann::json plans = nlohmann::json::array();
  for (const Trajectory& plan : run.plans)
    if (!plan.empty()) plans.push_back(planJson(plan));
  j["plans"] = plans;

  nlohmann::json ct = nlohmann::json::array(), global = ct, local = ct, costmap = ct, check = ct, replanned = ct,
                 commanding = ct, clearance = ct;
  for (std::size_t i = 0; i < run.cycles.size(); ++i) {
    const CycleRecord& c = run.cycles[i];
    ct.push_back(rounded(c.t));
    global.push_back(c.global_s);
    local.push_back(c.local_s);
    costmap.push_back(i < r.cycle_costmap_s.size() ? nlohmann::json(r.cycle_costmap_s[i]) : nlohmann::json(nullptr));
    check.push_back(c.check_s);
    replanned.push_back(c.replanned ? 1 : 0);
    commanding.push_back(c.commanding ? 1 : 0);
    clearance.push_back(i < r.cycle_clearance_m.size() ? rounded(r.cycle_clearance_m[i]) : nlohmann::json(nullptr));
  }
  j["cycles"] = {{"t", ct},          {"global_s", global},       {"local_s", local},
                 {"costmap_s", costmap}, {"check_s", check},     {"replanned", replanned},
                 {"commanding", commanding}, {"clearance_m", clearance}};
  j["period_s"] = r.cycle_period_s;

  nlohmann::json added = nlohmann::json::array(), removed = nlohmann::json::array();
  for (const Shape& s : run.world.addedShapes()) added.push_back(shapeJson(s));
  for (const Shape& s : run.world.removedShapes()) removed.push_back(shapeJson(s));
  j["world"] = {{"added", added}, {"removed", removed}};

  // Moving obstacles: the body around its reference point and that point every 0.1 s of the run
  // (their motion is piecewise linear; the viewer interpolates).
  const double end = r.executed.empty() ? 0.0 : r.executed.back().t;
  nlohmann::json moving = nlohmann::json::array();
  for (const MovingObstacle& m : run.world.movingObstacles()) {
    nlohmann::json mt = nlohmann::json::array(), mx = mt, my = mt;
    for (double t = 0.0;; t += 0.1) {
      const double tc = std::min(t, end);
      const Eigen::Vector2d p = m.positionAt(tc);
      mt.push_back(rounded(tc)), mx.push_back(rounded(p.x())), my.push_back(rounded(p.y()));
      if (tc >= end) break;
    }
    moving.push_back({{"name", m.name()}, {"body", shapeJson(m.body())}, {"t", mt}, {"x", mx}, {"y", my}});
  }
  j["moving"] = moving;

  const StartState& s = run.scenario.start;
  j["start"] = {s.x, s.y, s.yaw};
  nlohmann::json goals = nlohmann::json::array();
  for (std::size_t i = 0; i < run.scenario.goals.size(); ++i) {
    const NavigationGoal& g = run.scenario.goals[i];
    goals.push_back({{"x", g.x}, {"y", g.y}, {"yaw", g.yaw}, {"dwell", g.dwell},
                     {"reached_s", i < r.goal_times.size() ? rounded(r.goal_times[i]) : nlohmann::json(nullptr)}});
  }
  j["goals"] = goals;
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : r.collision_starts)
    contacts.push_back({{"t", rounded(c.t)}, {"x", rounded(c.x)}, {"y", rounded(c.y)}, {"yaw", rounded(c.yaw)}});
  j["collisions"] = contacts;
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : run.events)
    events.push_back({{"t", rounded(e.t)}, {"kind", toString(e.kind)}, {"detail", e.detail}});
  j["events"] = events;
  j["summary"] = summaryJson.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(summaryJson);
  return j.dump();
}

}  // namespace kinonav
