// planQuery (the query `kinonav plan` and the Python module run) and planJson: validation naming the
// field, the planning model chosen, via-point legs joined, the TEB back end, plan.json's keys.

#include "kinonav/pipeline/PlanQuery.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include "TestSupport.h"

#include <ompl/util/Console.h>
#include <gtest/gtest.h>

#include <cmath>

namespace kinonav {
namespace {

ViaPoint viaPoint(double x, double y) {
  ViaPoint v;
  v.x = x, v.y = y;
  return v;
}

class PlanQueryTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    robot_ = new RobotModel(RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml")));
    costmap_ = new std::shared_ptr<const Costmap>(std::make_shared<Costmap>(
        loadMap(test::sourcePath("maps/polygon_world_20m.yaml")), *robot_, CostmapParams{}));
  }
  static void TearDownTestSuite() {
    delete costmap_;
    delete robot_;
  }
  static PlanQuery query(const std::string& planner = "kinodynamic_astar") {
    PlanQuery q;
    q.start = {2.0, 2.0};
    q.goal = {8.0, 6.0};
    q.planner = planner;
    q.source = "test query";
    return q;
  }
  static PlanOutcome plan(const PlanQuery& q) { return planQuery(*costmap_, *robot_, q); }
  /// The field of the InputError planQuery throws ("" when it throws none).
  static std::string badField(const PlanQuery& q) {
    try {
      plan(q);
    } catch (const InputError& e) {
      EXPECT_EQ(e.source(), "test query");
      return e.field();
    }
    return "";
  }
  static RobotModel* robot_;
  static std::shared_ptr<const Costmap>* costmap_;
};
RobotModel* PlanQueryTest::robot_ = nullptr;
std::shared_ptr<const Costmap>* PlanQueryTest::costmap_ = nullptr;

TEST_F(PlanQueryTest, BadQueriesNameTheField) {
  PlanQuery q = query();
  q.start = {2.0, 2.0, 0.0, 1.0};
  EXPECT_EQ(badField(q), "start");
  q = query(), q.goal = {8.0};
  EXPECT_EQ(badField(q), "goal");
  q = query(), q.goal = {8.0, NAN};
  EXPECT_EQ(badField(q), "goal");
  q = query(), q.time_limit = 0.0;
  EXPECT_EQ(badField(q), "time_limit");
  q = query(), q.goal_tolerance = -1.0;
  EXPECT_EQ(badField(q), "goal_tolerance");
  q = query(), q.rho_c = -0.5;
  EXPECT_EQ(badField(q), "rho_c");
  q = query("grid_astar"), q.start = {2.0, 2.0, 0.0, 0.3, 0.0};
  EXPECT_EQ(badField(q), "start");  // geometric planners plan from rest
  q = query("grid_astar"), q.model = PlanningModel::Omni;
  EXPECT_EQ(badField(q), "model");
  q = query("grid_astar"), q.via = {viaPoint(5.0, 2.5)};
  EXPECT_EQ(badField(q), "via");
  q = query(), q.model = PlanningModel::Isotropic, q.hard_constraint = HardConstraint::Footprint;
  EXPECT_EQ(badField(q), "hard_constraint");  // the isotropic model plans no yaw
  q = query("grid_astar"), q.hard_constraint = HardConstraint::Footprint;
  EXPECT_EQ(badField(q), "hard_constraint");  // nor does the plane space
  q = query(), q.hard_constraint = HardConstraint::Footprint, q.hard_margin = -0.1;
  EXPECT_EQ(badField(q), "hard_margin");
}

// The paper's constraint (the centre's cell below 253) keeps only the inscribed disc clear: on the
// bundled 30 m map the omni plan's footprint touches the polygons at its planned yaw (clearance 0,
// the soft cost alone keeps the corners off). "circumscribed" and "footprint" hold the footprint
// clear by their margin at every output sample.
TEST_F(PlanQueryTest, FootprintAndCircumscribedConstraintsKeepTheMargin) {
  const auto map30 = std::make_shared<const Costmap>(loadMap(test::sourcePath("maps/polygon_world_30m.yaml")),
                                                     *robot_, CostmapParams{});
  PlanQuery q = query();
  q.start = {2.0, 2.0, 0.785}, q.goal = {28.0, 28.0, 0.785};
  const PlanOutcome paper = planQuery(map30, *robot_, q);
  ASSERT_EQ(paper.report.status, PlanStatus::Exact);
  EXPECT_EQ(paper.hard_constraint, HardConstraint::Inscribed);
  EXPECT_LT(paper.report.min_clearance_m, 0.01);  // the case the other constraints are for
  for (HardConstraint c : {HardConstraint::Circumscribed, HardConstraint::Footprint}) {
    q.hard_constraint = c;
    const PlanOutcome o = planQuery(map30, *robot_, q);
    ASSERT_EQ(o.report.status, PlanStatus::Exact) << toString(c);
    EXPECT_EQ(o.hard_constraint, c);
    // The margin is held between the checked states (half a cell apart): allow a centimetre.
    EXPECT_GE(o.report.min_clearance_m, q.hard_margin - 0.01) << toString(c);
    EXPECT_LE(o.report.duration_s, 1.1 * paper.report.duration_s) << toString(c);
    EXPECT_NE(planJson(o).find(std::string("\"hard_constraint\": \"") + toString(c) + "\""), std::string::npos);
  }
}

TEST_F(PlanQueryTest, ThePlanningModelFollowsThePlannerAndItsParameters) {
  EXPECT_EQ(plan(query()).model, "omni");
  PlanQuery q = query();
  q.params = {{"model", "isotropic"}};
  const PlanOutcome iso = plan(q);
  EXPECT_EQ(iso.model, "isotropic");
  q.model = PlanningModel::Omni;  // the explicit model wins over the parameter
  EXPECT_EQ(plan(q).model, "omni");
  EXPECT_EQ(plan(query("grid_astar")).model, "plane");
  q = query("grid_astar");
  q.space = GeometricSpace::SE2;
  EXPECT_EQ(plan(q).model, "se2");
}

TEST_F(PlanQueryTest, ReachesTheGoalFromTheStartAtRest) {
  for (const char* planner : {"kinodynamic_astar", "grid_astar"}) {
    const PlanOutcome o = plan(query(planner));
    ASSERT_EQ(o.report.status, PlanStatus::Exact) << planner;
    const Trajectory& t = o.report.trajectory;
    EXPECT_DOUBLE_EQ(t.front().x, 2.0);
    EXPECT_DOUBLE_EQ(t.front().y, 2.0);
    EXPECT_LE(std::hypot(t.back().x - 8.0, t.back().y - 6.0), 0.1 + 1e-9) << planner;
    EXPECT_LE(std::hypot(t.back().vx, t.back().vy), 1e-6) << planner;
    EXPECT_FALSE(o.teb);
  }
}

TEST_F(PlanQueryTest, ViaPointLegsAreJoinedAndRefinedByTeb) {
  PlanQuery q = query();
  q.via = {viaPoint(5.0, 2.5)};
  TebConfig teb;
  teb.time_budget = 0.0;
  q.teb = teb;
  const PlanOutcome o = plan(q);
  ASSERT_TRUE(o.teb);
  // The front end stops at the via point (a leg ends at rest there) and times run on across legs.
  const Trajectory& front = o.front_end;
  double nearest = INFINITY;
  for (std::size_t i = 0; i < front.size(); ++i) {
    nearest = std::min(nearest, std::hypot(front.samples()[i].x - 5.0, front.samples()[i].y - 2.5));
    if (i > 0) {
      EXPECT_GT(front.samples()[i].t, front.samples()[i - 1].t);
    }
  }
  EXPECT_LE(nearest, 0.1 + 1e-9);
  EXPECT_GT(o.teb_report.poses, 0);
  EXPECT_LE(std::hypot(o.report.trajectory.back().x - 8.0, o.report.trajectory.back().y - 6.0), 0.15);
  // The metrics are the refined trajectory's.
  EXPECT_NEAR(o.report.duration_s, o.report.trajectory.duration(), 1e-9);
}

TEST_F(PlanQueryTest, PlanJsonHasPlanJsonsKeys) {
  const std::string json = planJson(plan(query()));
  for (const char* key : {"status", "planner", "model", "planning_time_s", "duration_s", "effort", "cost", "length_m",
                          "trajectory_length_m", "min_clearance_m", "expansions", "samples", "goal_distance"})
    EXPECT_CONTAINS(json, std::string("\"") + key + "\":");
  EXPECT_CONTAINS(json, "\"status\": \"exact\"");
  EXPECT_EQ(json.find("\"teb\""), std::string::npos);
  PlanQuery q = query("teb_refine");
  q.params = {{"time_budget", "0"}};
  const std::string refined = planJson(plan(q));
  EXPECT_CONTAINS(refined, "\"refined\":");
  EXPECT_CONTAINS(refined, "\"teb\":");
}

TEST_F(PlanQueryTest, GoalInCollisionIsNoSolution) {
  PlanQuery q = query();
  q.goal = {3.5, 16.0};  // inside an obstacle of the 20 m polygon world
  EXPECT_THROW(plan(q), NoSolutionError);
}

}  // namespace
}  // namespace kinonav
