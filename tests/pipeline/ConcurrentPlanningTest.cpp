// Planners solving independent problems in parallel threads on one shared costmap, as an OMPL
// benchmark with threads or an application with several planning requests does: every
// deterministic planner must give, in each thread, exactly the trajectory it gives alone. Run
// under ThreadSanitizer by `make test-tsan` (CMake preset tsan), which also catches races that do
// not change the result.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/pipeline/PlanQuery.h"
#include "kinonav/robot/RobotModel.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <thread>
#include <vector>

namespace kinonav {
namespace {

struct Job {
  std::string name;
  PlanQuery query;
  bool deterministic = true;  ///< SST's result depends on how many iterations fit in its time limit
};

std::vector<Job> jobs() {
  auto make = [](const std::string& planner, std::vector<double> start, std::vector<double> goal,
                 std::map<std::string, std::string> params = {}) {
    PlanQuery q;
    q.planner = planner;
    q.start = std::move(start);
    q.goal = std::move(goal);
    q.params = std::move(params);
    q.time_limit = 5.0;
    return q;
  };
  std::vector<Job> out = {
      {"kinodynamic_astar isotropic", make("kinodynamic_astar", {2, 2}, {8, 6}, {{"model", "isotropic"}})},
      {"kinodynamic_astar omni", make("kinodynamic_astar", {14.975, 7.575, 0}, {8.625, 12.225, 1.5}, {{"model", "omni"}})},
      {"kinodynamic_astar isotropic far", make("kinodynamic_astar", {1.725, 5.425}, {9.675, 6.025}, {{"model", "isotropic"}})},
      {"grid_astar", make("grid_astar", {1.225, 19.075}, {9.675, 6.025})},
  };
  Job teb{"kinodynamic_astar + TEB", make("kinodynamic_astar", {2, 2}, {8, 6}, {{"model", "isotropic"}})};
  TebConfig config;
  config.time_budget = 0.0;  // no wall-clock stop: the same iterations in every thread
  teb.query.teb = config;
  out.push_back(teb);
  Job sst{"sst", make("sst", {2, 2}, {8, 6})};
  sst.query.time_limit = 0.5;
  sst.deterministic = false;
  out.push_back(sst);
  return out;
}

void expectSameTrajectory(const Trajectory& a, const Trajectory& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const TrajectorySample &p = a.samples()[i], &q = b.samples()[i];
    // Bit for bit: the threads run the same code on the same data.
    ASSERT_TRUE(p.t == q.t && p.x == q.x && p.y == q.y && p.yaw == q.yaw && p.vx == q.vx && p.vy == q.vy)
        << what << ": sample " << i << " differs";
  }
}

TEST(ConcurrentPlanning, EveryThreadGetsTheTrajectoryItGetsAlone) {
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const auto costmap = std::make_shared<const Costmap>(loadMap(test::sourcePath("maps/polygon_world_20m.yaml")), robot,
                                                       CostmapParams{});
  const std::vector<Job> all = jobs();

  std::vector<PlanOutcome> alone;
  for (const Job& j : all) alone.push_back(planQuery(costmap, robot, j.query));

  // Four threads, each running every job in a different order, so that different planners run at
  // the same time on the shared costmap.
  constexpr int kThreads = 4;
  std::vector<std::vector<PlanOutcome>> results(kThreads, std::vector<PlanOutcome>(all.size()));
  std::vector<std::string> errors(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      try {
        for (std::size_t k = 0; k < all.size(); ++k) {
          const std::size_t j = (k + static_cast<std::size_t>(t)) % all.size();
          results[t][j] = planQuery(costmap, robot, all[j].query);
        }
      } catch (const std::exception& e) {
        errors[t] = e.what();
      }
    });
  for (auto& th : threads) th.join();

  for (int t = 0; t < kThreads; ++t) {
    ASSERT_EQ(errors[t], "") << "thread " << t;
    for (std::size_t j = 0; j < all.size(); ++j) {
      const std::string what = all[j].name + ", thread " + std::to_string(t);
      const PlanOutcome& got = results[t][j];
      // SST may end with an approximate path within its 0.5 s on a loaded machine; it must still
      // return one, in every thread.
      EXPECT_FALSE(got.report.trajectory.empty()) << what;
      if (!all[j].deterministic) continue;
      ASSERT_EQ(alone[j].report.status, PlanStatus::Exact) << all[j].name;
      EXPECT_LE(std::hypot(got.report.trajectory.back().x - all[j].query.goal[0],
                           got.report.trajectory.back().y - all[j].query.goal[1]),
                0.15)
          << what;
      EXPECT_EQ(got.report.status, alone[j].report.status) << what;
      EXPECT_EQ(got.report.cost, alone[j].report.cost) << what;
      expectSameTrajectory(got.report.trajectory, alone[j].report.trajectory, what);
    }
  }
}

}  // namespace
}  // namespace kinonav
