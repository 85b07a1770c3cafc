#include "kinonav/optimization/TebOptimizer.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/optimization/BandCheck.h"
#include "kinonav/optimization/BandMerge.h"
#include "kinonav/optimization/BandProblem.h"
#include "kinonav/optimization/BandSolver.h"
#include "kinonav/optimization/OmplPathConversion.h"
#include "kinonav/optimization/residuals/AccelerationResidual.h"
#include "kinonav/optimization/residuals/DiffDriveKinematicsResidual.h"
#include "kinonav/optimization/residuals/MotionPreferenceResidual.h"
#include "kinonav/optimization/residuals/ObstacleResidual.h"
#include "kinonav/optimization/residuals/PathAttractionResidual.h"
#include "kinonav/optimization/residuals/PoseTermsResidual.h"
#include "kinonav/optimization/residuals/SegmentTermsResidual.h"
#include "kinonav/optimization/residuals/Penalties.h"
#include "kinonav/optimization/residuals/TimeResidual.h"
#include "kinonav/optimization/residuals/VelocityResidual.h"
#include "kinonav/optimization/residuals/YawChangeResidual.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

namespace kinonav {

namespace {

class Stopwatch {
public:
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count(); }

private:
  std::chrono::steady_clock::time_point began_ = std::chrono::steady_clock::now();
};

// Nearest point to p on the polyline, searching segments from `from` on; updates `from`.
Eigen::Vector2d nearestOnPath(const std::vector<Eigen::Vector2d>& path, const Eigen::Vector2d& p, std::size_t& from) {
  if (path.size() == 1) return path[0];
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d point = path[from];
  std::size_t bestSeg = from;
  for (std::size_t j = from; j + 1 < path.size(); ++j) {
    const Eigen::Vector2d ab = path[j + 1] - path[j];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - path[j]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const Eigen::Vector2d q = path[j] + u * ab;
    const double d = (q - p).squaredNorm();
    if (d < best) best = d, point = q, bestSeg = j;
  }
  from = bestSeg;
  return point;
}

ceres::LinearSolverType solverType(TebLinearSolver s) {
  switch (s) {
    case TebLinearSolver::DenseSchur: return ceres::DENSE_SCHUR;
    case TebLinearSolver::DenseQr: return ceres::DENSE_QR;
    case TebLinearSolver::SparseNormalCholesky: break;
  }
  return ceres::SPARSE_NORMAL_CHOLESKY;
}

// The band's problems are built by this file alone, block by block, from distinct parameters:
// Ceres' per-insertion checks (duplicate blocks, sizes, aliasing) only cost time here. The
// BandProblem keeps the cost functions.
ceres::Problem::Options problemOptions() {
  ceres::Problem::Options options;
  options.disable_all_safety_checks = true;
  options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return options;
}

bool sameViaPoints(const std::vector<ViaPoint>& a, const std::vector<ViaPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].yaw != b[i].yaw || a[i].dwell != b[i].dwell) return false;
  return true;
}

}  // namespace

TebOptimizer::TebOptimizer(RobotModel robot, TebConfig config) : robot_(std::move(robot)), config_(config) {
  config_.validate();
  robot_.validate();
  model_ = config_.model;
  if (model_ == TebModel::Auto) model_ = robot_.isOmnidirectional() ? TebModel::Omni : TebModel::Diff;
  if (model_ == TebModel::Omni && !robot_.isOmnidirectional())
    throw InputError(robot_.source.empty() ? "robot" : robot_.source, "max_vel_y",
                     "the omni TEB model needs max_vel_y > 0, got " + std::to_string(robot_.max_vel_y));
  const double eps = config_.penalty_epsilon;
  using residuals::shrunkBound;
  limits_.max_vel_x = shrunkBound(robot_.max_vel_x, eps);
  limits_.max_vel_x_backwards = shrunkBound(robot_.max_vel_x_backwards, eps);
  limits_.max_vel_y = model_ == TebModel::Diff ? 0.0 : shrunkBound(robot_.max_vel_y, eps);
  limits_.max_vel_theta = shrunkBound(robot_.max_vel_theta, eps);
  limits_.max_vel_trans = robot_.max_vel_trans > 0.0 ? shrunkBound(robot_.max_vel_trans, eps) : 0.0;
  limits_.acc_lim_x = shrunkBound(robot_.acc_lim_x, eps);
  limits_.acc_lim_y = model_ == TebModel::Diff ? 0.0 : shrunkBound(robot_.acc_lim_y, eps);
  limits_.acc_lim_theta = shrunkBound(robot_.acc_lim_theta, eps);
  circles_ = coverFootprint(robot_, config_.footprint_circles);
  hardLimits_ = {robot_.max_vel_x, robot_.max_vel_x_backwards, model_ == TebModel::Diff ? 0.0 : robot_.max_vel_y,
                 robot_.max_vel_theta, robot_.max_vel_trans, robot_.acc_lim_x,
                 model_ == TebModel::Diff ? 0.0 : robot_.acc_lim_y, robot_.acc_lim_theta};
}

void TebOptimizer::setCostmap(const Costmap& costmap) {
  double reach = 0.0;
  for (const auto& c : circles_) reach = std::max(reach, c.radius);
  // Clearances beyond what any term looks at are not needed.
  const double cap = config_.inflation_dist + config_.obstacle_search_dist + reach + 1.0;
  // A costmap computed from the previous one (the navigation loop's, scan by scan) changes in a few
  // places: the clearance grid follows it there instead of being rebuilt.
  if (grid_ && grid_->cap() == cap && grid_->canUpdateTo(costmap))
    grid_ = std::make_shared<ObstacleGrid>(*grid_, costmap);
  else
    grid_ = std::make_shared<ObstacleGrid>(costmap, cap);
  checker_ = std::make_shared<FootprintChecker>(costmap, robot_);
}

void TebOptimizer::clearObstacles() {
  grid_.reset();
  checker_.reset();
}

BodyVelocity TebOptimizer::goalVelocityOf(const TimedElasticBand& band) const {
  if (band.empty()) return {};
  const double yaw = band.pose(band.poseCount() - 1)[2];
  const Eigen::Vector2d v = PlaneRotation(yaw).toBody(goalVelocityWorld_.vx, goalVelocityWorld_.vy);
  return {v.x(), v.y(), goalVelocityWorld_.wz};
}

BandInitializer TebOptimizer::initializer() const {
  return BandInitializer(model_, config_, limits_, checker_.get());
}

TebOptimizer::Weights TebOptimizer::weightsOfRound(int round) const {
  return {config_.weight_obstacle * std::pow(config_.weight_adapt_factor, round)};
}

namespace {

using namespace residuals;

// Parameter blocks (eq. 20): poses s_i = (x, y, theta) and intervals dT_i > 0 (dwells held).
void addParameterBlocks(BandProblem& problem, TimedElasticBand& band, double dtMin) {
  for (std::size_t i = 0; i < band.poseCount(); ++i) {
    problem.addParameter(band.pose(i).data(), 3);
    if (band.fix(i) == PoseFix::Pose) problem.setConstant(band.pose(i).data());
    if (band.fix(i) == PoseFix::Position) problem.setHeadingOnly(band.pose(i).data());
  }
  for (std::size_t i = 0; i < band.segmentCount(); ++i) {
    problem.addParameter(&band.dt(i), 1);
    if (band.isDwell(i)) problem.setConstant(&band.dt(i));  // held exactly as long as asked
    else problem.setLowerBound(&band.dt(i), dtMin);
  }
}

// Velocity (eq. 21-23): vx in [-max_vel_x_backwards, max_vel_x], |vy| <= max_vel_y,
// |omega| <= max_vel_theta, |v| <= max_vel_trans. The diff model bounds vy by its kinematics instead.
VelocityBounds velocityBounds(const RobotModel& robot, const TebConfig& c, bool diff) {
  VelocityBounds vb;
  vb.max_vel_x = robot.max_vel_x;
  vb.max_vel_x_backwards = robot.max_vel_x_backwards;
  vb.max_vel_y = diff ? 0.0 : robot.max_vel_y;
  vb.max_vel_theta = robot.max_vel_theta;
  vb.max_vel_trans = robot.max_vel_trans;
  vb.epsilon = c.penalty_epsilon;
  vb.sqrt_weight_x = std::sqrt(c.weight_max_vel_x);
  vb.sqrt_weight_y = diff ? 0.0 : std::sqrt(c.weight_max_vel_y);
  vb.sqrt_weight_theta = std::sqrt(c.weight_max_vel_theta);
  vb.sqrt_weight_trans = std::sqrt(c.weight_max_vel_trans);
  return vb;
}

// Acceleration (eq. 23), including the measured start velocity and the goal velocity.
AccelerationBounds accelerationBounds(const RobotModel& robot, const TebConfig& c, bool diff) {
  AccelerationBounds ab;
  ab.acc_lim_x = robot.acc_lim_x;
  ab.acc_lim_y = diff ? 0.0 : robot.acc_lim_y;
  ab.acc_lim_theta = robot.acc_lim_theta;
  ab.epsilon = c.penalty_epsilon;
  ab.sqrt_weight_x = std::sqrt(c.weight_acc_lim_x);
  ab.sqrt_weight_y = diff ? 0.0 : std::sqrt(c.weight_acc_lim_y);
  ab.sqrt_weight_theta = std::sqrt(c.weight_acc_lim_theta);
  return ab;
}

// The per-segment terms of one band, built once per problem.
struct SegmentTerms {
  TimeResidual time;
  VelocityResidual velocity;
  MotionPreferenceResidual motion;
  YawChangeResidual yaw;
};

SegmentTerms segmentTerms(const RobotModel& robot, const TebConfig& c, bool diff) {
  return {TimeResidual(c.weight_optimaltime), VelocityResidual(velocityBounds(robot, c, diff)),
          MotionPreferenceResidual(c.weight_forward_motion, diff ? 0.0 : c.weight_lateral_motion),
          YawChangeResidual(c.weight_yaw_change)};
}

// The acceleration terms' bounds and the velocities at the band's ends and at dwells.
struct AccelerationTerms {
  AccelerationBounds bounds;
  BoundaryVelocity start, goal, rest;
  bool goalFree = false;  // a horizon's end moves on freely
};

// A dwell (both poses held): only its time counts (a constant).
void addDwellTime(BandProblem& problem, TimedElasticBand& band, std::size_t i, const TebConfig& c) {
  problem.addResidual(TimeResidual::Create(c.weight_optimaltime), {&band.dt(i)});
}

// Minimum time (gamma_t dT), velocity limits (eq. 21-23), forward/lateral weighting
// (gamma_x vx^2 dT + gamma_y vy^2 dT, sec. V.C.2) and the yaw-change energy (omega^2 dT, sec. IV).
void addSegmentTerms(BandProblem& problem, TimedElasticBand& band, std::size_t i, const SegmentTerms& terms) {
  problem.addResidual(SegmentTermsResidual::Create(terms.time, terms.velocity, terms.motion, terms.yaw), {band.pose(i).data(), band.pose(i + 1).data(), &band.dt(i)});
}

// Acceleration (eq. 23): between consecutive segments; from the start / a dwell's stop; into the
// goal / a dwell.
void addAccelerationTerms(BandProblem& problem, TimedElasticBand& band, std::size_t i, const AccelerationTerms& terms) {
  const std::size_t segments = band.segmentCount();
  double* a = band.pose(i).data();
  double* b = band.pose(i + 1).data();
  double* dt = &band.dt(i);
  const bool firstOfRun = i == 0 || band.isDwell(i - 1);
  const bool lastOfRun = i + 1 == segments || band.isDwell(i + 1);
  if (firstOfRun)
    problem.addResidual(AccelerationStartResidual::Create(terms.bounds, i == 0 ? terms.start : terms.rest), {a, b, dt});
  if (lastOfRun) {
    if (i + 1 < segments || !terms.goalFree)
      problem.addResidual(
          AccelerationGoalResidual::Create(terms.bounds, i + 1 == segments ? terms.goal : terms.rest), {a, b, dt});
  } else
    problem.addResidual(AccelerationResidual::Create(terms.bounds), {a, b, band.pose(i + 2).data(), dt,
                             &band.dt(i + 1)});
}

// Diff-drive comparison model only: the original TEB non-holonomic constraint and forward drive.
void addDiffDriveTerms(BandProblem& problem, TimedElasticBand& band, std::size_t i, const TebConfig& c) {
  problem.addResidual(DiffDriveKinematicsResidual::Create(std::sqrt(c.weight_kinematics_nh),
                                                               std::sqrt(c.weight_kinematics_forward_drive)), {band.pose(i).data(), band.pose(i + 1).data()});
}

// Per pose: attraction to the initial path, and obstacle clearance of each footprint circle near
// an obstacle (poses far from everything get no obstacle residual).
void addPoseTerms(BandProblem& problem, TimedElasticBand& band, const TebConfig& c, double obstacleWeight,
                  const std::vector<Eigen::Vector2d>& reference, const ObstacleGrid* grid,
                  const std::vector<FootprintCircle>& circles) {
  ObstacleTerm ot;
  ot.min_obstacle_dist = c.min_obstacle_dist;
  ot.inflation_dist = c.inflation_dist;
  ot.epsilon = c.penalty_epsilon;
  ot.sqrt_weight_obstacle = std::sqrt(obstacleWeight);
  ot.sqrt_weight_inflation = std::sqrt(c.weight_inflation);
  const double attention = c.inflation_dist + c.obstacle_search_dist;
  std::size_t pathFrom = 0;
  for (std::size_t i = 0; i < band.poseCount(); ++i) {
    double* p = band.pose(i).data();
    if (band.fix(i) == PoseFix::Pose) continue;
    std::optional<PathAttractionResidual> attraction;
    if (band.fix(i) == PoseFix::Free && c.weight_global_path > 0.0 && !reference.empty()) {
      const Eigen::Vector2d q = nearestOnPath(reference, Eigen::Vector2d(p[0], p[1]), pathFrom);
      attraction.emplace(q.x(), q.y(), std::sqrt(c.weight_global_path));
    }
    std::vector<ObstacleResidual> near;
    if (grid) {
      const PlaneRotation frame(p[2]);
      for (const FootprintCircle& circle : circles) {
        const Eigen::Vector2d centre = frame.placeAt(p[0], p[1], circle.centre.x(), circle.centre.y());
        if (grid->clearance(centre.x(), centre.y(), nullptr) - circle.radius <= attention)
          near.emplace_back(grid, circle.centre.x(), circle.centre.y(), circle.radius, ot);
      }
    }
    if (ceres::CostFunction* terms = PoseTermsResidual::Create(std::move(attraction), std::move(near)))
      problem.addResidual(terms, {p});
  }
}

}  // namespace

void TebOptimizer::buildProblem(BandProblem& problem, TimedElasticBand& band, const Weights& weights) const {
  const bool diff = model_ == TebModel::Diff;
  // Per segment: its interval, its terms, up to two acceleration blocks and the diff model's; per pose one block.
  problem.reserve(band.poseCount() + band.segmentCount(), 4 * band.segmentCount() + band.poseCount());
  addParameterBlocks(problem, band, config_.dt_min);
  const SegmentTerms segment = segmentTerms(robot_, config_, diff);
  const BodyVelocity goalBody = goalVelocityOf(band);
  AccelerationTerms acceleration;
  acceleration.bounds = accelerationBounds(robot_, config_, diff);
  acceleration.start = {startVelocity_.vx, startVelocity_.vy, startVelocity_.wz};
  acceleration.goal = {goalBody.vx, goalBody.vy, goalBody.wz};
  acceleration.goalFree = goalVelocityFree_;
  for (std::size_t i = 0; i < band.segmentCount(); ++i) {
    if (band.isDwell(i)) {
      addDwellTime(problem, band, i, config_);
      continue;
    }
    addSegmentTerms(problem, band, i, segment);
    addAccelerationTerms(problem, band, i, acceleration);
    if (diff) addDiffDriveTerms(problem, band, i, config_);
  }
  addPoseTerms(problem, band, config_, weights.obstacle, reference_, grid_.get(), circles_);
}

void TebOptimizer::buildProblem(BandProblem& problem, TimedElasticBand& band, int round) const {
  buildProblem(problem, band, weightsOfRound(round));
}

double TebOptimizer::objective(const TimedElasticBand& band, int round) const {
  TimedElasticBand copy = band;
  BandProblem problem;
  buildProblem(problem, copy, weightsOfRound(round));
  return 2.0 * problem.cost();  // 1/2 sum r^2, as Ceres reports it
}

Trajectory TebOptimizer::run(BandSeed seed, double inputDuration, double initTime) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(initTime));
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - began).count(); };
  const double budget = config_.time_budget;

  band_ = std::move(seed.band);
  reference_ = std::move(seed.reference);
  startVelocity_ = seed.start_velocity;
  goalVelocityWorld_ = seed.goal_velocity_world;
  goalVelocityFree_ = seed.goal_velocity_free;
  startTime_ = seed.start_time;
  report_ = TebReport{};
  report_.model = model_;
  report_.leg_headings = std::move(seed.leg_headings);
  report_.input_duration = inputDuration;
  report_.init_time = initTime;
  auto rateOf = [](const BodyVelocity& v) {
    return std::sqrt(v.vx * v.vx + v.vy * v.vy + std::pow(TimedElasticBand::kRotationScale * v.wz, 2));
  };
  const double startRate = rateOf(startVelocity_), goalRate = rateOf(goalVelocityWorld_);
  auto resize = [&] {
    band_.autoResize(config_.dt_ref, config_.dt_hysteresis, config_.min_samples, config_.max_samples, startRate, goalRate);
  };
  // The start to compare the result with: the seed at the optimizer's own discretisation.
  resize();
  // A measured start velocity: the mismatch the tracker absorbs is taken out against the seed's
  // first segment.
  if (absorbStart_) startVelocity_ = absorbStartMismatch(startVelocity_, band_, limits_, kStartTrackingTolerance);
  TimedElasticBand feasibleStart = band_;
  // One round: resize, rebuild the problem with this round's weights, a few LM iterations.
  auto solveRound = [&](int round) {
    resize();
    BandProblem problem;
    buildProblem(problem, band_, weightsOfRound(round));
    // Each round starts a fresh problem at initial_trust_region. The last regular round and the
    // repair rounds start at final_trust_region instead: nearly undamped steps (a large radius, the
    // projected line search shortening them) move the band far in few iterations but leave the
    // stiff soft constraints (limit hinges, the diff model's non-holonomic term) overshot; damped
    // steps at the end settle them (benchmarks/results/teb.md).
    const double radius =
        round >= config_.no_outer_iterations - 1 ? config_.final_trust_region : config_.initial_trust_region;
    const double timeLeft = budget > 0.0 ? std::max(budget - elapsed(), 1e-4) : 0.0;
    if (config_.solver == TebSolver::Band) {
      BandSolverOptions options;
      options.max_iterations = config_.no_inner_iterations;
      options.initial_trust_region = radius;
      options.max_time = timeLeft;
      const BandSolverSummary summary = solveBand(problem, options);
      report_.solver_iterations += summary.successful_steps + summary.unsuccessful_steps;
    } else {
      ceres::Problem ceresProblem(problemOptions());
      problem.toCeres(ceresProblem);
      ceres::Solver::Options options;
      options.minimizer_type = ceres::TRUST_REGION;
      options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
      options.linear_solver_type = solverType(config_.linear_solver);
      options.max_num_iterations = config_.no_inner_iterations;
      options.num_threads = 1;
      options.logging_type = ceres::SILENT;
      options.minimizer_progress_to_stdout = false;
      options.initial_trust_region_radius = radius;
      // Bound-constrained steps (dT >= dt_min) go through Ceres' projected Armijo line search: with
      // bisection it needs only costs, not the Jacobians cubic interpolation evaluates (less time and
      // a better optimum at the same iteration count: benchmarks/results/teb.md).
      options.line_search_interpolation_type = ceres::BISECTION;
      if (timeLeft > 0.0) options.max_solver_time_in_seconds = timeLeft;
      ceres::Solver::Summary summary;
      ceres::Solve(options, &ceresProblem, &summary);
      report_.solver_iterations += summary.num_successful_steps + summary.num_unsuccessful_steps;
    }
    ++report_.outer_iterations;
  };
  auto budgetLeft = [&] { return budget <= 0.0 || elapsed() < budget; };
  for (int round = 0; round < config_.no_outer_iterations; ++round) {
    if (!budgetLeft()) {
      report_.time_budget_hit = true;
      break;
    }
    solveRound(round);
    if (!budgetLeft() && round + 1 < config_.no_outer_iterations) report_.time_budget_hit = true;
  }

  // Penalties are soft: stretch the intervals wherever a limit is still exceeded (geometry kept).
  const int startStretched = slowDownToLimits(feasibleStart, hardLimits_, startVelocity_,
                                              goalVelocityOf(feasibleStart), goalVelocityFree_);
  auto stretchBand = [&] {
    report_.stretched_intervals =
        slowDownToLimits(band_, hardLimits_, startVelocity_, goalVelocityOf(band_), goalVelocityFree_);
  };
  stretchBand();

  // The obstacle term is soft too: where it lost against time and the limits, raise its weight
  // further (teb's weight adaptation, continued) for a few repair rounds while the exact footprint
  // check still finds an overlap. If one remains and the start had none, the start is kept.
  double checkTime = 0.0;
  auto timedClearance = [&](const TimedElasticBand& b) {
    const double t0 = elapsed();
    ClearanceCheck c = checkClearance(b, *checker_, *grid_, circles_);
    checkTime += elapsed() - t0;
    return c;
  };
  std::optional<ClearanceCheck> clearance;
  if (checker_ && config_.no_collision_repair_rounds > 0) {
    clearance = timedClearance(band_);
    for (int repair = 0; !clearance->collisionFree() && repair < config_.no_collision_repair_rounds && budgetLeft();
         ++repair) {
      solveRound(config_.no_outer_iterations + repair);
      ++report_.repair_rounds;
      stretchBand();
      clearance = timedClearance(band_);
    }
  }
  const bool onlyStartIsFree =
      clearance && !clearance->collisionFree() && timedClearance(feasibleStart).collisionFree();

  // Never hand back something worse than the (stretched) start by the final round's own measure,
  // nor a band that overlaps an obstacle when the start does not.
  const int lastRound = std::max(report_.outer_iterations - 1, 0);
  report_.final_cost = objective(band_, lastRound);
  report_.initial_cost = objective(feasibleStart, lastRound);
  report_.initial_duration = feasibleStart.duration();
  if (report_.final_cost > report_.initial_cost || onlyStartIsFree) {
    report_.fell_back_for_collision = report_.final_cost <= report_.initial_cost;
    band_ = std::move(feasibleStart);
    report_.final_cost = report_.initial_cost;
    report_.stretched_intervals = startStretched;
    report_.fell_back_to_initial = true;
    clearance.reset();
  }

  // Final check against the robot and the map.
  const double limitsStart = elapsed();
  const BandProfile result = profile();
  report_.limits = checkLimits(result, robot_, model_);
  checkTime += elapsed() - limitsStart;
  if (checker_) report_.clearance = clearance ? *clearance : timedClearance(band_);
  report_.poses = static_cast<int>(band_.poseCount());
  report_.duration = band_.duration();
  report_.solve_time = elapsed();
  report_.check_time = checkTime;  // every clearance check and the limits check
  return result.atPoses();
}

Trajectory TebOptimizer::optimize(const Trajectory& initial, const TebTask& task) {
  Trajectory input = initial;
  if (task.start_yaw && !input.empty()) input.samples().front().yaw = *task.start_yaw;
  const Stopwatch clock;
  BandSeed seed = initializer().initialize(input, task, true, "initial trajectory");
  task_ = task;
  return run(std::move(seed), initial.duration(), clock.seconds());
}

Trajectory TebOptimizer::optimize(const ompl::control::PathControl& path, const TebTask& task) {
  const Stopwatch clock;
  const OmplPathSamples samples = samplesFromPath(path, task.start_yaw);
  return optimizeOmplSamples(samples, task, "OMPL control path", clock.seconds());
}

Trajectory TebOptimizer::optimize(const ompl::geometric::PathGeometric& path, const TebTask& task) {
  const Stopwatch clock;
  const OmplPathSamples samples = samplesFromPath(path, task.start_yaw);
  return optimizeOmplSamples(samples, task, "OMPL geometric path", clock.seconds());
}

Trajectory TebOptimizer::optimizeOmplSamples(const OmplPathSamples& samples, const TebTask& task, const char* source,
                                             double conversionTime) {
  const Stopwatch clock;
  TebTask t = task;
  if (samples.has_heading && !t.goal_yaw) t.goal_yaw_from_input = true;
  BandSeed seed = initializer().initialize(samples.trajectory, t, samples.timed, source);
  task_ = t;
  return run(std::move(seed), samples.timed ? samples.trajectory.duration() : 0.0, conversionTime + clock.seconds());
}

double TebOptimizer::mergeLengthFor(const TrajectorySample& robot, double offset,
                                    const std::vector<Eigen::Vector2d>& path) const {
  // The diff-drive model has no lateral limit: it merges by turning, at the forward one.
  const double lateral = limits_.acc_lim_y > 0.0 ? limits_.acc_lim_y : limits_.acc_lim_x;
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return mergeLength(std::hypot(robot.vx, robot.vy), offset, lateral, std::min(kMinMergeLength, length),
                     std::min(kMaxMergeLength, length));
}

Trajectory TebOptimizer::replan(const Trajectory& globalPlan, const TrajectorySample& robotState, const TebTask& task) {
  if (globalPlan.empty()) throw InputError("global plan", "", "the plan has no samples");
  struct AbsorbStart {  // only while this replan runs: optimize() takes its start velocity as given
    bool& flag;
    explicit AbsorbStart(bool& f) : flag(f) { flag = true; }
    ~AbsorbStart() { flag = false; }
  } absorb(absorbStart_);
  const TrajectorySample& goal = globalPlan.back();
  lastWarm_ = false;
  if (!band_.empty() && band_.poseCount() >= 2 && sameViaPoints(task.via_points, task_.via_points) &&
      task.goal_yaw == task_.goal_yaw) {
    const auto& oldGoal = band_.pose(band_.poseCount() - 1);
    const double moved = std::hypot(goal.x - oldGoal[0], goal.y - oldGoal[1]);
    const double turned = task.goal_yaw ? std::fabs(angleDifference(*task.goal_yaw, oldGoal[2])) : 0.0;
    lastWarm_ = moved <= config_.force_reinit_new_goal_dist && turned <= config_.force_reinit_new_goal_angular;
  }
  if (!lastWarm_) {
    // Cold: the plan from its point nearest to the robot, shifted to start at the robot and merged
    // back into the plan (BandMerge): a walking robot need not brake for a kink at the join.
    std::size_t k = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < globalPlan.size(); ++i) {
      const double d = std::hypot(globalPlan.samples()[i].x - robotState.x, globalPlan.samples()[i].y - robotState.y);
      if (d < best) best = d, k = i;
    }
    Trajectory fromRobot;
    for (std::size_t i = k; i < globalPlan.size(); ++i) fromRobot.append(globalPlan.samples()[i]);
    if (fromRobot.size() == 1) {
      TrajectorySample end = goal;
      end.t = fromRobot.front().t + config_.dt_ref;
      fromRobot.append(end);
    }
    const Eigen::Vector2d offset(robotState.x - fromRobot.front().x, robotState.y - fromRobot.front().y);
    std::vector<Eigen::Vector2d> path;
    for (const auto& s : fromRobot.samples()) path.emplace_back(s.x, s.y);
    const std::vector<double> w = mergeWeights(path, mergeLengthFor(robotState, offset.norm(), path));
    for (std::size_t i = 1; i < w.size() && w[i] > 0.0; ++i) {
      fromRobot.samples()[i].x += w[i] * offset.x();
      fromRobot.samples()[i].y += w[i] * offset.y();
    }
    TrajectorySample first = robotState;
    first.t = fromRobot.front().t;
    fromRobot.samples().front() = first;
    return optimize(fromRobot, task);
  }

  // Warm: drop the poses the robot has passed, start at the robot, follow the new goal. The robot
  // lies somewhere on a segment of the previous band: that segment keeps only the part still ahead,
  // and its interval shrinks with it. Keeping the whole interval for a shortened segment would slow
  // the band's first segment far below the robot's speed, and stretching to the acceleration
  // limits would then turn that into a stop of about a second (measured: bands whose first second
  // moved 6 cm with the robot walking at 0.7 m/s, once every few cycles).
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity(), along = 0.0;
  const Eigen::Vector2d robot(robotState.x, robotState.y);
  Eigen::Vector2d onBand = robot;  // the band's point nearest to the robot
  for (std::size_t i = 0; i + 1 < band_.poseCount(); ++i) {
    if (band_.isDwell(i)) {  // a dwell's segment has no length to share: its poses only
      const double d = (Eigen::Vector2d(band_.pose(i)[0], band_.pose(i)[1]) - robot).norm();
      if (d < best) best = d, nearest = i, along = 0.0, onBand = Eigen::Vector2d(band_.pose(i)[0], band_.pose(i)[1]);
      continue;
    }
    const Eigen::Vector2d a(band_.pose(i)[0], band_.pose(i)[1]), b(band_.pose(i + 1)[0], band_.pose(i + 1)[1]);
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((robot - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (a + u * ab - robot).norm();
    if (d < best) best = d, nearest = i, along = u, onBand = a + u * ab;
  }
  BandSeed seed;
  seed.band = band_;
  seed.band.pruneBefore(nearest);
  if (seed.band.segmentCount() > 1 && !seed.band.isDwell(0)) {
    // Keep the remaining fraction's time; a remainder too short to time (< dt_min) is dropped.
    const double rest = (1.0 - along) * seed.band.dt(0);
    if (rest < config_.dt_min && seed.band.fix(1) == PoseFix::Free && !seed.band.isDwell(1)) {
      const double carried = rest;
      seed.band.pruneBefore(1);
      seed.band.dt(0) = std::max(seed.band.dt(0) + carried, config_.dt_min);
    } else {
      seed.band.dt(0) = std::max(rest, config_.dt_min);
    }
  }
  // The band starts at the robot, merged into the kept band as a cold band is into the plan.
  auto& first = seed.band.pose(0);
  const Eigen::Vector2d offset = robot - onBand;
  {
    std::vector<Eigen::Vector2d> path{onBand};
    for (std::size_t i = 1; i < seed.band.poseCount(); ++i) path.emplace_back(seed.band.pose(i)[0], seed.band.pose(i)[1]);
    const std::vector<double> w = mergeWeights(path, mergeLengthFor(robotState, offset.norm(), path));
    for (std::size_t i = 1; i < w.size() && w[i] > 0.0 && seed.band.fix(i) == PoseFix::Free; ++i) {
      seed.band.pose(i)[0] += w[i] * offset.x();
      seed.band.pose(i)[1] += w[i] * offset.y();
    }
  }
  first = {robotState.x, robotState.y, first[2] + angleDifference(robotState.yaw, first[2])};
  seed.band.setFix(0, PoseFix::Pose);
  const std::size_t last = seed.band.poseCount() - 1;
  auto& end = seed.band.pose(last);
  end[0] = goal.x;
  end[1] = goal.y;
  if (task.goal_yaw) end[2] += angleDifference(*task.goal_yaw, end[2]);
  seed.start_velocity = toBodyFrame(robotState);
  TrajectorySample goalSample = goal;
  goalSample.yaw = end[2];
  seed.goal_velocity = toBodyFrame(goalSample);
  seed.goal_velocity_world = {goal.vx, goal.vy, goal.wz};
  seed.goal_velocity_free = task.free_goal_velocity;
  seed.start_time = robotState.t;
  for (const auto& s : globalPlan.samples()) seed.reference.emplace_back(s.x, s.y);
  seed.leg_headings = report_.leg_headings;
  task_ = task;
  return run(std::move(seed), 0.0, 0.0);
}

}  // namespace kinonav
