#include "kinonav/benchmarking/BenchmarkView.h"

#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/render/ViewerMap.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace kinonav {

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

std::string benchmarkViewJson(const BenchmarkExperiment& experiment, const std::string& dbPath,
                              const std::string& logDir) {
  const BenchmarkResults results = readBenchmarkDatabase(dbPath);
  const BenchmarkConfig& config = experiment.config();
  nlohmann::json j;
  j["kind"] = "benchmark";
  j["name"] = config.name;
  j["title"] = "benchmark " + config.name;
  j["database"] = dbPath;
  j["host"] = results.host, j["cpu"] = results.cpu, j["date"] = results.date, j["version"] = results.version;
  j["planners"] = results.planners;
  nlohmann::json limits = nlohmann::json::object();
  for (const auto& [planner, limit] : results.time_limits) limits[planner] = number(limit);
  j["time_limits"] = limits;

  nlohmann::json maps = nlohmann::json::array();
  for (std::size_t m = 0; m < config.maps.size(); ++m) {
    nlohmann::json map = nlohmann::json::parse(viewerMapJson(*experiment.costmap(m)));
    map["name"] = config.maps[m].name;
    maps.push_back(std::move(map));
  }
  j["maps"] = maps;

  std::map<long, nlohmann::json> problems;
  for (const auto& [index, p] : results.problems) {
    nlohmann::json problem;
    problem["index"] = index;
    problem["map"] = p.map;
    long mapIndex = -1;
    for (std::size_t m = 0; m < config.maps.size(); ++m)
      if (config.maps[m].name == p.map) mapIndex = static_cast<long>(m);
    problem["map_index"] = mapIndex;
    problem["start"] = {number(p.start_x), number(p.start_y), number(p.start_yaw)};
    problem["goal"] = {number(p.goal_x), number(p.goal_y), number(p.goal_yaw)};
    problem["straight_distance"] = number(p.straight_distance);
    problem["runs"] = nlohmann::json::object();
    problem["progress"] = nlohmann::json::object();
    problem["solutions"] = nlohmann::json::object();
    for (const std::string& planner : results.planners) problem["runs"][planner] = nlohmann::json::array();
    problems[index] = std::move(problem);
  }
  for (const BenchmarkRun& r : results.runs) {
    auto it = problems.find(r.problem);
    if (it == problems.end()) continue;
    it->second["runs"][r.planner].push_back({{"time", number(r.time)},
                                             {"solved", r.solved},
                                             {"valid", r.valid},
                                             {"duration", number(r.duration)},
                                             {"effort", number(r.effort)},
                                             {"kinodynamic_cost", number(r.kinodynamic_cost)},
                                             {"path_length", number(r.path_length)},
                                             {"min_clearance", number(r.min_clearance)}});
  }
  // Progress: one [[t, best cost], ...] series per run, in run order.
  long lastRun = -1;
  for (const BenchmarkProgressPoint& g : results.progress) {
    auto it = problems.find(g.problem);
    if (it == problems.end()) continue;
    nlohmann::json& series = it->second["progress"][g.planner];
    if (series.is_null()) series = nlohmann::json::array();
    if (g.run != lastRun) series.push_back(nlohmann::json::array());
    lastRun = g.run;
    series.back().push_back({number(g.time), number(g.best_cost)});
  }
  // Solutions: the runner's paths files, in log-name order (the groups of a problem in turn).
  std::vector<std::string> pathFiles;
  std::error_code ec;
  if (!logDir.empty() && std::filesystem::is_directory(logDir, ec))
    for (const auto& entry : std::filesystem::directory_iterator(logDir)) {
      const std::string name = entry.path().filename().string();
      if (name.size() > 11 && name.compare(name.size() - 11, 11, ".paths.json") == 0) pathFiles.push_back(entry.path().string());
    }
  std::sort(pathFiles.begin(), pathFiles.end());
  for (const std::string& file : pathFiles) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json paths = nlohmann::json::parse(text.str(), nullptr, false);
    if (paths.is_discarded() || !paths.contains("problem") || !paths.contains("paths"))
      throw std::runtime_error(file + ": not a benchmark paths file (expected {\"problem\", \"paths\"})");
    auto it = problems.find(paths["problem"].get<long>());
    if (it == problems.end()) continue;
    for (const auto& [planner, runs] : paths["paths"].items()) {
      nlohmann::json& list = it->second["solutions"][planner];
      for (const auto& run : runs) list.push_back(run);
    }
  }
  nlohmann::json list = nlohmann::json::array();
  for (auto& [index, problem] : problems) list.push_back(std::move(problem));
  j["problems"] = list;
  return j.dump();
}

}  // namespace kinonav
