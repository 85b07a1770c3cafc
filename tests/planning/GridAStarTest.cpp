#include "kinonav/planning/GridAStar.h"

#include "TestSupport.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <sstream>

using namespace kinonav;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using Status = ob::PlannerStatus::StatusType;

namespace {

/// A blocked/free grid read straight from a MovingAI .map (row 0 = top), independent of MapIO.
struct TestGrid {
  int width = 0, height = 0;
  std::vector<char> blocked;  // indexed [row * width + col], row 0 = top
  bool isBlocked(int col, int row) const {
    return col < 0 || row < 0 || col >= width || row >= height || blocked[row * width + col];
  }
};

TestGrid readMovingAi(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  TestGrid g;
  std::string word;
  in >> word >> word;  // type octile
  in >> word >> g.height >> word >> g.width >> word;  // height H width W map
  g.blocked.resize(static_cast<std::size_t>(g.width) * g.height);
  for (int r = 0; r < g.height; ++r) {
    std::string line;
    in >> line;
    EXPECT_EQ(static_cast<int>(line.size()), g.width);
    for (int c = 0; c < g.width; ++c) {
      const char ch = line[c];
      g.blocked[r * g.width + c] = !(ch == '.' || ch == 'G' || ch == 'S');
    }
  }
  return g;
}

struct ScenarioLine {
  int sx, sy, gx, gy;
  double optimal;
};

std::vector<ScenarioLine> readScenario(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::string line;
  std::getline(in, line);  // version 1
  std::vector<ScenarioLine> out;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::istringstream ss(line);
    int bucket, w, h;
    std::string map;
    ScenarioLine s;
    ss >> bucket >> map >> w >> h >> s.sx >> s.sy >> s.gx >> s.gy >> s.optimal;
    out.push_back(s);
  }
  return out;
}

/// Independent reference: Dijkstra over (col, row) with 8 moves, diagonal sqrt(2), no corner cutting,
/// each step multiplied by factor(cell entered).
double dijkstra(const TestGrid& g, int sc, int sr, int gc, int gr,
                const std::function<double(int, int)>& factor = nullptr) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(g.blocked.size(), inf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  dist[sr * g.width + sc] = 0.0;
  q.push({0.0, sr * g.width + sc});
  while (!q.empty()) {
    const auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int c = i % g.width, r = i / g.width;
    if (c == gc && r == gr) return d;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (!dr && !dc) continue;
        const int nc = c + dc, nr = r + dr;
        if (g.isBlocked(nc, nr)) continue;
        if (dc && dr && (g.isBlocked(c + dc, r) || g.isBlocked(c, r + dr))) continue;
        const double step = (dc && dr ? std::sqrt(2.0) : 1.0) * (factor ? factor(nc, nr) : 1.0);
        const int n = nr * g.width + nc;
        if (d + step < dist[n]) {
          dist[n] = d + step;
          q.push({dist[n], n});
        }
      }
  }
  return inf;
}

OccupancyGrid toOccupancy(const TestGrid& g, double resolution = 1.0) {
  OccupancyGrid grid(g.width, g.height, resolution);
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c)
      if (g.blocked[r * g.width + c]) grid.set(c, g.height - 1 - r, CellState::Occupied);
  return grid;
}

/// An R^2 (or SE(2)) problem over the grid's extent; the validity checker reads the test grid.
struct Problem {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<GridAStar> planner;
  bool se2 = false;

  Problem(const TestGrid& g, bool useSE2, double resolution = 1.0) : se2(useSE2) {
    ob::RealVectorBounds b(2);
    b.setLow(0, 0.0);
    b.setLow(1, 0.0);
    b.setHigh(0, g.width * resolution);
    b.setHigh(1, g.height * resolution);
    ob::StateSpacePtr space;
    if (useSE2) {
      auto s = std::make_shared<ob::SE2StateSpace>();
      s->setBounds(b);
      space = s;
    } else {
      auto s = std::make_shared<ob::RealVectorStateSpace>(2);
      s->setBounds(b);
      space = s;
    }
    si = std::make_shared<ob::SpaceInformation>(space);
    const TestGrid* grid = &g;
    si->setStateValidityChecker([grid, useSE2, resolution](const ob::State* s) {
      double x, y;
      if (useSE2) {
        x = s->as<ob::SE2StateSpace::StateType>()->getX();
        y = s->as<ob::SE2StateSpace::StateType>()->getY();
      } else {
        x = s->as<ob::RealVectorStateSpace::StateType>()->values[0];
        y = s->as<ob::RealVectorStateSpace::StateType>()->values[1];
      }
      const int c = static_cast<int>(std::floor(x / resolution));
      const int r = grid->height - 1 - static_cast<int>(std::floor(y / resolution));
      return !grid->isBlocked(c, r);
    });
    si->setup();
    pdef = std::make_shared<ob::ProblemDefinition>(si);
    planner = std::make_shared<GridAStar>(si);
    planner->params().setParam("resolution", std::to_string(resolution));
  }

  ob::ScopedState<> state(double x, double y, double yaw = 0.0) const {
    ob::ScopedState<> s(si);
    s[0] = x;
    s[1] = y;
    if (se2) s[2] = yaw;
    return s;
  }
  /// MovingAI cell (col, row from top) -> centre in the world.
  ob::ScopedState<> cellState(const TestGrid& g, int col, int row, double res = 1.0) const {
    return state((col + 0.5) * res, (g.height - 1 - row + 0.5) * res);
  }
  Status solve(const ob::ScopedState<>& start, const ob::ScopedState<>& goal, double seconds = 30.0) {
    pdef->clearSolutionPaths();
    pdef->clearStartStates();
    pdef->setStartAndGoalStates(start, goal, 1e-9);
    planner->clear();
    planner->setProblemDefinition(pdef);
    return planner->solve(seconds);
  }
  og::PathGeometric& path() const { return *pdef->getSolutionPath()->as<og::PathGeometric>(); }
};

/// Planar length of a geometric path (SE(2)'s distance also counts yaw).
double planarLength(const og::PathGeometric& p) {
  double len = 0.0;
  for (std::size_t i = 1; i < p.getStateCount(); ++i) {
    const auto* a = p.getState(i - 1);
    const auto* b = p.getState(i);
    const auto xy = [&](const ob::State* s) {
      if (auto* se = dynamic_cast<ob::SE2StateSpace*>(p.getSpaceInformation()->getStateSpace().get())) {
        (void)se;
        return Eigen::Vector2d(s->as<ob::SE2StateSpace::StateType>()->getX(), s->as<ob::SE2StateSpace::StateType>()->getY());
      }
      return Eigen::Vector2d(s->as<ob::RealVectorStateSpace::StateType>()->values[0],
                             s->as<ob::RealVectorStateSpace::StateType>()->values[1]);
    };
    len += (xy(b) - xy(a)).norm();
  }
  return len;
}

/// Every step between consecutive cell centres is one 8-connected move between free cells that
/// does not cut a corner.
void expectGridMoves(const TestGrid& g, const og::PathGeometric& p, double res = 1.0) {
  for (std::size_t i = 1; i < p.getStateCount(); ++i) {
    const ob::State* a = p.getState(i - 1);
    const ob::State* b = p.getState(i);
    const auto cell = [&](const ob::State* s, int& c, int& r) {
      const auto* se = dynamic_cast<ob::SE2StateSpace*>(p.getSpaceInformation()->getStateSpace().get());
      const double x = se ? s->as<ob::SE2StateSpace::StateType>()->getX() : s->as<ob::RealVectorStateSpace::StateType>()->values[0];
      const double y = se ? s->as<ob::SE2StateSpace::StateType>()->getY() : s->as<ob::RealVectorStateSpace::StateType>()->values[1];
      c = static_cast<int>(std::floor(x / res));
      r = g.height - 1 - static_cast<int>(std::floor(y / res));
    };
    int ca, ra, cb, rb;
    cell(a, ca, ra);
    cell(b, cb, rb);
    ASSERT_FALSE(g.isBlocked(cb, rb)) << "step " << i << " enters a blocked cell";
    const int dc = cb - ca, dr = rb - ra;
    ASSERT_LE(std::abs(dc), 1);
    ASSERT_LE(std::abs(dr), 1);
    if (dc && dr) {
      EXPECT_FALSE(g.isBlocked(ca + dc, ra)) << "corner cut at step " << i;
      EXPECT_FALSE(g.isBlocked(ca, ra + dr)) << "corner cut at step " << i;
    }
  }
}

TestGrid randomGrid(int w, int h, double density, std::mt19937& rng) {
  TestGrid g;
  g.width = w;
  g.height = h;
  g.blocked.resize(static_cast<std::size_t>(w) * h);
  std::bernoulli_distribution occ(density);
  for (auto& b : g.blocked) b = occ(rng);
  return g;
}

/// Goal region: the square [lo, hi]^2 (distance = Euclidean distance to it).
class BoxGoal : public ob::GoalRegion {
public:
  BoxGoal(const ob::SpaceInformationPtr& si, double lo, double hi) : ob::GoalRegion(si), lo_(lo), hi_(hi) {
    setThreshold(1e-9);  // GoalRegion compares distance < threshold
  }
  double distanceGoal(const ob::State* s) const override {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    const double dx = std::max({lo_ - v[0], 0.0, v[0] - hi_}), dy = std::max({lo_ - v[1], 0.0, v[1] - hi_});
    return std::hypot(dx, dy);
  }

private:
  double lo_, hi_;
};

/// A uniformly drawn free cell (col, row) of \p g (draws col, then row, until free).
void randomFreeCell(const TestGrid& g, std::mt19937& rng, int& col, int& row) {
  std::uniform_int_distribution<int> cols(0, g.width - 1), rows(0, g.height - 1);
  do {
    col = cols(rng), row = rows(rng);
  } while (g.isBlocked(col, row));
}

/// The costmap's traversable cells (< 253) as a test grid of \p g's size.
TestGrid traversableCells(const TestGrid& g, const Costmap& costmap) {
  TestGrid ref = g;
  for (int r = 0; r < g.height; ++r)
    for (int c = 0; c < g.width; ++c) ref.blocked[r * g.width + c] = costmap.cellCost(c, g.height - 1 - r) >= 253;
  return ref;
}

/// GridAStar's step factor 1 + w * cost / 252 of the cell (col, row from top).
std::function<double(int, int)> costFactor(const TestGrid& g, const Costmap& costmap, double w) {
  return [&g, &costmap, w](int c, int r) {
    return 1.0 + w * std::min<double>(costmap.cellCost(c, g.height - 1 - r), 252.0) / 252.0;
  };
}

/// The weighted cost of an R^2 path: each segment's length times the factor of the cell it ends in.
double weightedCost(const og::PathGeometric& path, const TestGrid& g, double res,
                    const std::function<double(int, int)>& factor) {
  double weighted = 0.0;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const auto* a = path.getState(i - 1)->as<ob::RealVectorStateSpace::StateType>();
    const auto* b = path.getState(i)->as<ob::RealVectorStateSpace::StateType>();
    const int c = static_cast<int>(std::floor(b->values[0] / res));
    const int r = g.height - 1 - static_cast<int>(std::floor(b->values[1] / res));
    weighted += std::hypot(b->values[0] - a->values[0], b->values[1] - a->values[1]) * factor(c, r);
  }
  return weighted;
}

class QuietOmpl : public ::testing::Test {
protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

}  // namespace

using GridAStarTest = QuietOmpl;

TEST_F(GridAStarTest, MatchesEveryOptimalLengthOfTheRandom32Scenario) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string dir = test::sharedMapsDir() + "/movingai/";
  const TestGrid g = readMovingAi(dir + "random-32-32-10.map");
  const auto lines = readScenario(dir + "random-32-32-10-random-1.scen");
  ASSERT_EQ(lines.size(), 461u);
  Problem checker(g, false);
  Problem fast(g, false);
  auto costmap = std::make_shared<Costmap>(toOccupancy(g), RobotModel::fromYaml(test::sourcePath("robots/point.yaml")),
                                           CostmapParams{0.0, 3.0, 1.0, -1.0, true});
  fast.planner->setCostmap(costmap);
  for (const auto& l : lines) {
    for (Problem* p : {&checker, &fast}) {
      ASSERT_EQ(Status(p->solve(p->cellState(g, l.sx, l.sy), p->cellState(g, l.gx, l.gy))), ob::PlannerStatus::EXACT_SOLUTION);
      EXPECT_NEAR(p->path().length(), l.optimal, 1e-4) << l.sx << "," << l.sy << " -> " << l.gx << "," << l.gy;
      expectGridMoves(g, p->path());
    }
  }
}

TEST_F(GridAStarTest, MatchesDijkstraOnWarehouseScenarioPairs) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string dir = test::sharedMapsDir() + "/movingai/";
  const TestGrid g = readMovingAi(dir + "warehouse-20-40-10-2-2.map");
  const auto lines = readScenario(dir + "warehouse-20-40-10-2-2-10000agents-1.scen");
  ASSERT_EQ(lines.size(), 10000u);
  Problem p(g, true);  // SE(2) this time
  int checked = 0;
  for (std::size_t i = 0; i < lines.size(); i += 40) {  // 250 pairs spread over the file
    const auto& l = lines[i];
    const double reference = dijkstra(g, l.sx, l.sy, l.gx, l.gy);
    ASSERT_TRUE(std::isfinite(reference));
    ASSERT_EQ(Status(p.solve(p.cellState(g, l.sx, l.sy), p.cellState(g, l.gx, l.gy))), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NEAR(planarLength(p.path()), reference, 1e-6) << "line " << i + 2;
    expectGridMoves(g, p.path());
    ++checked;
  }
  EXPECT_EQ(checked, 250);
}

TEST_F(GridAStarTest, RandomGridsAgreeWithDijkstraAndReportUnreachableGoals) {
  std::mt19937 rng(7);
  int reachable = 0, unreachable = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 30), h = 5 + static_cast<int>(rng() % 30);
    const TestGrid g = randomGrid(w, h, 0.1 + 0.3 * (trial % 4) / 3.0, rng);
    int sc, sr, gc, gr;
    randomFreeCell(g, rng, sc, sr);
    randomFreeCell(g, rng, gc, gr);
    const double reference = dijkstra(g, sc, sr, gc, gr);
    Problem p(g, trial % 2 == 1);
    const auto status = p.solve(p.cellState(g, sc, sr), p.cellState(g, gc, gr));
    if (std::isfinite(reference)) {
      ++reachable;
      ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "trial " << trial;
      EXPECT_NEAR(planarLength(p.path()), reference, 1e-9) << "trial " << trial;
      expectGridMoves(g, p.path());
    } else {
      ++unreachable;
      ASSERT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION) << "trial " << trial;
      EXPECT_TRUE(p.pdef->hasApproximateSolution());
      expectGridMoves(g, p.path());
    }
  }
  EXPECT_GT(reachable, 40);
  EXPECT_GT(unreachable, 5);
}

// One planner answering a sequence of queries on one grid (each search starts from the states the
// last left: finished ones, and ones stopped by the termination condition with open cells left)
// must give what a fresh planner gives: the Dijkstra length and the same number of expansions.
TEST_F(GridAStarTest, RepeatedQueriesOnOnePlannerMatchFreshPlanners) {
  std::mt19937 rng(23);
  for (int grid = 0; grid < 6; ++grid) {
    const int w = 20 + static_cast<int>(rng() % 50), h = 20 + static_cast<int>(rng() % 50);
    const TestGrid g = randomGrid(w, h, 0.25, rng);
    Problem reused(g, grid % 2 == 1);
    for (int query = 0; query < 25; ++query) {
      int sc, sr, gc, gr;
      randomFreeCell(g, rng, sc, sr);
      randomFreeCell(g, rng, gc, gr);
      const auto start = reused.cellState(g, sc, sr), goal = reused.cellState(g, gc, gr);
      if (query % 5 == 4) {  // stopped after its first poll: most of its cells stay open
        reused.pdef->clearSolutionPaths();
        reused.pdef->clearStartStates();
        reused.pdef->setStartAndGoalStates(start, goal, 1e-9);
        reused.planner->clear();
        int polls = 0;
        reused.planner->solve(ob::PlannerTerminationCondition([&polls] { return ++polls > 1; }));
        continue;
      }
      const Status status = reused.solve(start, goal);
      Problem fresh(g, grid % 2 == 1);
      ASSERT_EQ(Status(fresh.solve(start, goal)), status) << "grid " << grid << " query " << query;
      EXPECT_EQ(reused.planner->expansions(), fresh.planner->expansions()) << "grid " << grid << " query " << query;
      const double reference = dijkstra(g, sc, sr, gc, gr);
      if (std::isfinite(reference)) {
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "grid " << grid << " query " << query;
        EXPECT_NEAR(planarLength(reused.path()), reference, 1e-9) << "grid " << grid << " query " << query;
      }
    }
  }
}

// A planner moved to a costmap of the same number of cells but another shape keeps its arrays:
// what the last search set must still be reset.
TEST_F(GridAStarTest, ACostmapOfAnotherShapeAndTheSameCellCountStartsClean) {
  std::mt19937 rng(31);
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/point.yaml"));
  const TestGrid wide = randomGrid(60, 20, 0.1, rng), tall = randomGrid(20, 60, 0.1, rng);
  const CostmapParams params{0.5, 3.0, 1.0, -1.0, true};
  const TestGrid space = randomGrid(60, 60, 0.0, rng);  // the problems' bounds, valid everywhere
  const auto wideMap = std::make_shared<Costmap>(toOccupancy(wide), robot, params);
  const auto tallMap = std::make_shared<Costmap>(toOccupancy(tall), robot, params);
  Problem reused(space, false);
  reused.planner->setCostmap(wideMap);
  for (int query = 0; query < 20; ++query) {
    int sc, sr, gc, gr;
    randomFreeCell(wide, rng, sc, sr);
    randomFreeCell(wide, rng, gc, gr);
    reused.solve(reused.cellState(wide, sc, sr), reused.cellState(wide, gc, gr));  // leaves states on wide's rows
    randomFreeCell(tall, rng, sc, sr);
    randomFreeCell(tall, rng, gc, gr);
    reused.planner->setCostmap(tallMap);
    Problem fresh(space, false);
    fresh.planner->setCostmap(tallMap);
    const auto start = fresh.cellState(tall, sc, sr), goal = fresh.cellState(tall, gc, gr);
    const Status status = reused.solve(start, goal);
    ASSERT_EQ(Status(fresh.solve(start, goal)), status) << "query " << query;
    EXPECT_EQ(reused.planner->expansions(), fresh.planner->expansions()) << "query " << query;
    const double reference = dijkstra(traversableCells(tall, *tallMap), sc, sr, gc, gr);
    if (std::isfinite(reference)) {
      EXPECT_NEAR(planarLength(reused.path()), reference, 1e-9) << "query " << query;
    }
    reused.planner->setCostmap(wideMap);
  }
}

TEST_F(GridAStarTest, CostWeightFollowsTheWeightedDijkstra) {
  // A 40 x 20 map with a wall; the costmap inflates it, and cost_weight trades length for clearance.
  TestGrid g;
  g.width = 40;
  g.height = 20;
  g.blocked.assign(static_cast<std::size_t>(g.width) * g.height, 0);
  for (int r = 4; r < 20; ++r) g.blocked[r * g.width + 20] = 1;
  std::mt19937 rng(3);
  std::bernoulli_distribution occ(0.05);
  for (auto& b : g.blocked)
    if (occ(rng)) b = 1;
  const double res = 0.1;
  RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/point.yaml"));
  auto costmap = std::make_shared<Costmap>(toOccupancy(g, res), robot, CostmapParams{0.5, 3.0, 1.0, -1.0, true});
  for (double w : {0.0, 1.0, 5.0, 20.0}) {
    Problem p(g, false, res);
    p.planner->setCostmap(costmap);
    ASSERT_TRUE(p.planner->params().setParam("cost_weight", std::to_string(w)));
    const int sc = 2, sr = 2, gc = 37, gr = 17;
    ASSERT_FALSE(g.isBlocked(sc, sr));
    ASSERT_FALSE(g.isBlocked(gc, gr));
    const auto factor = costFactor(g, *costmap, w);
    const TestGrid ref = traversableCells(g, *costmap);
    const double reference = res * dijkstra(ref, sc, sr, gc, gr, factor);
    ASSERT_EQ(Status(p.solve(p.cellState(g, sc, sr, res), p.cellState(g, gc, gr, res))), ob::PlannerStatus::EXACT_SOLUTION);
    // Recompute the weighted cost of the returned path and compare.
    EXPECT_NEAR(weightedCost(p.path(), g, res, factor), reference, 1e-9) << "w = " << w;
    expectGridMoves(ref, p.path(), res);
  }
}

// Weighted step costs take many values, so the f of different paths come close: the open list's
// ties (f within 2^-36 relatively) must still leave every path's weighted cost optimal (the
// weighted Dijkstra's to 1e-9 over many random maps, weights and queries).
TEST_F(GridAStarTest, WeightedCostsOfRandomQueriesMatchTheWeightedDijkstra) {
  std::mt19937 rng(29);
  const double res = 0.1;
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/point.yaml"));
  int solved = 0;
  for (int map = 0; map < 12; ++map) {
    const TestGrid g = randomGrid(25 + static_cast<int>(rng() % 25), 25 + static_cast<int>(rng() % 25), 0.04, rng);
    auto costmap = std::make_shared<Costmap>(toOccupancy(g, res), robot, CostmapParams{0.6, 2.0 + map % 4, 1.0, -1.0, true});
    const TestGrid ref = traversableCells(g, *costmap);
    for (int query = 0; query < 8; ++query) {
      const double w = std::uniform_real_distribution<double>(0.3, 12.0)(rng);
      const auto factor = costFactor(g, *costmap, w);
      int sc, sr, gc, gr;
      randomFreeCell(ref, rng, sc, sr);
      randomFreeCell(ref, rng, gc, gr);
      const double reference = res * dijkstra(ref, sc, sr, gc, gr, factor);
      if (!std::isfinite(reference)) continue;
      Problem p(g, false, res);
      p.planner->setCostmap(costmap);
      p.planner->setCostWeight(w);
      ASSERT_EQ(Status(p.solve(p.cellState(g, sc, sr, res), p.cellState(g, gc, gr, res))),
                ob::PlannerStatus::EXACT_SOLUTION);
      EXPECT_NEAR(weightedCost(p.path(), g, res, factor), reference, 1e-9)
          << "map " << map << " query " << query << " w = " << w;
      ++solved;
    }
  }
  EXPECT_GT(solved, 60);
}

TEST_F(GridAStarTest, ExactStartAndGoalAreKeptAndYawOnlyChangesAtTheGoal) {
  TestGrid g;
  g.width = 10;
  g.height = 10;
  g.blocked.assign(100, 0);
  Problem p(g, true);
  const auto start = p.state(1.2, 1.7, 0.4);
  const auto goal = p.state(8.9, 6.1, -2.0);
  ASSERT_EQ(Status(p.solve(start, goal)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = p.path();
  ASSERT_GE(path.getStateCount(), 3u);
  EXPECT_EQ(p.si->distance(path.getState(0), start.get()), 0.0);
  EXPECT_EQ(p.si->distance(path.getState(path.getStateCount() - 1), goal.get()), 0.0);
  for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    EXPECT_DOUBLE_EQ(path.getState(i)->as<ob::SE2StateSpace::StateType>()->getYaw(), 0.4);
  // Cells (1,1) -> (8,6): 5 diagonal + 2 straight moves between centres, plus the two end offsets.
  const double centres = 5 * std::sqrt(2.0) + 2.0;
  const double ends = std::hypot(1.5 - 1.2, 1.5 - 1.7) + std::hypot(8.9 - 8.5, 6.1 - 6.5);
  EXPECT_NEAR(planarLength(path), centres + ends, 1e-12);
  EXPECT_TRUE(path.check());
}

TEST_F(GridAStarTest, StartNextToAnObstacleSkipsItsInvalidCentre) {
  // The checker blocks the left half of cell (1,1); the start is valid, the centre of its cell is not.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 5.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return !(v[0] >= 1.0 && v[0] <= 1.6 && v[1] >= 1.0 && v[1] < 2.0);
  });
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  start[0] = 1.8;
  start[1] = 1.5;
  goal[0] = 4.5;
  goal[1] = 1.5;
  pdef->setStartAndGoalStates(start, goal);
  GridAStar planner(si);
  planner.setResolution(1.0);
  planner.setProblemDefinition(pdef);
  ASSERT_EQ(Status(planner.solve(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  ASSERT_EQ(path.getStateCount(), 4u);  // start, (2.5,1.5), (3.5,1.5), goal centre == goal
  EXPECT_DOUBLE_EQ(path.getState(1)->as<ob::RealVectorStateSpace::StateType>()->values[0], 2.5);
  EXPECT_TRUE(path.check());
}

TEST_F(GridAStarTest, ReportsExpansionsHonoursTerminationAndSolvesTwice) {
  std::mt19937 rng(11);
  TestGrid g = randomGrid(60, 60, 0.2, rng);
  g.blocked[59 * 60 + 0] = 0;  // bottom-left (row 59) start
  g.blocked[0 * 60 + 59] = 0;  // top-right goal
  Problem p(g, false);
  const auto start = p.cellState(g, 0, 59), goal = p.cellState(g, 59, 0);
  const Status first = p.solve(start, goal);
  const std::uint64_t expansions = p.planner->expansions();
  EXPECT_GT(expansions, 0u);
  ob::PlannerData data(p.si);
  p.planner->getPlannerData(data);
  EXPECT_EQ(data.properties.at("expansions INTEGER"), std::to_string(expansions));
  EXPECT_EQ(data.numVertices(), p.path().getStateCount());
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), first == ob::PlannerStatus::EXACT_SOLUTION ? 1u : 0u);

  // A second solve without clear() uses the stored start and goal and repeats the result.
  const double length = p.path().length();
  p.pdef->clearSolutionPaths();
  EXPECT_EQ(Status(p.planner->solve(10.0)), first);
  EXPECT_EQ(p.planner->expansions(), expansions);
  EXPECT_DOUBLE_EQ(p.path().length(), length);

  // An already expired termination condition stops before the first expansion.
  p.pdef->clearSolutionPaths();
  p.planner->clear();
  EXPECT_EQ(Status(p.planner->solve(ob::PlannerTerminationCondition([] { return true; }))),
            ob::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(p.planner->expansions(), 0u);
}

TEST_F(GridAStarTest, GoalRegionsAreSearchedWithoutAHeuristic) {
  TestGrid g;
  g.width = 20;
  g.height = 20;
  g.blocked.assign(400, 0);
  for (int r = 0; r < 15; ++r) g.blocked[r * 20 + 10] = 1;  // wall from the top
  Problem p(g, false);
  auto region = std::make_shared<BoxGoal>(p.si, 15.0, 18.0);  // x, y in [15, 18]
  p.pdef->clearStartStates();
  p.pdef->addStartState(p.cellState(g, 2, 2));
  p.pdef->setGoal(region);
  p.planner->setProblemDefinition(p.pdef);
  ASSERT_EQ(Status(p.planner->solve(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
  const auto& path = p.path();
  EXPECT_TRUE(region->isSatisfied(path.getState(path.getStateCount() - 1)));
  // Independent: the nearest cell of the region by Dijkstra from (2, 2).
  double best = std::numeric_limits<double>::infinity();
  for (int c = 15; c < 18; ++c)
    for (int r = 20 - 18; r < 20 - 15; ++r) best = std::min(best, dijkstra(g, 2, 2, c, r));
  EXPECT_NEAR(path.length(), best, 1e-9);
}

TEST_F(GridAStarTest, CheckMotionsSeesThinWallsBetweenValidCentres) {
  // A wall of zero cell width at x = 5 (y < 8): every cell centre is valid, the crossing is not.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return !(std::abs(v[0] - 5.0) < 0.02 && v[1] < 8.0);
  });
  si->setStateValidityCheckingResolution(0.001);
  si->setup();
  for (bool check : {false, true}) {
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si), goal(si);
    start[0] = 1.5;
    start[1] = 1.5;
    goal[0] = 8.5;
    goal[1] = 1.5;
    pdef->setStartAndGoalStates(start, goal);
    GridAStar planner(si);
    planner.setResolution(1.0);
    planner.setCheckMotions(check);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(Status(planner.solve(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (check) {
      EXPECT_TRUE(path.check());
      // Every crossing of x = 5 happens above the wall.
      for (std::size_t i = 1; i < path.getStateCount(); ++i) {
        const double* a = path.getState(i - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
        const double* b = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
        if ((a[0] - 5.0) * (b[0] - 5.0) < 0.0) {
          EXPECT_GE(std::min(a[1], b[1]), 7.5);
        }
      }
    } else {
      EXPECT_FALSE(path.check());
      EXPECT_NEAR(path.length(), 7.0, 1e-12);
    }
  }
}

TEST_F(GridAStarTest, ParametersAndSupportedSpaces) {
  auto rv3 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
  std::string why;
  EXPECT_FALSE(GridAStar::supports(rv3, &why));
  EXPECT_NE(why.find("dimension 3"), std::string::npos) << why;
  auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
  EXPECT_TRUE(GridAStar::supports(se2));
  GridAStar planner(se2);
  EXPECT_FALSE(planner.params().setParam("cost_weight", "-1"));
  EXPECT_FALSE(planner.params().setParam("resolution", "-0.5"));
  // OMPL's own conversion throws for text that is no number (the registry turns that into an InputError).
  EXPECT_THROW(planner.params().setParam("cost_weight", "abc"), std::runtime_error);
  EXPECT_TRUE(planner.params().setParam("cost_weight", "2.5"));
  EXPECT_DOUBLE_EQ(planner.getCostWeight(), 2.5);
  EXPECT_TRUE(planner.params().setParam("check_motions", "1"));
  EXPECT_TRUE(planner.getCheckMotions());
  EXPECT_THROW(GridAStar(rv3).setup(), ompl::Exception);
}
