#include "kinonav/benchmarking/BenchmarkResults.h"

#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>

namespace kinonav {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Database {
  sqlite3* db = nullptr;
  std::string path;
  ~Database() {
    if (db) sqlite3_close(db);
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path + ": " + what + (db ? std::string(": ") + sqlite3_errmsg(db) : std::string()));
  }
};

struct Statement {
  sqlite3_stmt* stmt = nullptr;
  Statement(const Database& d, const std::string& sql) {
    if (sqlite3_prepare_v2(d.db, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) d.fail("cannot query '" + sql + "'");
  }
  ~Statement() { sqlite3_finalize(stmt); }
  bool step(const Database& d) {
    const int rc = sqlite3_step(stmt);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    d.fail("query failed");
  }
  double real(int i) const { return sqlite3_column_type(stmt, i) == SQLITE_NULL ? kNaN : sqlite3_column_double(stmt, i); }
  long integer(int i) const { return static_cast<long>(sqlite3_column_int64(stmt, i)); }
  bool boolean(int i) const { return sqlite3_column_type(stmt, i) != SQLITE_NULL && sqlite3_column_int64(stmt, i) != 0; }
  std::string text(int i) const {
    const unsigned char* t = sqlite3_column_text(stmt, i);
    return t ? reinterpret_cast<const char*>(t) : "";
  }
};

std::set<std::string> columnsOf(const Database& d, const std::string& table) {
  std::set<std::string> out;
  Statement s(d, "PRAGMA table_info(" + table + ")");
  while (s.step(d)) out.insert(s.text(1));
  return out;
}

std::string label(const std::string& name) {
  for (const char* prefix : {"geometric_", "control_"}) {
    const std::string p(prefix);
    if (name.compare(0, p.size(), p) == 0) return name.substr(p.size());
  }
  return name;
}

}  // namespace

BenchmarkResults readBenchmarkDatabase(const std::string& dbPath) {
  Database d;
  d.path = dbPath;
  if (!std::filesystem::exists(dbPath)) throw std::runtime_error(dbPath + ": no such database");
  if (sqlite3_open_v2(dbPath.c_str(), &d.db, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) d.fail("cannot open");

  const std::set<std::string> runCols = columnsOf(d, "runs");
  const std::set<std::string> expCols = columnsOf(d, "experiments");
  const std::vector<std::string> neededRuns = {"time", "solved", "valid", "duration", "effort", "soft_cost",
                                               "kinodynamic_cost", "path_length", "min_clearance", "speed_violation",
                                               "acceleration_violation"};
  const std::vector<std::string> neededExp = {"problem", "map", "start_x", "start_y", "start_yaw", "goal_x",
                                              "goal_y", "goal_yaw", "straight_distance"};
  std::string missing;
  for (const auto& c : neededRuns)
    if (!runCols.count(c)) missing += (missing.empty() ? "" : ", ") + ("runs." + c);
  for (const auto& c : neededExp)
    if (!expCols.count(c)) missing += (missing.empty() ? "" : ", ") + ("experiments." + c);
  if (!missing.empty())
    throw std::runtime_error(dbPath + ": not a kinonav benchmark database (missing columns " + missing + ")");

  BenchmarkResults out;
  {
    const std::string version = expCols.count("ompl_version") ? "'OMPL ' || ompl_version" : "version";
    Statement s(d,
                "SELECT id, problem, map, start_x, start_y, start_yaw, goal_x, goal_y, goal_yaw, straight_distance, "
                "hostname, cpuinfo, date, " + version + " FROM experiments ORDER BY id");
    while (s.step(d)) {
      BenchmarkProblemRecord p;
      p.index = s.integer(1);
      p.map = s.text(2);
      p.start_x = s.real(3);
      p.start_y = s.real(4);
      p.start_yaw = s.real(5);
      p.goal_x = s.real(6);
      p.goal_y = s.real(7);
      p.goal_yaw = s.real(8);
      p.straight_distance = s.real(9);
      out.problems[p.index] = p;
      if (out.experiments++ == 0) {
        out.host = s.text(10);
        out.cpu = s.text(11);
        out.date = s.text(12);
        out.version = s.text(13);
      }
    }
  }
  {
    Statement s(d,
                "SELECT e.problem, p.name, r.time, r.solved, r.valid, r.duration, r.effort, r.soft_cost, "
                "r.kinodynamic_cost, r.path_length, r.min_clearance, r.speed_violation, r.acceleration_violation, "
                "e.timelimit FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                "JOIN experiments e ON r.experimentid = e.id ORDER BY p.id, r.id");
    while (s.step(d)) {
      BenchmarkRun r;
      r.problem = s.integer(0);
      r.planner = label(s.text(1));
      r.time = s.real(2);
      r.solved = s.boolean(3);
      r.valid = s.boolean(4);
      r.duration = s.real(5);
      r.effort = s.real(6);
      r.soft_cost = s.real(7);
      r.kinodynamic_cost = s.real(8);
      r.path_length = s.real(9);
      r.min_clearance = s.real(10);
      r.speed_violation = s.real(11);
      r.acceleration_violation = s.real(12);
      if (std::find(out.planners.begin(), out.planners.end(), r.planner) == out.planners.end())
        out.planners.push_back(r.planner);
      out.time_limits[r.planner] = s.real(13);
      out.runs.push_back(std::move(r));
    }
  }
  // OMPL writes the progress table only when some planner reported progress properties.
  if (columnsOf(d, "progress").count("best_cost")) {
    Statement s(d,
                "SELECT e.problem, p.name, r.id, g.time, g.best_cost FROM progress g JOIN runs r ON g.runid = r.id "
                "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id "
                "ORDER BY r.id, g.time");
    while (s.step(d)) {
      BenchmarkProgressPoint g;
      g.problem = s.integer(0);
      g.planner = label(s.text(1));
      g.run = s.integer(2);
      g.time = s.real(3);
      g.best_cost = s.real(4);
      out.progress.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace kinonav
