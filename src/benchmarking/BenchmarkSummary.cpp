#include "kinonav/benchmarking/BenchmarkSummary.h"

#include "kinonav/planning/PlannerRegistry.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

namespace kinonav {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<double> finite(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  return v;
}

/// Numbers for tables: "–" for NaN, 3 decimals below 100, 1 above.
std::string fmt(double v) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, std::abs(v) < 100.0 ? "%.3f" : "%.1f", v);
  return b;
}
std::string pct(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f %%", v);
  return b;
}
std::string pose(double x, double y) {
  char b[64];
  std::snprintf(b, sizeof b, "(%.2f, %.2f)", x, y);
  return b;
}
std::string seconds(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

/// Planner labels: the configuration's order, then any others found in the database.
std::vector<std::string> plannerOrder(const BenchmarkResults& r, const BenchmarkConfig& c) {
  std::vector<std::string> out;
  for (const auto& p : c.planners)
    if (std::find(r.planners.begin(), r.planners.end(), p.name) != r.planners.end()) out.push_back(p.name);
  for (const auto& p : r.planners)
    if (std::find(out.begin(), out.end(), p) == out.end()) out.push_back(p);
  return out;
}

const BenchmarkPlanner* findPlanner(const BenchmarkConfig& c, const std::string& label) {
  for (const auto& p : c.planners)
    if (p.name == label) return &p;
  return nullptr;
}

std::string kindOf(const BenchmarkConfig& c, const std::string& label) {
  const BenchmarkPlanner* p = findPlanner(c, label);
  if (!p || !PlannerRegistry::instance().has(p->planner)) return "?";
  return toString(PlannerRegistry::instance().entry(p->planner).kind);
}

double timeLimitOf(const BenchmarkResults& r, const BenchmarkConfig& c, const std::string& label) {
  if (const BenchmarkPlanner* p = findPlanner(c, label)) return c.timeLimitOf(*p);
  const auto it = r.time_limits.find(label);
  return it != r.time_limits.end() ? it->second : kNaN;
}

std::string paramsOf(const BenchmarkConfig& c, const std::string& label) {
  const BenchmarkPlanner* p = findPlanner(c, label);
  if (!p) return "";
  std::string s = p->planner;
  if (!p->params.empty()) {
    s += " (";
    bool first = true;
    for (const auto& [k, v] : p->params) {
      s += (first ? "" : ", ") + k + "=" + v;
      first = false;
    }
    s += ")";
  }
  return s;
}

}  // namespace

double median(std::vector<double> values) { return percentile(std::move(values), 50.0); }

double percentile(std::vector<double> values, double p) {
  values = finite(std::move(values));
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const double pos = std::clamp(p, 0.0, 100.0) / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (pos - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

PlannerStatistics plannerStatistics(const BenchmarkResults& results, const std::string& planner, long problem) {
  PlannerStatistics s;
  s.planner = planner;
  std::vector<double> time, cost, effort, duration, length, clearance;
  for (const BenchmarkRun& r : results.runs) {
    if (r.planner != planner || (problem >= 0 && r.problem != problem)) continue;
    ++s.runs;
    time.push_back(r.time);
    if (r.valid) ++s.valid;
    if (!r.solved) continue;
    ++s.solved;
    cost.push_back(r.kinodynamic_cost);
    effort.push_back(r.effort);
    duration.push_back(r.duration);
    length.push_back(r.path_length);
    clearance.push_back(r.min_clearance);
  }
  s.time_median = median(time);
  s.time_p95 = percentile(time, 95.0);
  s.cost_median = median(cost);
  s.effort_median = median(effort);
  s.duration_median = median(duration);
  s.length_median = median(length);
  s.clearance_median = median(clearance);
  return s;
}

std::vector<ComparableCost> comparableCosts(const BenchmarkResults& results, const BenchmarkConfig& config) {
  std::vector<ComparableCost> out;
  const std::string& ref = config.report.reference;
  if (ref.empty()) return out;
  const double tolerance = config.report.comparable_cost_tolerance;

  // Families: the configurations of each registry planner, by time limit.
  std::map<std::string, std::vector<const BenchmarkPlanner*>> families;
  std::vector<std::string> familyOrder;
  for (const BenchmarkPlanner& p : config.planners) {
    if (p.name == ref) continue;
    if (!families.count(p.planner)) familyOrder.push_back(p.planner);
    families[p.planner].push_back(&p);
  }
  for (auto& [name, members] : families)
    std::stable_sort(members.begin(), members.end(), [&](const BenchmarkPlanner* a, const BenchmarkPlanner* b) {
      return config.timeLimitOf(*a) < config.timeLimitOf(*b);
    });

  for (const auto& [index, problem] : results.problems) {
    const PlannerStatistics reference = plannerStatistics(results, ref, index);
    if (reference.solved == 0 || !std::isfinite(reference.cost_median)) continue;
    for (const std::string& family : familyOrder) {
      ComparableCost cc;
      cc.problem = index;
      cc.family = family;
      double bestRatio = std::numeric_limits<double>::infinity();
      for (const BenchmarkPlanner* member : families[family]) {
        const PlannerStatistics s = plannerStatistics(results, member->name, index);
        if (s.runs == 0) continue;
        cc.largest_time_limit = std::max(cc.largest_time_limit, config.timeLimitOf(*member));
        const double ratio = s.cost_median / reference.cost_median;
        if (std::isfinite(ratio) && ratio < bestRatio) {
          bestRatio = ratio;
          cc.best = member->name;
        }
        if (cc.reached_by.empty() && s.solved > 0 && 2 * s.valid >= s.runs && ratio <= 1.0 + tolerance) {
          cc.reached_by = member->name;
          cc.time_limit = config.timeLimitOf(*member);
          cc.median_time = s.time_median;
          cc.cost_ratio = ratio;
          cc.speedup = reference.time_median > 0.0 ? s.time_median / reference.time_median : kNaN;
        }
      }
      if (cc.reached_by.empty()) cc.cost_ratio = std::isfinite(bestRatio) ? bestRatio : kNaN;
      if (cc.largest_time_limit > 0.0) out.push_back(cc);
    }
  }
  return out;
}

std::string benchmarkSummaryMarkdown(const BenchmarkResults& results, const BenchmarkConfig& config,
                                     const SummaryContext& context) {
  std::ostringstream md;
  const std::vector<std::string> planners = plannerOrder(results, config);
  md << "# Benchmark `" << config.name << "`\n\n";
  if (!config.description.empty()) md << config.description << "\n\n";
  if (!context.command.empty()) md << "Made with: `" << context.command << "`\n\n";
  md << "- " << results.problems.size() << " problems, " << results.runs.size() << " runs, " << planners.size()
     << " planner configurations; host `" << results.host << "`, " << results.version << ", " << results.date << "\n";
  md << "- cost = J + rho T + rho_c J_c with rho = " << config.problem.rho << ", rho_c = " << config.problem.rho_c
     << "; J = integral |a|^2 dt of the executed (timed) solution, T its duration; geometric solutions timed by "
        "TimeParameterization\n";
  md << "- solved = exact solution; valid = solved, collision-free ("
     << (config.problem.collision_check == CollisionCheckKind::Footprint ? "footprint" : "centre on the costmap")
     << ") and within max_vel_x / acc_lim_x; time statistics over all runs, solution medians over solved runs\n";
  if (!context.missing_problems.empty()) {
    md << "- **incomplete**: no logs for problem(s)";
    for (long p : context.missing_problems) md << " " << p;
    md << " (merge every shard's logs first)\n";
  }
  md << "\n## Planners (all problems)\n\n";
  md << "| planner | configuration | kind | time limit (s) | runs | solved | valid | time median (s) | time p95 (s) | "
        "kinodynamic cost (median) | effort J (median) | duration T (s, median) | length (m, median) | "
        "min clearance (m, median) |\n";
  md << "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const std::string& p : planners) {
    const PlannerStatistics s = plannerStatistics(results, p);
    md << "| " << p << " | " << paramsOf(config, p) << " | " << kindOf(config, p) << " | "
       << seconds(timeLimitOf(results, config, p)) << " | " << s.runs << " | " << pct(s.solvedPercent()) << " | "
       << pct(s.validPercent()) << " | " << fmt(s.time_median) << " | " << fmt(s.time_p95) << " | "
       << fmt(s.cost_median) << " | " << fmt(s.effort_median) << " | " << fmt(s.duration_median) << " | "
       << fmt(s.length_median) << " | " << fmt(s.clearance_median) << " |\n";
  }

  // Per problem: one table per measure, planners as columns.
  struct Measure {
    const char* title;
    std::function<std::string(const PlannerStatistics&)> value;
  };
  const std::vector<Measure> measures = {
      {"Executed duration T (s), median of solved runs", [](const PlannerStatistics& s) { return fmt(s.duration_median); }},
      {"Effort J, median of solved runs", [](const PlannerStatistics& s) { return fmt(s.effort_median); }},
      {"Kinodynamic cost J + rho T + rho_c J_c, median of solved runs",
       [](const PlannerStatistics& s) { return fmt(s.cost_median); }},
      {"Planning time (s), median of all runs", [](const PlannerStatistics& s) { return fmt(s.time_median); }},
      {"Valid runs", [](const PlannerStatistics& s) { return s.runs ? pct(s.validPercent()) : std::string("–"); }},
  };
  md << "\n## Per problem\n";
  for (const Measure& m : measures) {
    md << "\n### " << m.title << "\n\n| # | map | start | goal | distance (m) |";
    for (const auto& p : planners) md << " " << p << " |";
    md << "\n|---:|---|---|---|---:|";
    for (std::size_t i = 0; i < planners.size(); ++i) md << "---:|";
    md << "\n";
    for (const auto& [index, problem] : results.problems) {
      md << "| " << index << " | " << problem.map << " | " << pose(problem.start_x, problem.start_y) << " | "
         << pose(problem.goal_x, problem.goal_y) << " | " << fmt(problem.straight_distance) << " |";
      for (const auto& p : planners) md << " " << m.value(plannerStatistics(results, p, index)) << " |";
      md << "\n";
    }
  }

  const std::vector<ComparableCost> comparisons = comparableCosts(results, config);
  if (!config.report.reference.empty()) {
    const double tol = config.report.comparable_cost_tolerance;
    md << "\n## Time to a comparable cost (reference `" << config.report.reference << "`)\n\n";
    md << "For each problem and planner family (one registry planner at several time limits): the first time limit "
          "at which the family's median kinodynamic cost is at most "
       << seconds(100.0 * tol) << " % above the reference's (lower counts too), with at least half of the runs "
          "valid; time / reference time = that configuration's median planning time / the reference's.\n\n";
    md << "| # | reference cost | reference time (s) | family | reached by | time limit (s) | cost ratio | "
          "median time (s) | time / reference time |\n|---:|---:|---:|---|---|---:|---:|---:|---:|\n";
    for (const ComparableCost& c : comparisons) {
      const PlannerStatistics ref = plannerStatistics(results, config.report.reference, c.problem);
      md << "| " << c.problem << " | " << fmt(ref.cost_median) << " | " << fmt(ref.time_median) << " | " << c.family
         << " | ";
      if (!c.reached_by.empty())
        md << c.reached_by << " | " << seconds(c.time_limit) << " | " << fmt(c.cost_ratio) << " | "
           << fmt(c.median_time) << " | " << fmt(c.speedup) << " |\n";
      else
        md << "none up to " << seconds(c.largest_time_limit) << " s | – | "
           << (c.best.empty() ? std::string("no solution") : fmt(c.cost_ratio) + " (best: " + c.best + ")")
           << " | – | – |\n";
    }
    if (comparisons.empty()) md << "| – | the reference solved no problem | | | | | | | |\n";
    // Per family over the problems.
    std::vector<std::string> families;
    for (const ComparableCost& c : comparisons)
      if (std::find(families.begin(), families.end(), c.family) == families.end()) families.push_back(c.family);
    if (!families.empty()) {
      md << "\n| family | problems | reached | median time / reference time where reached | "
            "median cost ratio where not reached | largest time limit (s) |\n|---|---:|---:|---:|---:|---:|\n";
      for (const std::string& f : families) {
        std::size_t problems = 0, reached = 0;
        std::vector<double> speedups, ratios;
        double largest = 0.0;
        for (const ComparableCost& c : comparisons) {
          if (c.family != f) continue;
          ++problems;
          largest = std::max(largest, c.largest_time_limit);
          if (!c.reached_by.empty()) {
            ++reached;
            speedups.push_back(c.speedup);
          } else {
            ratios.push_back(c.cost_ratio);
          }
        }
        md << "| " << f << " | " << problems << " | " << reached << " | " << fmt(median(speedups)) << " | "
           << fmt(median(ratios)) << " | " << seconds(largest) << " |\n";
      }
    }
  }
  return md.str();
}

std::string benchmarkSummaryJson(const BenchmarkResults& results, const BenchmarkConfig& config,
                                 const SummaryContext& context) {
  using nlohmann::json;
  const auto num = [](double v) -> json { return std::isfinite(v) ? json(v) : json(nullptr); };
  const auto stats = [&](const PlannerStatistics& s) {
    return json{{"runs", s.runs},
                {"solved", s.solved},
                {"valid", s.valid},
                {"time_median", num(s.time_median)},
                {"time_p95", num(s.time_p95)},
                {"kinodynamic_cost_median", num(s.cost_median)},
                {"effort_median", num(s.effort_median)},
                {"duration_median", num(s.duration_median)},
                {"path_length_median", num(s.length_median)},
                {"min_clearance_median", num(s.clearance_median)}};
  };
  json j;
  j["benchmark"] = config.name;
  j["command"] = context.command;
  j["missing_problems"] = context.missing_problems;
  j["host"] = results.host;
  j["planners"] = json::array();
  for (const auto& p : plannerOrder(results, config)) {
    json e = stats(plannerStatistics(results, p));
    e["planner"] = p;
    e["time_limit"] = num(timeLimitOf(results, config, p));
    e["kind"] = kindOf(config, p);
    e["per_problem"] = json::object();
    for (const auto& [index, problem] : results.problems)
      e["per_problem"][std::to_string(index)] = stats(plannerStatistics(results, p, index));
    j["planners"].push_back(e);
  }
  j["problems"] = json::array();
  for (const auto& [index, p] : results.problems)
    j["problems"].push_back({{"index", index},
                             {"map", p.map},
                             {"start", {p.start_x, p.start_y, p.start_yaw}},
                             {"goal", {p.goal_x, p.goal_y, p.goal_yaw}},
                             {"straight_distance", p.straight_distance}});
  j["comparable_cost"] = json::array();
  for (const ComparableCost& c : comparableCosts(results, config))
    j["comparable_cost"].push_back({{"problem", c.problem},
                                    {"family", c.family},
                                    {"reached_by", c.reached_by},
                                    {"time_limit", c.time_limit},
                                    {"median_time", num(c.median_time)},
                                    {"cost_ratio", num(c.cost_ratio)},
                                    {"speedup", num(c.speedup)},
                                    {"best", c.best},
                                    {"largest_time_limit", c.largest_time_limit}});
  return j.dump(2) + "\n";
}

}  // namespace kinonav
