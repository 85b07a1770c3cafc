#include "kinonav/navigation/RunJson.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace kinonav {
namespace {

nlohmann::json summaryJson(const SeriesSummary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"p95", s.p95}, {"max", s.max}};
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string runJson(const ScenarioRun& run, const std::string& scenarioPath) {
  const SimulationReport& r = run.report;
  nlohmann::json j;
  j["scenario"] = scenarioPath;
  j["map"] = run.scenario.map_path;
  j["robot"] = run.robot.name;
  j["robot_file"] = run.scenario.robot_path;
  j["global_planner"] = run.global_planner;
  j["local_planner"] = run.local_planner;
  j["backend"] = run.backend;
  j["seed"] = run.scenario.seed;
  j["success"] = r.success;
  j["arrived"] = r.arrived;
  j["timeout"] = r.timeout;
  j["collisions"] = r.collisions;
  j["collision_time_s"] = r.collision_time_s;
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : r.collision_starts) contacts.push_back({{"t", c.t}, {"x", c.x}, {"y", c.y}, {"yaw", c.yaw}});
  j["collision_events"] = contacts;
  j["total_time_s"] = r.total_time_s;
  j["effort"] = r.effort;
  j["length_m"] = r.length_m;
  j["min_clearance_m"] = r.min_clearance_m;
  j["replans"] = r.replans;
  j["planner_failures"] = r.planner_failures;
  j["evasions"] = r.evasions;
  j["zero_command_cycles"] = r.zero_command_cycles;
  j["error"] = r.error;
  nlohmann::json goals = nlohmann::json::array();
  for (std::size_t i = 0; i < run.scenario.goals.size(); ++i) {
    const NavigationGoal& g = run.scenario.goals[i];
    goals.push_back({{"x", g.x}, {"y", g.y}, {"yaw", g.yaw}, {"dwell", g.dwell},
                     {"reached_s", number(i < r.goal_times.size() ? r.goal_times[i] : NAN)}});
  }
  j["goals"] = goals;
  j["timing"] = {{"cycle_period_s", r.cycle_period_s}, {"global_s", summaryJson(r.global_s)},
                 {"local_s", summaryJson(r.local_s)},  {"costmap_s", summaryJson(r.costmap_s)},
                 {"scan_s", summaryJson(r.scan_s)},     {"check_s", summaryJson(r.check_s)},
                 {"cycle_s", summaryJson(r.cycle_s)},
                 // The same in the loop thread's CPU time (wall time also counts other processes).
                 {"cpu", {{"global_s", summaryJson(r.global_cpu)},
                          {"local_s", summaryJson(r.local_cpu)},
                          {"costmap_s", summaryJson(r.costmap_cpu)},
                          {"cycle_s", summaryJson(r.cycle_cpu)}}}};
  nlohmann::json cycles = nlohmann::json::array();
  for (std::size_t i = 0; i < run.cycles.size(); ++i) {
    const CycleRecord& c = run.cycles[i];
    cycles.push_back({{"t", c.t},
                      {"replanned", c.replanned},
                      {"global_s", c.global_s},
                      {"local_s", c.local_s},
                      {"check_s", c.check_s},
                      {"global_cpu_s", c.global_cpu_s},
                      {"local_cpu_s", c.local_cpu_s},
                      {"costmap_cpu_s", number(i < r.cycle_costmap_cpu_s.size() ? r.cycle_costmap_cpu_s[i] : NAN)},
                      {"cycle_cpu_s", number(i < r.cycle_cpu_s.size() ? r.cycle_cpu_s[i] : NAN)},
                      {"commanding", c.commanding},
                      {"band_duration_s", c.band_duration},
                      {"band_speed", c.band_speed},
                      {"clearance_m", number(i < r.cycle_clearance_m.size() ? r.cycle_clearance_m[i] : NAN)}});
  }
  j["cycles"] = cycles;
  // Every adopted global plan: when it was made, how long it promises to take and how long it is.
  nlohmann::json plans = nlohmann::json::array();
  for (const Trajectory& plan : run.plans)
    if (!plan.empty())
      plans.push_back({{"t", plan.startTime()}, {"duration_s", plan.duration()}, {"length_m", plan.length()}});
  j["plans"] = plans;
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : run.events) events.push_back({{"t", e.t}, {"kind", toString(e.kind)}, {"detail", e.detail}});
  j["events"] = events;
  return j.dump(2);
}

}  // namespace kinonav
