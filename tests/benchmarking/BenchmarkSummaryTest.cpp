#include "kinonav/benchmarking/BenchmarkSummary.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinonav {
namespace {

TEST(BenchmarkSummary, PercentilesInterpolateLikeNumpy) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_DOUBLE_EQ(median({3.0}), 3.0);
  EXPECT_DOUBLE_EQ(median({4.0, 1.0}), 2.5);
  EXPECT_DOUBLE_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 95.0), 4.8);  // numpy.percentile([1..5], 95)
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile({1, 2, 3, 4, 5}, 100.0), 5.0);
  EXPECT_DOUBLE_EQ(median({1.0, NAN, 3.0}), 2.0);  // NaNs are ignored
  // Property: the p-th percentile has at most p % of the values strictly below it.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int k = 0; k < 200; ++k) {
    std::vector<double> v(1 + k % 17);
    for (double& x : v) x = u(rng);
    const double p = 100.0 * (k % 11) / 10.0;
    const double q = percentile(v, p);
    const auto below = std::count_if(v.begin(), v.end(), [&](double x) { return x < q - 1e-12; });
    const auto atMost = std::count_if(v.begin(), v.end(), [&](double x) { return x <= q + 1e-12; });
    ASSERT_LE(below, std::ceil(p / 100.0 * (v.size() - 1)) + 1e-9);
    ASSERT_GE(atMost, std::floor(p / 100.0 * (v.size() - 1)) + 1);
  }
}

BenchmarkRun run(long problem, const std::string& planner, double time, bool solved, bool valid, double cost) {
  BenchmarkRun r;
  r.problem = problem;
  r.planner = planner;
  r.time = time;
  r.solved = solved;
  r.valid = valid;
  r.kinodynamic_cost = solved ? cost : NAN;
  r.effort = solved ? cost / 2 : NAN;
  r.duration = solved ? cost / 3 : NAN;
  return r;
}

BenchmarkConfig config() {
  BenchmarkConfig c;
  c.name = "x";
  c.time_limit = 1.0;
  BenchmarkPlanner ka;
  ka.name = "ka";
  ka.planner = "kinodynamic_astar";
  BenchmarkPlanner s1, s5, s20;
  s1.name = "sst1";
  s1.planner = "sst";
  s1.time_limit = 1.0;
  s5 = s1;
  s5.name = "sst5";
  s5.time_limit = 5.0;
  s20 = s1;
  s20.name = "sst20";
  s20.time_limit = 20.0;
  c.planners = {ka, s20, s1, s5};  // the family is ordered by time limit, not by file order
  c.report.reference = "ka";
  c.report.comparable_cost_tolerance = 0.1;
  return c;
}

TEST(BenchmarkSummary, StatisticsAndTheComparableCostSearch) {
  BenchmarkResults r;
  r.problems[0].index = 0;
  r.problems[1].index = 1;
  r.planners = {"ka", "sst1", "sst5", "sst20"};
  for (int k = 0; k < 4; ++k) {
    r.runs.push_back(run(0, "ka", 0.1 + 0.01 * k, true, true, 10.0));
    r.runs.push_back(run(1, "ka", 0.2, true, true, 20.0));
    r.runs.push_back(run(0, "sst1", 1.0, k < 2, k < 2, 15.0));  // 50 % valid, 1.5x
    r.runs.push_back(run(0, "sst5", 5.0, true, k < 3, 10.5));   // within 10 %
    r.runs.push_back(run(0, "sst20", 20.0, true, true, 10.2));
    r.runs.push_back(run(1, "sst1", 1.0, false, false, 0.0));
    r.runs.push_back(run(1, "sst5", 5.0, true, k == 0, 21.0));  // 25 % valid: not enough
    r.runs.push_back(run(1, "sst20", 20.0, true, true, 30.0));  // too expensive
  }
  const PlannerStatistics ka = plannerStatistics(r, "ka", 0);
  EXPECT_EQ(ka.runs, 4u);
  EXPECT_DOUBLE_EQ(ka.time_median, 0.115);
  EXPECT_DOUBLE_EQ(ka.cost_median, 10.0);
  const PlannerStatistics sst1 = plannerStatistics(r, "sst1");
  EXPECT_EQ(sst1.runs, 8u);
  EXPECT_EQ(sst1.solved, 2u);
  EXPECT_DOUBLE_EQ(sst1.solvedPercent(), 25.0);
  EXPECT_DOUBLE_EQ(sst1.cost_median, 15.0);  // over solved runs only
  EXPECT_DOUBLE_EQ(sst1.effort_median, 7.5);

  const std::vector<ComparableCost> cc = comparableCosts(r, config());
  ASSERT_EQ(cc.size(), 2u);
  EXPECT_EQ(cc[0].problem, 0);
  EXPECT_EQ(cc[0].family, "sst");
  EXPECT_EQ(cc[0].reached_by, "sst5");
  EXPECT_DOUBLE_EQ(cc[0].time_limit, 5.0);
  EXPECT_NEAR(cc[0].cost_ratio, 1.05, 1e-12);
  EXPECT_NEAR(cc[0].speedup, 5.0 / 0.115, 1e-9);
  EXPECT_EQ(cc[1].problem, 1);
  EXPECT_EQ(cc[1].reached_by, "");
  EXPECT_EQ(cc[1].best, "sst5");
  EXPECT_NEAR(cc[1].cost_ratio, 1.05, 1e-12);
  EXPECT_DOUBLE_EQ(cc[1].largest_time_limit, 20.0);

  SummaryContext ctx;
  ctx.command = "kinonav bench x.yaml";
  ctx.missing_problems = {7};
  const std::string md = benchmarkSummaryMarkdown(r, config(), ctx);
  for (const char* part : {"# Benchmark `x`", "kinonav bench x.yaml", "| ka |", "| sst20 |", "problem(s) 7",
                           "Time to a comparable cost", "| 0 | 10.000 | 0.115 | sst | sst5 | 5 | 1.050 |"})
    EXPECT_NE(md.find(part), std::string::npos) << part << "\n" << md;
  // Planner order follows the file.
  EXPECT_LT(md.find("| sst20 |"), md.find("| sst1 |"));
  const std::string json = benchmarkSummaryJson(r, config(), ctx);
  EXPECT_NE(json.find("\"reached_by\": \"sst5\""), std::string::npos) << json;
}

}  // namespace
}  // namespace kinonav
