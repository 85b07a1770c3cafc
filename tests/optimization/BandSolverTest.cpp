// BandSolver and BandedMatrix against independent references: the banded Cholesky against Eigen's
// dense LLT, and the band's Levenberg-Marquardt against ceres::Solve on the same random bands (the
// same minimum, and a projected gradient near zero there by central differences of the cost).

#include "TebTestSupport.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/BandProblem.h"
#include "kinonav/optimization/BandSolver.h"
#include "kinonav/optimization/BandedMatrix.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <iostream>
#include <random>

namespace kinonav::test {
namespace {

BandedMatrix randomBanded(std::mt19937& rng, int n, int b, double shift) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  BandedMatrix m(n, b);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - m.bandwidth()); j <= i; ++j) m.lower(i, j) = unit(rng);
  for (int i = 0; i < n; ++i) m.diagonal(i) += shift;
  return m;
}

TEST(BandedMatrix, CholeskySolveAgreesWithADenseSolve) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> size(1, 60), width(0, 14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 300; ++k) {
    const int n = size(rng), b = width(rng);
    // Diagonally dominant, hence positive definite, with a random band.
    BandedMatrix m = randomBanded(rng, n, b, 2.0 * b + 1.0);
    const Eigen::MatrixXd dense = m.dense();
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (std::abs(i - j) > m.bandwidth()) ASSERT_EQ(dense(i, j), 0.0);
    Eigen::VectorXd x(n), rhs(n);
    for (int i = 0; i < n; ++i) x[i] = unit(rng);
    EXPECT_LE((m.multiply(x) - dense * x).norm(), 1e-12 * (1.0 + (dense * x).norm()));
    for (int i = 0; i < n; ++i) rhs[i] = unit(rng);
    const Eigen::VectorXd expected = dense.llt().solve(rhs);
    ASSERT_TRUE(m.factorize()) << "case " << k;
    Eigen::VectorXd solved = rhs;
    m.solve(solved);
    EXPECT_LE((solved - expected).norm(), 1e-10 * (1.0 + expected.norm())) << "case " << k << " n " << n << " b " << b;
  }
}

TEST(BandedMatrix, FactorizationRefusesAnIndefiniteMatrix) {
  std::mt19937 rng(8);
  int refused = 0, indefinite = 0;
  for (int k = 0; k < 200; ++k) {
    BandedMatrix m = randomBanded(rng, 30, 4, 0.5);  // weakly shifted: often indefinite
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m.dense()).eigenvalues();
    const bool definite = eig.minCoeff() > 1e-9;
    indefinite += definite ? 0 : 1;
    const bool factored = m.factorize();
    refused += factored ? 0 : 1;
    if (eig.minCoeff() < -1e-9) EXPECT_FALSE(factored) << "case " << k;
    if (eig.minCoeff() > 1e-6) EXPECT_TRUE(factored) << "case " << k;
  }
  EXPECT_GT(indefinite, 20);  // the test sees both kinds
  EXPECT_GT(refused, 20);
}

// A random band as the optimizer leaves it after one run (near obstacles in odd cases), so the
// problem has every term, the fixed start, the position-pinned goal and the bounds dT >= dt_min.
struct RandomBand {
  TimedElasticBand band;
  std::unique_ptr<TebOptimizer> teb;
};

RandomBand randomBand(std::mt19937& rng, int k) {
  const RobotModel robot = jueyingMini();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto poses = randomSmoothPath(rng, 0.0, 0.0, 2.0 + 6.0 * unit(rng), k % 3);
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto& p : poses) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
  OccupancyGrid grid = freeGrid(hi.x() - lo.x() + 6.0, hi.y() - lo.y() + 6.0, 0.05, lo.x() - 3.0, lo.y() - 3.0);
  if (k % 2 == 1) {  // a box beside the middle of the path
    const auto& p = poses[poses.size() / 2];
    const double side = 0.55 + 0.3 * unit(rng);
    fillBox(grid, p.x() + side, p.y() - 0.3, p.x() + side + 0.5, p.y() + 0.3);
  }
  RandomBand r;
  TebConfig config;
  config.time_budget = 0.0;
  config.no_outer_iterations = 1 + k % 3;  // from barely optimised to nearly converged
  r.teb = std::make_unique<TebOptimizer>(robot, config);
  r.teb->setCostmap(Costmap(grid, robot));
  r.teb->optimize(timeFeasibly(poses, robot));
  r.band = r.teb->band();
  // Move the band away from where the rounds left it.
  for (std::size_t i = 1; i + 1 < r.band.poseCount(); ++i) {
    r.band.pose(i)[0] += 0.02 * (unit(rng) - 0.5);
    r.band.pose(i)[1] += 0.02 * (unit(rng) - 0.5);
    r.band.pose(i)[2] += 0.05 * (unit(rng) - 0.5);
  }
  for (std::size_t i = 0; i < r.band.segmentCount(); ++i) r.band.dt(i) *= 0.95 + 0.1 * unit(rng);
  return r;
}

double poseDistance(const TimedElasticBand::Pose& a, const TimedElasticBand::Pose& b) {
  return std::sqrt(std::pow(a[0] - b[0], 2) + std::pow(a[1] - b[1], 2) + std::pow(a[2] - b[2], 2));
}

// max over free components of the projected gradient |x - P(x - g)| by central differences.
double projectedGradient(const BandProblem& problem) {
  double worst = 0.0;
  for (const auto& p : problem.parameters()) {
    if (p.freedom == BandProblem::Freedom::Constant) continue;
    for (int c = p.freedom == BandProblem::Freedom::HeadingOnly ? 2 : 0; c < p.size; ++c) {
      double& v = p.values[c];
      const double v0 = v, h = 1e-6 * std::max(1.0, std::fabs(v0));
      v = v0 + h;
      const double up = problem.cost();
      v = v0 - h;
      const double down = problem.cost();
      v = v0;
      const double g = (up - down) / (2.0 * h);
      const double lower = p.bounded && c == 0 ? p.lower : -std::numeric_limits<double>::infinity();
      worst = std::max(worst, std::fabs(v0 - std::max(v0 - g, lower)));
    }
  }
  return worst;
}

// The same options for both solvers: Ceres' defaults but the bisection line search the optimizer
// uses; \p tolerance (> 0) replaces the function and parameter tolerances.
BandSolverOptions bandOptions(int iterations, double radius, double tolerance) {
  BandSolverOptions o;
  o.max_iterations = iterations;
  o.initial_trust_region = radius;
  if (tolerance > 0.0) o.function_tolerance = o.parameter_tolerance = tolerance;
  return o;
}

ceres::Solver::Summary solveWithCeres(const BandProblem& problem, int iterations, double radius, double tolerance) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem cp(po);
  problem.toCeres(cp);
  ceres::Solver::Options co;
  co.max_num_iterations = iterations;
  co.initial_trust_region_radius = radius;
  if (tolerance > 0.0) co.function_tolerance = co.parameter_tolerance = tolerance;
  co.line_search_interpolation_type = ceres::BISECTION;
  co.logging_type = ceres::SILENT;
  ceres::Solver::Summary cs;
  ceres::Solve(co, &cp, &cs);
  return cs;
}

// A smooth chain like the band's (3-vectors and scalars, each residual reading neighbours, the first
// vector constant, the last one free in its third component only): r = b - a - c sin(a) - 0.1 s
// between consecutive vectors and a prior on each scalar, in half of the chains bounded below
// where the prior pulls it past the bound. Both solvers run to their tolerances.
struct ChainLink {
  double c;
  template <typename T>
  bool operator()(const T* a, const T* b, const T* s, T* r) const {
    for (int i = 0; i < 3; ++i) r[i] = b[i] - a[i] - c * sin(a[i]) - T(0.1) * s[0];
    return true;
  }
};
struct Prior {
  double target, weight;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = weight * (x[0] - target);
    r[1] = T(0.3) * weight * (x[0] - target) * (x[0] - target);
    return true;
  }
};

TEST(BandSolver, ReachesTheMinimumCeresReachesOnRandomChains) {
  std::mt19937 rng(20251224);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int activeBounds = 0;
  for (int k = 0; k < 40; ++k) {
    const int links = 3 + k;
    const bool bounded = k % 2 == 0;
    std::vector<double> mine(4 * links + 3), theirs;
    for (double& v : mine) v = unit(rng);
    for (int i = 0; i < links; ++i) mine[4 * i + 3] = 0.5 + std::fabs(unit(rng));  // feasible start
    theirs = mine;
    auto build = [&](std::vector<double>& x, BandProblem& p, std::mt19937 local) {
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int i = 0; i <= links; ++i) {
        p.addParameter(&x[4 * i], 3);
        if (i < links) {
          p.addParameter(&x[4 * i + 3], 1);
          p.setLowerBound(&x[4 * i + 3], bounded ? 0.2 : -10.0);
        }
      }
      p.setConstant(&x[0]);
      p.setHeadingOnly(&x[4 * links]);
      for (int i = 0; i < links; ++i) {
        p.addResidual(new ceres::AutoDiffCostFunction<ChainLink, 3, 3, 3, 1>(new ChainLink{0.3 * u(local)}),
                      {&x[4 * i], &x[4 * i + 4], &x[4 * i + 3]});
        p.addResidual(new ceres::AutoDiffCostFunction<Prior, 2, 1>(new Prior{0.5 * u(local), 1.0 + u(local)}),
                      {&x[4 * i + 3]});
      }
    };
    BandProblem problem, reference;
    build(mine, problem, std::mt19937(k));
    build(theirs, reference, std::mt19937(k));
    const BandSolverSummary summary = solveBand(problem, bandOptions(200, 1e4, 1e-15));
    solveWithCeres(reference, 200, 1e4, 1e-15);
    SCOPED_TRACE("chain " + std::to_string(k));
    EXPECT_TRUE(summary.converged);
    EXPECT_NEAR(problem.cost(), reference.cost(), 1e-9 * (1.0 + reference.cost()));
    double worst = 0.0;
    for (std::size_t i = 0; i < mine.size(); ++i) worst = std::max(worst, std::fabs(mine[i] - theirs[i]));
    EXPECT_LT(worst, 1e-5);
    // A stationary point where no bound is in the way. With bounds active, Ceres' projected line
    // search (the unprojected step, shortened) stalls short of stationarity (projected gradient
    // ~0.02 here); the band solver does too, at the same point (above).
    if (!bounded) EXPECT_LT(projectedGradient(problem), 1e-7);
    EXPECT_EQ(mine[0], theirs[0]);  // the constant block
    if (bounded)
      for (int i = 0; i < links; ++i) activeBounds += mine[4 * i + 3] <= 0.2 + 1e-12 ? 1 : 0;
  }
  EXPECT_GT(activeBounds, 20);  // the bounds are active at many of the minima
}

// On the optimizer's own problems the band solver takes Ceres' steps: from the same start, after
// the rounds' 5 iterations and after 60, both radius schedules and every round's obstacle weight,
// the bands agree to rounding (the problems are too stiff for either to converge in 1000).
TEST(BandSolver, TakesCeresStepsOnRandomBands) {
  std::mt19937 rng(99);
  for (int k = 0; k < 24; ++k) {
    RandomBand r = randomBand(rng, k);
    const int round = k % 4, iterations = k % 2 == 0 ? 5 : 60;
    const double radius = k % 3 == 0 ? 10.0 : 1e8;
    TimedElasticBand mine = r.band, theirs = r.band;
    BandProblem problem, reference;
    r.teb->buildProblem(problem, mine, round);
    r.teb->buildProblem(reference, theirs, round);
    const double start = problem.cost();
    const BandSolverSummary summary = solveBand(problem, bandOptions(iterations, radius, 0.0));
    const ceres::Solver::Summary cs = solveWithCeres(reference, iterations, radius, 0.0);
    SCOPED_TRACE("band " + std::to_string(k) + ": " + std::to_string(mine.poseCount()) + " poses, round " +
                 std::to_string(round) + ", radius " + std::to_string(radius) + ", " + std::to_string(iterations) +
                 " iterations");
    EXPECT_LT(problem.cost(), start);
    EXPECT_NEAR(summary.final_cost, problem.cost(), 1e-12 * problem.cost());
    EXPECT_NEAR(problem.cost(), reference.cost(), 1e-8 * reference.cost());
    EXPECT_EQ(summary.successful_steps + summary.unsuccessful_steps,
              cs.num_successful_steps + cs.num_unsuccessful_steps - 1);  // Ceres counts its start as a step
    double worst = 0.0;
    for (std::size_t i = 0; i < mine.poseCount(); ++i) worst = std::max(worst, poseDistance(mine.pose(i), theirs.pose(i)));
    for (std::size_t i = 0; i < mine.segmentCount(); ++i) worst = std::max(worst, std::fabs(mine.dt(i) - theirs.dt(i)));
    EXPECT_LT(worst, 1e-6);
  }
}

// The optimizer with either solver (`solver: band`, the default, or `solver: ceres`): the same bands,
// except where rounding flips one of autoResize's split / merge decisions between rounds: from there
// on the bands differ (case 1 here: 28 poses, 9.29 s with the band solver, 29 poses, 10.54 s with
// Ceres; both collision-free within the limits).
TEST(BandSolver, TheOptimizerGivesTheSameBandWithEitherSolver) {
  std::mt19937 rng(4242);
  int same = 0;
  const RobotModel robot = jueyingMini();
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int k = 0; k < 12; ++k) {
    const auto poses = randomSmoothPath(rng, 0.0, 0.0, 2.0 + 5.0 * unit(rng), k % 3);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& p : poses) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    OccupancyGrid grid = freeGrid(hi.x() - lo.x() + 6.0, hi.y() - lo.y() + 6.0, 0.05, lo.x() - 3.0, lo.y() - 3.0);
    if (k % 2 == 1) {
      const auto& p = poses[poses.size() / 2];
      fillBox(grid, p.x() + 0.6, p.y() - 0.3, p.x() + 1.1, p.y() + 0.3);
    }
    const Costmap costmap(grid, robot);
    const Trajectory input = timeFeasibly(poses, robot);
    std::vector<Trajectory> out;
    std::vector<int> iterations;
    for (TebSolver solver : {TebSolver::Band, TebSolver::Ceres}) {
      TebConfig config;
      config.time_budget = 0.0;
      config.solver = solver;
      TebOptimizer teb(robot, config);
      teb.setCostmap(costmap);
      out.push_back(teb.optimize(input));
      iterations.push_back(teb.report().solver_iterations);
    }
    SCOPED_TRACE("case " + std::to_string(k));
    if (out[0].size() != out[1].size()) continue;
    ++same;
    EXPECT_NEAR(out[0].duration(), out[1].duration(), 1e-6 * out[1].duration());
    for (std::size_t i = 0; i < out[0].size(); ++i) {
      EXPECT_NEAR(out[0].samples()[i].x, out[1].samples()[i].x, 1e-6);
      EXPECT_NEAR(out[0].samples()[i].y, out[1].samples()[i].y, 1e-6);
      EXPECT_NEAR(out[0].samples()[i].yaw, out[1].samples()[i].yaw, 1e-6);
    }
    // Ceres counts each round's start as a step.
    EXPECT_LT(iterations[0], iterations[1]);
  }
  std::cout << "[ band vs ceres ] " << same << " of 12 inputs: the same band\n";
  EXPECT_GE(same, 10);
}

}  // namespace
}  // namespace kinonav::test
