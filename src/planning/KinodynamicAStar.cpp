#include "kinonav/planning/KinodynamicAStar.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/collision/ProblemContext.h"
#include "kinonav/common/NumberChecks.h"
#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/KinodynamicObjective.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/OmniGoal.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniPropagator.h"
#include "kinonav/planning/PrimitiveLattice.h"
#include "kinonav/planning/SoftCostIntegral.h"
#include "kinonav/planning/VelocityGauge.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <typeinfo>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kinonav {

namespace {

constexpr double kEps = 1e-9;
constexpr std::uint32_t kNone = CellIndex::kNone;
constexpr unsigned int kMaxDim = 16;
/// Durations of the keep-the-start-acceleration primitives, in units of tau.
constexpr double kKeepDurations[] = {0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0};
/// Goal states sampled from a GoalSampleableRegion for the heuristic and shots.
constexpr unsigned int kMaxTargets = 8;
/// Velocity lattices larger than this get no VelocityGauge (their hull is nearly the speed disc).
constexpr std::size_t kMaxGaugeVelocities = 20000;

double* valuesOf(ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
double* valuesOf(oc::Control* c) { return c->as<oc::RealVectorControlSpace::ControlType>()->values; }

double norm(const double* v, unsigned int n) {
  double s = 0.0;
  for (unsigned int i = 0; i < n; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

/// The owner named in setters' errors (common/NumberChecks).
constexpr const char* kOwner = "KinodynamicAStar";

}  // namespace

const char* toString(SearchTermination t) {
  switch (t) {
    case SearchTermination::NotRun: return "not run";
    case SearchTermination::Solved: return "solved";
    case SearchTermination::OpenListExhausted: return "goal unreachable (search exhausted)";
    case SearchTermination::ExpansionLimit: return "expansion limit";
    case SearchTermination::TerminationCondition: return "time limit";
    case SearchTermination::InvalidStart: return "start in collision";
    case SearchTermination::InvalidGoal: return "goal in collision";
  }
  return "?";
}

KinodynamicAStar::KinodynamicAStar(const oc::SpaceInformationPtr& si)
    : ob::Planner(si, "KinodynamicAStar"), siC_(si.get()) {
  specs_.approximateSolutions = true;
  specs_.directed = true;
  specs_.optimizingPaths = true;
  specs_.multithreaded = false;

  declareParam<double>("tau", this, &KinodynamicAStar::setTau, &KinodynamicAStar::getTau, "0.05:0.05:2.0");
  declareParam<unsigned int>("mu", this, &KinodynamicAStar::setMu, &KinodynamicAStar::getMu, "1:1:6");
  declareParam<double>("rho", this, &KinodynamicAStar::setRho, &KinodynamicAStar::getRho, "0.01:0.01:100.0");
  declareParam<double>("rho_c", this, &KinodynamicAStar::setRhoC, &KinodynamicAStar::getRhoC, "0.0:0.1:100.0");
  declareParam<double>("lambda_heuristic", this, &KinodynamicAStar::setLambdaHeuristic,
                       &KinodynamicAStar::getLambdaHeuristic, "0.0:0.1:10.0");
  declareParam<double>("resolution", this, &KinodynamicAStar::setResolution, &KinodynamicAStar::getResolution,
                       "0.01:0.01:2.0");
  declareParam<double>("velocity_resolution", this, &KinodynamicAStar::setVelocityResolution,
                       &KinodynamicAStar::getVelocityResolution, "-1.0:0.05:2.0");
  declareParam<unsigned int>("max_expansions", this, &KinodynamicAStar::setMaxExpansions,
                             &KinodynamicAStar::getMaxExpansions, "1:1000:10000000");
  declareParam<double>("shot_distance", this, &KinodynamicAStar::setShotDistance,
                       &KinodynamicAStar::getShotDistance, "0.0:0.5:50.0");
  declareParam<double>("line_shot_distance", this, &KinodynamicAStar::setLineShotDistance,
                       &KinodynamicAStar::getLineShotDistance, "0.0:0.5:1000.0");
  declareParam<bool>("arc_shots", this, &KinodynamicAStar::setArcShots, &KinodynamicAStar::getArcShots, "0,1");
  declareParam<double>("jump_distance", this, &KinodynamicAStar::setJumpDistance, &KinodynamicAStar::getJumpDistance,
                       "0.0:0.5:100.0");
  declareParam<double>("goal_tolerance", this, &KinodynamicAStar::setGoalTolerance,
                       &KinodynamicAStar::getGoalTolerance, "0.0:0.05:5.0");
  declareParam<double>("collision_resolution", this, &KinodynamicAStar::setCollisionResolution,
                       &KinodynamicAStar::getCollisionResolution, "0.0:0.01:1.0");
  declareParam<double>("max_speed", this, &KinodynamicAStar::setMaxSpeed, &KinodynamicAStar::getMaxSpeed,
                       "0.0:0.05:10.0");
  declareParam<double>("max_start_acceleration_jump", this, &KinodynamicAStar::setMaxStartAccelerationJump,
                       &KinodynamicAStar::getMaxStartAccelerationJump, "-1.0:0.05:10.0");
  declareParam<bool>("obstacle_heuristic", this, &KinodynamicAStar::setObstacleHeuristic,
                     &KinodynamicAStar::getObstacleHeuristic, "0,1");
  declareParam<bool>("soft_cost_heuristic", this, &KinodynamicAStar::setSoftCostHeuristic,
                     &KinodynamicAStar::getSoftCostHeuristic, "0,1");
  declareParam<double>("obstacle_heuristic_resolution", this, &KinodynamicAStar::setObstacleHeuristicResolution,
                       &KinodynamicAStar::getObstacleHeuristicResolution, "0.05:0.05:2.0");
  declareParam<std::string>("model", this, &KinodynamicAStar::setModel, &KinodynamicAStar::getModel,
                            "auto,isotropic,omni");
  declareParam<double>("yaw_resolution", this, &KinodynamicAStar::setYawResolution,
                       &KinodynamicAStar::getYawResolution, "0.05:0.05:3.14");
  declareParam<unsigned int>("yaw_rate_cells", this, &KinodynamicAStar::setYawRateCells,
                             &KinodynamicAStar::getYawRateCells, "1:2:9");
  declareParam<int>("velocity_gauge_heuristic", this, &KinodynamicAStar::setVelocityGaugeHeuristic,
                    &KinodynamicAStar::getVelocityGaugeHeuristic, "-1:1:1");
  declareParam<bool>("anytime", this, &KinodynamicAStar::setAnytime, &KinodynamicAStar::getAnytime, "0,1");
  declareParam<double>("anytime_lambda_step", this, &KinodynamicAStar::setAnytimeLambdaStep,
                       &KinodynamicAStar::getAnytimeLambdaStep, "0.05:0.05:5.0");
  declareParam<double>("anytime_second_lambda", this, &KinodynamicAStar::setAnytimeSecondLambda,
                       &KinodynamicAStar::getAnytimeSecondLambda, "0.0:0.05:20.0");
  declareParam<double>("anytime_heuristic_resolution", this, &KinodynamicAStar::setAnytimeHeuristicResolution,
                       &KinodynamicAStar::getAnytimeHeuristicResolution, "-1.0:0.05:2.0");
  declareParam<double>("anytime_initial_lambda", this, &KinodynamicAStar::setAnytimeInitialLambda,
                       &KinodynamicAStar::getAnytimeInitialLambda, "0.0:0.25:20.0");
  declareParam<double>("anytime_corridor_radius", this, &KinodynamicAStar::setAnytimeCorridorRadius,
                       &KinodynamicAStar::getAnytimeCorridorRadius, "0.0:0.25:10.0");
  declareParam<double>("anytime_corridor_lambda", this, &KinodynamicAStar::setAnytimeCorridorLambda,
                       &KinodynamicAStar::getAnytimeCorridorLambda, "1.0:0.05:5.0");
  declareParam<double>("anytime_corridor_expansion_factor", this, &KinodynamicAStar::setAnytimeCorridorExpansionFactor,
                       &KinodynamicAStar::getAnytimeCorridorExpansionFactor, "0.0:1.0:1000.0");
  declareParam<unsigned int>("anytime_corridor_min_expansions", this,
                             &KinodynamicAStar::setAnytimeCorridorMinExpansions,
                             &KinodynamicAStar::getAnytimeCorridorMinExpansions, "0:500:1000000");

  // OMPL's benchmark reads progress properties from its own thread while solve() runs: they read
  // the counters solve() publishes, never stats_ (a data race ThreadSanitizer reports).
  addPlannerProgressProperty("expansions INTEGER",
                             [this] { return std::to_string(publishedExpansions_.load(std::memory_order_relaxed)); });
  addPlannerProgressProperty("generated nodes INTEGER",
                             [this] { return std::to_string(publishedGenerated_.load(std::memory_order_relaxed)); });
  // As OMPL's RRT* names it, so that the benchmark records (and Planner Arena plots) cost over time.
  addPlannerProgressProperty("best cost REAL",
                             [this] { return ompl::toString(publishedBestCost_.load(std::memory_order_relaxed)); });
}

KinodynamicAStar::~KinodynamicAStar() {
  freeMemory();
  if (scratch_ != nullptr) si_->freeState(scratch_);
  if (scratch2_ != nullptr) si_->freeState(scratch2_);
  if (scratchCheck_ != nullptr) si_->freeState(scratchCheck_);
  if (scratchControl_ != nullptr) siC_->freeControl(scratchControl_);
}

void KinodynamicAStar::setTau(double tau) { requirePositive(tau, kOwner, "tau"); tau_ = tau; }
void KinodynamicAStar::setMu(unsigned int mu) {
  if (mu < 1) throw std::invalid_argument("KinodynamicAStar: mu must be >= 1");
  mu_ = mu;
}
void KinodynamicAStar::setRho(double rho) { requirePositive(rho, kOwner, "rho"); rho_ = rho; }
void KinodynamicAStar::setRhoC(double rhoC) { requireNonNegative(rhoC, kOwner, "rho_c"); rhoC_ = rhoC; }
void KinodynamicAStar::setLambdaHeuristic(double lambda) {
  requireNonNegative(lambda, kOwner, "lambda_heuristic");
  lambda_.value = lambda;
  lambda_.set = true;
}
double KinodynamicAStar::getLambdaHeuristic() const { return modelValue(lambda_); }
void KinodynamicAStar::setResolution(double r) {
  requirePositive(r, kOwner, "resolution");
  resolution_.value = r;
  resolution_.set = true;
}
double KinodynamicAStar::getResolution() const { return modelValue(resolution_); }
bool KinodynamicAStar::plansOmni() const {
  return model_ == "omni" || (model_ == "auto" && omniPropagatorOf(*siC_) != nullptr);
}
void KinodynamicAStar::setVelocityResolution(double r) {
  if (!std::isfinite(r)) throw std::invalid_argument("KinodynamicAStar: velocity_resolution must be finite");
  velocityResolution_ = r;
}
void KinodynamicAStar::setMaxExpansions(unsigned int n) {
  if (n < 1) throw std::invalid_argument("KinodynamicAStar: max_expansions must be >= 1");
  maxExpansions_ = n;
}
void KinodynamicAStar::setShotDistance(double d) { requireNonNegative(d, kOwner, "shot_distance"); shotDistance_ = d; }
void KinodynamicAStar::setLineShotDistance(double d) {
  requireNonNegative(d, kOwner, "line_shot_distance");
  lineShotDistance_ = d;
}
void KinodynamicAStar::setJumpDistance(double d) {
  requireNonNegative(d, kOwner, "jump_distance");
  jumpDistance_ = d;
}
void KinodynamicAStar::setGoalTolerance(double t) { requireNonNegative(t, kOwner, "goal_tolerance"); goalTolerance_ = t; }
void KinodynamicAStar::setCollisionResolution(double r) {
  requireNonNegative(r, kOwner, "collision_resolution");
  collisionResolution_ = r;
}
void KinodynamicAStar::setMaxSpeed(double s) { requireNonNegative(s, kOwner, "max_speed"); maxSpeed_ = s; }
double KinodynamicAStar::getMaxSpeed() const {
  // Ours, else the total speed bound kinonav's validity checker enforces.
  if (maxSpeed_ > 0.0) return maxSpeed_;
  const auto* checker = dynamic_cast<const DoubleIntegratorValidityChecker*>(si_->getStateValidityChecker().get());
  return checker != nullptr ? checker->options().max_speed : 0.0;
}
double KinodynamicAStar::getCollisionResolution() const {
  // Ours, else no farther apart than a costmap cell on kinonav's problems (the condition after eq. 14).
  if (collisionResolution_ > 0.0) return collisionResolution_;
  const ProblemContext* context = problemContextOf(*si_);
  return context != nullptr && context->costmap ? context->costmap->resolution() : 0.0;
}
void KinodynamicAStar::setMaxStartAccelerationJump(double j) {
  if (!std::isfinite(j)) throw std::invalid_argument("KinodynamicAStar: max_start_acceleration_jump must be finite");
  maxStartJump_ = j;
}
void KinodynamicAStar::setObstacleHeuristicResolution(double r) {
  requirePositive(r, kOwner, "obstacle_heuristic_resolution");
  obstacleHeuristicResolution_ = r;
}
void KinodynamicAStar::setModel(const std::string& model) {
  if (model != "auto" && model != "isotropic" && model != "omni")
    throw std::invalid_argument("KinodynamicAStar: model must be auto, isotropic or omni, got '" + model + "'");
  model_ = model;
}
void KinodynamicAStar::setYawResolution(double r) { requirePositive(r, kOwner, "yaw_resolution"); yawResolution_ = r; }
void KinodynamicAStar::setYawRateCells(unsigned int cells) {
  if (cells % 2 == 0)
    throw std::invalid_argument("KinodynamicAStar: yaw_rate_cells must be odd (a middle cell for not turning), got " +
                                std::to_string(cells));
  yawRateCells_ = cells;
}
void KinodynamicAStar::setAnytimeLambdaStep(double step) {
  requirePositive(step, kOwner, "anytime_lambda_step");
  anytimeStep_.value = step;
  anytimeStep_.set = true;
}
void KinodynamicAStar::setAnytimeSecondLambda(double lambda) {
  requireNonNegative(lambda, kOwner, "anytime_second_lambda");
  if (lambda > 0.0 && lambda < 1.0)
    throw std::invalid_argument("KinodynamicAStar: anytime_second_lambda must be 0 or >= 1, got " +
                                std::to_string(lambda));
  anytimeSecondLambda_.value = lambda;
  anytimeSecondLambda_.set = true;
}
double KinodynamicAStar::getAnytimeSecondLambda() const { return modelValue(anytimeSecondLambda_); }
void KinodynamicAStar::setAnytimeHeuristicResolution(double r) {
  if (r != -1.0) requireNonNegative(r, kOwner, "anytime_heuristic_resolution");
  anytimeHeuristicResolution_ = r;
}
void KinodynamicAStar::setAnytimeInitialLambda(double lambda) {
  requireNonNegative(lambda, kOwner, "anytime_initial_lambda");
  anytimeInitialLambda_ = lambda;
}
void KinodynamicAStar::setAnytimeCorridorRadius(double radius) {
  requireNonNegative(radius, kOwner, "anytime_corridor_radius");
  anytimeCorridorRadius_ = radius;
}
void KinodynamicAStar::setAnytimeCorridorLambda(double lambda) {
  if (!(lambda >= 1.0))
    throw std::invalid_argument("KinodynamicAStar: anytime_corridor_lambda must be >= 1, got " + std::to_string(lambda));
  anytimeCorridorLambda_ = lambda;
}
void KinodynamicAStar::setAnytimeCorridorExpansionFactor(double factor) {
  requireNonNegative(factor, kOwner, "anytime_corridor_expansion_factor");
  anytimeCorridorExpansionFactor_ = factor;
}
void KinodynamicAStar::setVelocityGaugeHeuristic(int mode) {
  if (mode < -1 || mode > 1)
    throw std::invalid_argument("KinodynamicAStar: velocity_gauge_heuristic must be -1, 0 or 1, got " +
                                std::to_string(mode));
  velocityGaugeHeuristic_ = mode;
}
void KinodynamicAStar::setStartAcceleration(const std::vector<double>& a) {
  for (double x : a)
    if (!std::isfinite(x)) throw std::invalid_argument("KinodynamicAStar: start acceleration must be finite");
  startAcceleration_ = a;
}

void KinodynamicAStar::setup() {
  ob::Planner::setup();
  n_ = doubleIntegratorDimension(*siC_);  // throws ompl::Exception on other spaces
  if (n_ > kMaxDim) throw ompl::Exception("KinodynamicAStar: at most 16 position dimensions");
  if (scratch_ == nullptr) scratch_ = si_->allocState();
  if (scratch2_ == nullptr) scratch2_ = si_->allocState();
  if (scratchCheck_ == nullptr) scratchCheck_ = si_->allocState();
  if (scratchControl_ == nullptr) scratchControl_ = siC_->allocControl();
  if (pdef_ && pdef_->getGoal() && pdef_->getStartStateCount() > 0) buildProblemGrids();
}

void KinodynamicAStar::buildProblemGrids() {
  // The problem as solve() reads it, then the grids its heuristic builds: solve() finds them kept
  // (KinodynamicHeuristic restarts a grid of the same map, cell size and rate).
  try {
    prepareProblem();
  } catch (const ompl::Exception&) {
    return;  // a problem this planner cannot plan on: solve() reports it
  }
  keepValidTargets();
  buildHeuristic(obstacleHeuristicResolution_);
  if (anytime_) refineHeuristic();
}

int KinodynamicAStar::collisionSamples(double maxSpeed, double duration) const {
  // Spacing <= collision resolution (the condition after eq. 14) ...
  int samples = std::max(1, static_cast<int>(std::ceil(maxSpeed * duration / effCollisionResolution_)));
  // ... and a multiple of the propagation steps, so that every state PathControl::check() visits
  // (propagateWhileValid, one step at a time) is one the search has checked.
  if (stepSize_ > 0.0) {
    const int steps = std::max(1, static_cast<int>(std::lround(duration / stepSize_)));
    samples = steps * ((samples + steps - 1) / steps);
  }
  return samples;
}

double KinodynamicAStar::wholeSteps(double duration) const {
  if (!(stepSize_ > 0.0)) return duration;
  return stepSize_ * std::max(1.0, std::round(duration / stepSize_));
}

void KinodynamicAStar::freeMemory() {
  for (ob::State* s : exportedStates_) si_->freeState(s);
  for (oc::Control* c : exportedControls_) siC_->freeControl(c);
  exportedStates_.clear();
  exportedControls_.clear();
  nodes_.clear();
  values_.clear();
  open_.clear();
  cells_.clear();
}

void KinodynamicAStar::clear() {
  ob::Planner::clear();
  freeMemory();
  termination_ = SearchTermination::NotRun;
  stats_ = SearchStatistics{};
  publishedExpansions_.store(0, std::memory_order_relaxed);
  publishedGenerated_.store(0, std::memory_order_relaxed);
  publishedBestCost_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
  solutions_.clear();
  incons_.clear();
  closest_ = bestShotEnd_ = solution_ = kNone;
}

void KinodynamicAStar::prepareProblem() {
  readBounds();
  readProblemContext();
  buildLattice();
  buildCellKeys();
  sampleGoalTargets();
  prepareOmni();
}

void KinodynamicAStar::readBounds() {
  n_ = doubleIntegratorDimension(*siC_);
  stride_ = 3 * n_;
  const ob::RealVectorBounds& b = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  posLow_.assign(b.low.begin(), b.low.begin() + n_);
  posHigh_.assign(b.high.begin(), b.high.begin() + n_);
  velLow_.assign(b.low.begin() + n_, b.low.end());
  velHigh_.assign(b.high.begin() + n_, b.high.end());
  const ob::RealVectorBounds& cb = siC_->getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
  uLow_ = cb.low;
  uHigh_ = cb.high;
}

void KinodynamicAStar::readProblemContext() {
  closedForm_ = dynamic_cast<const DoubleIntegratorPropagator*>(siC_->getStatePropagator().get()) != nullptr;
  objective_ = nullptr;
  if (pdef_ && pdef_->hasOptimizationObjective())
    objective_ = dynamic_cast<const KinodynamicObjective*>(pdef_->getOptimizationObjective().get());
  effRho_ = objective_ != nullptr ? objective_->rho() : rho_;
  effLambda_ = getLambdaHeuristic();
  effResolution_ = getResolution();
  stepSize_ = siC_->getPropagationStepSize();
  effTau_ = wholeSteps(tau_);
  if (std::fabs(effTau_ - tau_) > 1e-9 * tau_)
    OMPL_INFORM("%s: tau %g s is searched as %g s, a whole number of propagation steps (%g s)", getName().c_str(), tau_,
                effTau_, stepSize_);
  // kinonav's own checker, looked up once: its costmap feeds the obstacle-aware heuristic, its speed
  // bound the velocity rules; exactly that type (n = 2 or omni) also vouches for clear discs.
  const ob::StateValidityChecker* checker = si_->getStateValidityChecker().get();
  kinonavChecker_ = dynamic_cast<const DoubleIntegratorValidityChecker*>(checker);
  clearanceChecker_ = nullptr;
  if (kinonavChecker_ != nullptr && (n_ == 2 || omniPropagatorOf(*siC_) != nullptr) &&
      typeid(*checker) == typeid(DoubleIntegratorValidityChecker))
    clearanceChecker_ = kinonavChecker_;
  effMaxSpeed_ = getMaxSpeed();
  effCollisionResolution_ = getCollisionResolution();
  if (effCollisionResolution_ == 0.0)
    effCollisionResolution_ = si_->getStateValidityCheckingResolution() * si_->getStateSpace()->getMaximumExtent();
  if (!(effCollisionResolution_ > 0.0)) throw ompl::Exception("KinodynamicAStar: collision resolution must be > 0");

  // Speed caps for T_min of the heuristic and for the generic propagation step.
  speedCap_.assign(n_, 0.0);
  for (unsigned int i = 0; i < n_; ++i) speedCap_[i] = std::max(std::fabs(velLow_[i]), std::fabs(velHigh_[i]));
  speedCapNorm_ = norm(speedCap_.data(), n_);
  if (effMaxSpeed_ > 0.0) speedCapNorm_ = std::min(speedCapNorm_, effMaxSpeed_);
}

void KinodynamicAStar::buildLattice() {
  // Acceleration lattice (eq. 6): mu steps on each side of 0 per axis.
  primitives_ = boxLattice(uLow_, uHigh_, mu_, latticeStep_);

  // Velocity cells: by default one lattice step of velocity change (u_max / mu * tau), so that a
  // node at rest and one that has just accelerated do not compete for the same cell. Cells by
  // position alone make a primitive from rest that stays inside its (closed) start cell useless,
  // which starves the search when 0.5 u_max tau^2 is below the cell size.
  effVelocityResolution_ = velocityResolution_;
  if (effVelocityResolution_ < 0.0) {
    effVelocityResolution_ = std::numeric_limits<double>::infinity();
    for (unsigned int i = 0; i < n_; ++i)
      if (latticeStep_[i] > 0.0) effVelocityResolution_ = std::min(effVelocityResolution_, latticeStep_[i] * effTau_);
    if (!std::isfinite(effVelocityResolution_)) effVelocityResolution_ = 0.0;
  }
}

void KinodynamicAStar::buildCellKeys() {
  // Cell keys: mixed radix, velocity cells as the lowest digits, then x, y, ... so that the
  // cells a node's primitives reach are close together in the key space.
  radix_.assign(2 * n_, 1);
  long double total = 1.0L;
  for (unsigned int i = 0; i < n_; ++i) {
    radix_[i] = static_cast<std::uint64_t>(std::floor((posHigh_[i] - posLow_[i]) / effResolution_)) + 1;
    total *= radix_[i];
    if (effVelocityResolution_ > 0.0) {
      radix_[n_ + i] =
          static_cast<std::uint64_t>(std::floor((velHigh_[i] - velLow_[i]) / effVelocityResolution_)) + 1;
      total *= radix_[n_ + i];
    }
  }
  if (total > 9.0e18L)
    throw ompl::Exception("KinodynamicAStar: resolution too fine for the state bounds (more than 2^63 cells)");
  keySpace_ = static_cast<std::uint64_t>(total);
}

void KinodynamicAStar::sampleGoalTargets() {
  // Goal states for the heuristic and the shots.
  goal_.reset(si_, pdef_->getGoal().get(), n_, goalTolerance_);
  targets_ = goal_.sampleTargets(
      scratch_, kMaxTargets, [this](const double* x) { return positionInBounds(x) && isValidState(x); }, velLow_,
      velHigh_);
}

bool KinodynamicAStar::keepValidTargets() {
  // Goal states given explicitly must be valid places; sampled ones that are not are dropped.
  const bool hadTargets = !targets_.empty();
  std::vector<GoalTarget> valid;
  for (const GoalTarget& t : targets_)
    if (positionInBounds(t.state.data()) && isValidState(t.state.data())) valid.push_back(t);
  targets_ = std::move(valid);
  return !(hadTargets && targets_.empty() && goal_.explicitStates());
}

void KinodynamicAStar::buildHeuristic(double cellSize) {
  HeuristicLimits limits;
  limits.n = n_;
  limits.rho = effRho_;
  limits.speedCap = speedCap_;
  limits.maxSpeed = effMaxSpeed_;
  limits.speedCapNorm = speedCapNorm_;
  heuristic_.reset(std::move(limits));
  // Obstacle-aware bounds: lazily searched coarse grids from the goal towards the first start.
  if (!obstacleHeuristic_ || !(n_ == 2 || omni_ != nullptr) || targets_.size() != 1 ||
      pdef_->getStartStateCount() == 0 || kinonavChecker_ == nullptr)
    return;
  GeodesicProblem problem;
  problem.costmap = &kinonavChecker_->costmap();
  problem.costThreshold = kinonavChecker_->options().cost_threshold;
  problem.cellSize = cellSize;
  problem.goalX = targets_[0].state[0];
  problem.goalY = targets_[0].state[1];
  const double* s0 = valuesOf(pdef_->getStartState(0));
  problem.startX = s0[0];
  problem.startY = s0[1];
  problem.speed = effMaxSpeed_ > 0.0 ? effMaxSpeed_ : speedCapNorm_;
  // The soft cost's own lower bound, when the objective's F is read from the checker's costmap.
  if (softCostHeuristic_ && objective_ != nullptr && objective_->hasSoftCost() &&
      objective_->costmap().get() == problem.costmap)
    problem.rhoC = objective_->rhoC();
  if (useVelocityGauge()) applyVelocityGauge(problem);
  heuristic_.buildGeodesic(problem);
}

bool KinodynamicAStar::useVelocityGauge() const {
  if (velocityGaugeHeuristic_ == 0 || (velocityGaugeHeuristic_ < 0 && !anytime_)) return false;
  // Every velocity of the search on one lattice: the closed-form isotropic primitives of one
  // duration (the start-acceleration primitives have others) from starts on the lattice.
  if (omni_ != nullptr || n_ != 2 || !closedForm_) return false;
  for (std::size_t p = 0; p < primitives_.size(); p += n_)
    for (unsigned int i = 0; i < n_; ++i) {
      if (!(latticeStep_[i] > 0.0)) return false;
      const double k = primitives_[p + i] / latticeStep_[i];
      if (std::fabs(k - std::round(k)) > 1e-9) return false;
    }
  for (unsigned int s = 0; s < pdef_->getStartStateCount(); ++s) {
    const double* x = valuesOf(pdef_->getStartState(s));
    if (startAcceleration_.size() == n_ && norm(x + n_, n_) > kEps) return false;
    if (!velocityAllowed(x + n_, x + n_)) return false;  // a start above a limit holds other velocities
    for (unsigned int i = 0; i < n_; ++i) {
      const double k = x[n_ + i] / (latticeStep_[i] * effTau_);
      if (std::fabs(k - std::round(k)) > 1e-9) return false;
    }
  }
  return true;
}

void KinodynamicAStar::applyVelocityGauge(GeodesicProblem& problem) {
  const std::array<double, 2> step{latticeStep_[0] * effTau_, latticeStep_[1] * effTau_};
  const std::array<double, 7> key{step[0], step[1], velLow_[0], velLow_[1], velHigh_[0], velHigh_[1], effMaxSpeed_};
  if (gaugeKey_ != key) {
    gaugeKey_ = key;
    gauge_ = GridGauge{};
    // Every start is on the lattice through 0 (useVelocityGauge), so its velocities are the same set.
    const auto velocities = latticeVelocities({0.0, 0.0}, step, {velLow_[0], velLow_[1]},
                                              {velHigh_[0], velHigh_[1]}, effMaxSpeed_, kMaxGaugeVelocities);
    try {
      if (!velocities.empty()) gauge_ = VelocityGauge(velocities).gridGauge();
    } catch (const std::invalid_argument&) {
      gauge_ = GridGauge{};  // the set cannot move in every direction: no gauge
    }
  }
  if (!(gauge_.axisTime > 0.0)) return;
  problem.axisTime = gauge_.axisTime;
  problem.diagonalTime = gauge_.diagonalTime;
  problem.gridRatio = gauge_.gridRatio;
  // A shot (within shot_distance of the goal) leaves the lattice: at most that distance at the
  // speed bound instead of the gauge's slowest heading.
  problem.slackTime = shotDistance_ * std::max(0.0, gauge_.maxTime - 1.0 / problem.speed);
}

bool KinodynamicAStar::positionInBounds(const double* x) const {
  for (unsigned int i = 0; i < n_; ++i)
    if (!(x[i] >= posLow_[i] && x[i] <= posHigh_[i])) return false;
  return true;
}

bool KinodynamicAStar::discInPositionBounds(const double* x, double radius) const {
  for (unsigned int i = 0; i < n_; ++i)
    if (!(x[i] - radius >= posLow_[i] && x[i] + radius <= posHigh_[i])) return false;
  return true;
}

bool KinodynamicAStar::velocityAllowed(const double* vStart, const double* v) const {
  // Inside every limit, or (for a start above a limit) strictly back towards it.
  for (unsigned int i = 0; i < n_; ++i) {
    const double over = std::max({0.0, v[i] - velHigh_[i], velLow_[i] - v[i]});
    if (over > kEps) {
      const double overStart = std::max({0.0, vStart[i] - velHigh_[i], velLow_[i] - vStart[i]});
      if (!(over < overStart)) return false;
    }
  }
  if (effMaxSpeed_ > 0.0) {
    const double s = norm(v, n_);
    if (s > effMaxSpeed_ + kEps && !(s < norm(vStart, n_))) return false;
  }
  return true;
}

bool KinodynamicAStar::isValidState(const double* x) {
  ++stats_.validityChecks;
  double* y = valuesOf(scratchCheck_);
  std::copy(x, x + 2 * n_, y);
  // The planner owns the velocity limits (a start above them may slow down over a few primitives);
  // the checker is asked about such states with the velocity brought inside the limits.
  double v2 = 0.0;
  for (unsigned int i = 0; i < n_; ++i) {
    y[n_ + i] = std::clamp(y[n_ + i], velLow_[i], velHigh_[i]);
    v2 += y[n_ + i] * y[n_ + i];
  }
  if (effMaxSpeed_ > 0.0 && v2 > effMaxSpeed_ * effMaxSpeed_) {
    const double scale = effMaxSpeed_ / std::sqrt(v2);
    for (unsigned int i = 0; i < n_; ++i) y[n_ + i] *= scale;
  }
  return si_->isValid(scratchCheck_);
}

bool KinodynamicAStar::cellKey(const double* x, std::uint64_t& key) const {
  if (omni_ != nullptr) return omniCellKey(x, key);
  // Truncation is floor for the non-negative offsets (libm's floor is a call on plain x86-64).
  key = 0;
  std::uint64_t mult = 1;
  if (effVelocityResolution_ > 0.0) {
    const double inv = 1.0 / effVelocityResolution_;
    for (unsigned int i = 0; i < n_; ++i) {
      const std::uint64_t cells = radix_[n_ + i];
      const double c = (x[n_ + i] - velLow_[i]) * inv;
      // Clamped: a start above the limits shares the outermost cell.
      const std::uint64_t k = c <= 0.0 ? 0 : std::min(static_cast<std::uint64_t>(c), cells - 1);
      key += k * mult;
      mult *= cells;
    }
  }
  const double inv = 1.0 / effResolution_;
  for (unsigned int i = 0; i < n_; ++i) {
    const double c = (x[i] - posLow_[i]) * inv;
    if (!(c >= 0.0) || c >= static_cast<double>(radix_[i])) return false;
    key += static_cast<std::uint64_t>(c) * mult;
    mult *= radix_[i];
  }
  return true;
}

double KinodynamicAStar::heuristic(const double* x) {
  if (targets_.empty()) return heuristic_.regionBound(goal_, x);
  // Obstacle-aware minimum travel time (one target only; see the class comment).
  const double tGeo = heuristic_.minimumTime(x[0], x[1]);
  if (tGeo == KinodynamicHeuristic::kUnreachable) return tGeo;
  if (effLambda_ == 0.0) return 0.0;
  // Time plus soft cost along the cheapest grid path, with the same grid corrections as tGeo.
  const double timeAndSoft = heuristic_.timeAndSoftCost(x[0], x[1]);
  if (timeAndSoft == KinodynamicHeuristic::kUnreachable) return timeAndSoft;
  if (omni_ != nullptr) {
    const double softAlone = heuristic_.softCost(x[0], x[1]);
    if (softAlone == KinodynamicHeuristic::kUnreachable) return softAlone;
    return omniHeuristic(x, tGeo, timeAndSoft, softAlone);
  }
  return std::max(heuristic_.obvpBound(x, targets_, tGeo), timeAndSoft);
}

double KinodynamicAStar::goalDistance(const double* x, bool& satisfied) const {
  writeState(x, scratch2_);
  const ob::Goal* goal = pdef_->getGoal().get();
  if (const auto* region = dynamic_cast<const ob::GoalRegion*>(goal)) {
    const double d = region->distanceGoal(scratch2_);
    satisfied = d <= (goalTolerance_ > 0.0 ? goalTolerance_ : region->getThreshold());
    return d;
  }
  satisfied = goal->isSatisfied(scratch2_);
  if (satisfied) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (const GoalTarget& t : targets_) {
    double d2 = 0.0;
    for (unsigned int i = 0; i < n_; ++i) d2 += (x[i] - t.state[i]) * (x[i] - t.state[i]);
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

void KinodynamicAStar::writeState(const double* x, ob::State* s) const {
  std::copy(x, x + 2 * n_, valuesOf(s));
}

std::uint32_t KinodynamicAStar::addNode(const double* state, const double* control, double duration,
                                        std::uint32_t parent, double g, NodeKind kind) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  if (index == kNone) throw ompl::Exception("KinodynamicAStar: node pool exhausted");
  Node node;
  node.g = g;
  node.duration = duration;
  node.parent = parent;
  node.kind = kind;
  nodes_.push_back(node);
  values_.insert(values_.end(), state, state + 2 * n_);
  if (control != nullptr)
    values_.insert(values_.end(), control, control + n_);
  else
    values_.insert(values_.end(), n_, 0.0);
  return index;
}

KinodynamicAStar::OpenEntry KinodynamicAStar::openEntry(std::uint32_t node) const {
  const Node& nd = nodes_[node];
  const double weighted = weight_ * nd.h;
  return {nd.g + weighted, weighted, node};
}

void KinodynamicAStar::pushOpen(std::uint32_t node) {
  if (corridorActive_ && !inCorridor(node)) {
    parked_.push_back(node);  // open again in the next global round
    return;
  }
  open_.push_back(openEntry(node));
  std::push_heap(open_.begin(), open_.end(), openAfter);
}

bool KinodynamicAStar::openAfter(const OpenEntry& a, const OpenEntry& b) {
  // Min-heap on f; on equal f prefer the smaller h (deeper node).
  return a.f > b.f || (a.f == b.f && a.h > b.h);
}

bool KinodynamicAStar::popOpen(std::uint32_t& node) {
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), openAfter);
    const OpenEntry e = open_.back();
    open_.pop_back();
    const Node& nd = nodes_[e.node];
    if (nd.closed) continue;
    // Lazy deletion: a node whose cell now belongs to a cheaper node is stale.
    if (nd.kind != NodeKind::ShotEnd && nd.kind != NodeKind::InCellTurn && cells_.find(nd.cell) != e.node) continue;
    node = e.node;
    return true;
  }
  return false;
}

bool KinodynamicAStar::motionSamplesValid(const double* from, double duration, double vmax, const ChordBend& bend,
                                          double fromRadius, const MotionStateAt& stateAt) {
  const int I = collisionSamples(vmax, duration);
  const double dt = duration / I;
  double previous[2] = {from[0], from[1]};
  double previousRadius = fromRadius;
  double x[2 * kMaxDim];
  for (int i = 1; i <= I; ++i) {
    stateAt(i == I ? duration : duration * i / I, x);  // the last one at the end itself
    if (!positionInBounds(x) || !isValidState(x)) return false;
    if (clearanceChecker_ == nullptr) continue;
    const double radius = clearanceChecker_->clearRadius(x[0], x[1]);
    if (!centreIntervalValid(*clearanceChecker_, previous, previousRadius, x, radius, duration * (i - 1) / I, dt, vmax,
                             bend, stateAt))
      return false;
    previous[0] = x[0], previous[1] = x[1];
    previousRadius = radius;
  }
  return true;
}

bool KinodynamicAStar::checkMotion(const double* from, const double* u, double duration, double* end,
                                   double& cost) {
  if (omni_ != nullptr) return omniCheckMotion(from, u, duration, end, cost);
  // Effort and time first (cheap); collision, then the soft cost of what is valid.
  double u2 = 0.0;
  for (unsigned int i = 0; i < n_; ++i) u2 += u[i] * u[i];
  cost = (u2 + effRho_) * duration;  // eq. 8
  const bool soft = objective_ != nullptr && objective_->hasSoftCost();

  if (closedForm_) {
    DoubleIntegratorPropagator::integrate(from, u, duration, n_, end);
    // Velocity is affine in t and every limit is convex: the ends decide.
    if (!velocityAllowed(from + n_, end + n_)) return false;
    if (!positionInBounds(end)) return false;
    const double vmax = std::max(norm(from + n_, n_), norm(end + n_, n_));
    // |p(t) - p0| <= (largest speed) t, and the speed is largest at an end: the motion stays in the
    // disc of radius vmax duration. If that disc is clear (and in bounds) every sample is valid.
    const double fromRadius = clearanceChecker_ != nullptr ? clearanceChecker_->clearRadius(from[0], from[1]) : 0.0;
    const bool clear = clearanceChecker_ != nullptr && discInPositionBounds(from, vmax * duration) &&
                       fromRadius > vmax * duration;
    if (!clear) {
      // p'' = u: the path leaves a chord dt long by at most |u| dt^2 / 8.
      ChordBend bend;
      bend.accel = norm(u, n_);
      if (!motionSamplesValid(from, duration, vmax, bend, fromRadius, [&](double s, double* x) {
            DoubleIntegratorPropagator::integrate(from, u, s, n_, x);
          }))
        return false;
    }
    // The soft cost only for motions that survive (about half of them do not near walls).
    if (soft) cost = objective_->primitiveCost(from, from + n_, u, duration);
    return true;
  }

  // The user's propagator, in steps no longer than collision_resolution at the speed cap.
  const int I = collisionSamples(speedCapNorm_, duration);
  const double dt = duration / I;
  std::copy(u, u + n_, valuesOf(scratchControl_));
  writeState(from, scratch2_);
  const auto& propagator = siC_->getStatePropagator();
  const std::size_t dim = 2 * n_;
  if (soft) samples_.assign(from, from + dim);  // the soft cost's samples: from, then each step's state
  for (int i = 1; i <= I; ++i) {
    propagator->propagate(scratch2_, scratchControl_, dt, scratch_);
    const double* x = valuesOf(scratch_);
    if (!positionInBounds(x) || !velocityAllowed(from + n_, x + n_) || !isValidState(x)) return false;
    if (soft) samples_.insert(samples_.end(), x, x + dim);
    std::swap(scratch_, scratch2_);
  }
  std::copy(valuesOf(scratch2_), valuesOf(scratch2_) + dim, end);
  if (soft) {
    const double softSum = softCostSampleSum(*objective_->costmap(), I + 1, [&](int i, double& px, double& py,
                                                                                double& speed) {
      const double* x = &samples_[i * dim];
      px = x[0];
      py = x[1];
      speed = std::sqrt(x[n_] * x[n_] + x[n_ + 1] * x[n_ + 1]);
    });
    cost += objective_->rhoC() * softSum * dt;  // eq. 19 over the propagated samples (eq. 18)
  }
  return true;
}

void KinodynamicAStar::tryPrimitive(std::uint32_t parent, const double* u, double duration) {
  if (omni_ != nullptr) {
    omniTryPrimitive(parent, u, duration);
    return;
  }
  double from[2 * kMaxDim];
  std::copy(stateOf(parent), stateOf(parent) + 2 * n_, from);  // values_ may grow below
  double end[2 * kMaxDim];
  const double g0 = nodes_[parent].g;

  std::uint32_t existing = kNone;
  std::uint64_t key = 0;
  if (closedForm_) {
    // Cheap rejections before any validity check: closed or cheaper cell.
    DoubleIntegratorPropagator::integrate(from, u, duration, n_, end);
    if (!cellKey(end, key)) return;
    existing = cells_.find(key);
    if (existing != kNone) {
      if (nodes_[existing].closed && !anytime_) return;
      double u2 = 0.0;
      for (unsigned int i = 0; i < n_; ++i) u2 += u[i] * u[i];
      if (g0 + (u2 + effRho_) * duration >= nodes_[existing].g) return;  // soft cost only adds
    }
  }
  double cost = 0.0;
  if (!checkMotion(from, u, duration, end, cost)) return;
  if (!closedForm_) {
    if (!cellKey(end, key)) return;
    existing = cells_.find(key);
    if (existing != kNone && nodes_[existing].closed && !anytime_) return;
  }
  admitPrimitive(parent, u, duration, end, g0 + cost, key, existing);
}

void KinodynamicAStar::admitPrimitive(std::uint32_t parent, const double* u, double duration, const double* end,
                                      double g, std::uint64_t key, std::uint32_t existing) {
  if (existing != kNone && g >= nodes_[existing].g) return;
  const double h = heuristic(end);
  if (h == std::numeric_limits<double>::infinity()) return;  // no way to the goal from there
  const std::uint32_t child = addNode(end, u, duration, parent, g, NodeKind::Primitive);
  nodes_[child].cell = key;
  nodes_[child].h = h;
  if (existing != kNone) nodes_[child].reopened = nodes_[existing].expanded || nodes_[existing].reopened;
  cells_.set(key, child);
  if (existing != kNone) ++stats_.decreaseKeys;  // the old entry stays in the heap, stale
  if (existing != kNone && nodes_[existing].closed)
    noteInconsistent(child);  // anytime only: expanded in the next iteration
  else
    pushOpen(child);
  noteGenerated(child);
}

void KinodynamicAStar::noteGenerated(std::uint32_t node) {
  ++stats_.generated;
  publishedGenerated_.store(stats_.generated, std::memory_order_relaxed);
  bool satisfied = false;
  const double d = goalDistance(stateOf(node), satisfied);
  if (closest_ == kNone || d < closestDistance_) {
    closest_ = node;
    closestDistance_ = d;
  }
}

void KinodynamicAStar::expand(std::uint32_t node) {
  const double* x = stateOf(node);
  const bool movingStart = nodes_[node].kind == NodeKind::Root && norm(x + n_, n_) > kEps;
  if (movingStart && startAcceleration_.size() == n_) {
    const std::size_t before = nodes_.size();
    const std::vector<double> a0 = startAcceleration_;
    bool a0Feasible = true;
    for (unsigned int i = 0; i < n_; ++i)
      a0Feasible = a0Feasible && a0[i] >= uLow_[i] - kEps && a0[i] <= uHigh_[i] + kEps;
    if (a0Feasible) {
      double previous = 0.0;
      for (double k : kKeepDurations) {
        const double duration = wholeSteps(k * effTau_);
        if (duration > previous + kEps) tryPrimitive(node, a0.data(), duration);  // rounding may repeat one
        previous = duration;
      }
    }
    for (std::size_t p = 0; p < primitives_.size(); p += n_) {
      bool near = true;
      for (unsigned int i = 0; i < n_; ++i) {
        const double jump = maxStartJump_ >= 0.0 ? maxStartJump_ : latticeStep_[i];
        near = near && std::fabs(primitives_[p + i] - a0[i]) <= jump + kEps;
      }
      if (near) tryPrimitive(node, &primitives_[p], effTau_);
    }
    if (nodes_.size() > before) return;
    OMPL_INFORM("%s: no primitive near the start acceleration is feasible; trying all", getName().c_str());
  }
  for (std::size_t p = 0; p < primitives_.size(); p += n_) tryPrimitive(node, &primitives_[p], effTau_);
}

void KinodynamicAStar::prepareShots() {
  ShotChecker checker;
  checker.motion = [this](const double* from, const double* u, double duration, double* end, double& cost) {
    return checkMotion(from, u, duration, end, cost);
  };
  checker.goalDistance = [this](const double* x, bool& satisfied) { return goalDistance(x, satisfied); };
  checker.validState = [this](const double* x) { return positionInBounds(x) && isValidState(x); };
  checker.lineOfSight = [this](const double* from, double x, double y) { return omniLineOfSight(from, x, y); };
  ShotLimits limits;
  limits.n = n_;
  limits.rho = effRho_;
  limits.tau = effTau_;
  limits.stepSize = stepSize_;
  limits.uLow = uLow_;
  limits.uHigh = uHigh_;
  limits.shotDistance = shotDistance_;
  limits.lineShotDistance = lineShotDistance_;
  limits.arcShots = arcShots_;
  limits.omniPiece = wholeSteps(0.25 * effTau_);
  if (omni_ != nullptr)
    analytic_.resetOmni(std::move(checker), std::move(limits), *omni_, *omniHeuristic_, omniTargets_);
  else
    analytic_.reset(std::move(checker), std::move(limits), goal_, targets_);
}

void KinodynamicAStar::tryShot(std::uint32_t node) {
  // Omni: a node whose lower bound (g + h, h unweighted) already reaches the best shot's cost cannot improve it.
  if (omni_ != nullptr && bestShotEnd_ != kNone && nodes_[node].g + nodes_[node].h >= nodes_[bestShotEnd_].g) return;
  double from[2 * kMaxDim];
  std::copy(stateOf(node), stateOf(node) + 2 * n_, from);  // values_ grows below
  // Anytime rounds (an incumbent solution): a shot whose end does not undercut the incumbent and
  // the best shot cannot become a solution, so its plan is dropped by its cost before any check.
  double budget = std::numeric_limits<double>::infinity();
  if (omni_ != nullptr && solution_ != kNone) {
    const double best = bestShotEnd_ != kNone ? std::min(nodes_[solution_].g, nodes_[bestShotEnd_].g) : nodes_[solution_].g;
    budget = best - nodes_[node].g;
  }
  const ShotResult shots = analytic_.shoot(from, budget);
  stats_.shotsTried += shots.tried;
  stats_.shotsOverBudget += shots.overBudget;
  for (const ShotSegment& shot : shots.segments) addShot(node, shot);
  if (omni_ != nullptr && !shots.goalInSight && jumpDistance_ > 0.0) omniTryJump(node);
}

void KinodynamicAStar::addShot(std::uint32_t node, const ShotSegment& shot) {
  ++stats_.shotsValid;
  std::uint32_t parent = node;
  double gAcc = nodes_[node].g;
  const std::size_t count = shot.pieces.size() / (stride_ + 1);
  for (std::size_t k = 0; k < count; ++k) {
    const double* rec = &shot.pieces[k * (stride_ + 1)];
    gAcc += rec[stride_];
    parent = addNode(rec, rec + 2 * n_, shot.durations[k], parent, gAcc,
                     k + 1 == count ? NodeKind::ShotEnd : NodeKind::ShotPiece);
  }
  nodes_[parent].h = 0.0;
  pushOpen(parent);
  if (closest_ == kNone || shot.goalDistance < closestDistance_) {
    closest_ = parent;
    closestDistance_ = shot.goalDistance;
  }
  if (bestShotEnd_ == kNone || gAcc < nodes_[bestShotEnd_].g) bestShotEnd_ = parent;
  // Anytime rounds: a shot that undercuts the incumbent is the new solution at once (ARA* lowers
  // g(goal) when the goal is generated; waiting for its turn in the open list only delays it). A
  // corridor round reports only the shots inside its corridor.
  if (solution_ != kNone && gAcc < nodes_[solution_].g && (!corridorActive_ || inCorridor(parent))) {
    reportImprovement(parent, " (a shot)");
  }
}

ob::PlannerStatus KinodynamicAStar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (scratch_ == nullptr) setup();
  prepareProblem();
  nodes_.clear();
  values_.clear();
  open_.clear();
  cells_.reset(keySpace_);
  nodes_.reserve(4096);
  values_.reserve(4096 * stride_);
  open_.reserve(4096);
  closest_ = bestShotEnd_ = solution_ = kNone;
  closestDistance_ = std::numeric_limits<double>::infinity();
  stats_ = SearchStatistics{};
  publishedExpansions_.store(0, std::memory_order_relaxed);
  publishedGenerated_.store(0, std::memory_order_relaxed);
  publishedBestCost_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
  termination_ = SearchTermination::NotRun;
  // The anytime search's first iteration may run at its own, larger lambda (a first solution sooner).
  weight_ = anytime_ && anytimeInitialLambda_ > 0.0 ? anytimeInitialLambda_ : effLambda_;
  stats_.finalLambda = weight_;
  incons_.clear();
  parked_.clear();
  corridorActive_ = false;
  solutions_.clear();
  rounds_.clear();
  solveStart_ = std::chrono::steady_clock::now();
  ptcSkip_ = 0;

  const bool goalValid = keepValidTargets();
  prepareShots();

  buildHeuristic(obstacleHeuristicResolution_);

  // Starts: read directly (PlannerInputStates would also drop a start whose velocity is slightly
  // above the limits, which the velocity rules handle); a start must be valid and inside the
  // position bounds.
  for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i) {
    const double* x = valuesOf(pdef_->getStartState(i));
    if (!positionInBounds(x) || !isValidState(x)) {
      OMPL_WARN("%s: start state %u is invalid (collision or outside the position bounds)", getName().c_str(), i);
      continue;
    }
    std::uint64_t key = 0;
    cellKey(x, key);
    if (cells_.find(key) != kNone) continue;  // two starts in one cell: keep the first
    const std::uint32_t root = addNode(x, nullptr, 0.0, kNone, 0.0, NodeKind::Root);
    nodes_[root].cell = key;
    nodes_[root].h = heuristic(x);
    cells_.set(key, root);
    pushOpen(root);
    noteGenerated(root);
  }
  if (nodes_.empty()) {
    termination_ = SearchTermination::InvalidStart;
    OMPL_ERROR("%s: no valid start state", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (!goalValid) {
    termination_ = SearchTermination::InvalidGoal;
    OMPL_ERROR("%s: the goal state is invalid (collision or outside the position bounds)", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }

  std::uint32_t solution = kNone;
  termination_ = SearchTermination::OpenListExhausted;
  std::uint32_t node = kNone;
  while (true) {
    if (stopRequested(ptc)) {
      termination_ = SearchTermination::TerminationCondition;
      break;
    }
    if (stats_.expansions >= maxExpansions_) {
      termination_ = SearchTermination::ExpansionLimit;
      break;
    }
    if (!popOpen(node)) break;
    if (visit(node)) {
      solution = node;
      termination_ = SearchTermination::Solved;
      break;
    }
  }
  // The omni model's cells without velocity can close a passage to every arrival but the first
  // (too fast to turn there): a search that runs dry is repeated once with velocity cells.
  if (omniRetryWithVelocityCells(solution)) {
    const ob::PlannerStatus status = solve(ptc);
    omniVelocityCells_ = false;
    return status;
  }
  // A valid shot found before the budget ran out is an exact solution.
  if (solution == kNone && bestShotEnd_ != kNone) {
    solution = bestShotEnd_;
    OMPL_INFORM("%s: %s; returning the best shot found", getName().c_str(), toString(termination_));
  }

  solution_ = solution;
  if (anytime_) {
    AnytimeRound first;
    first.lambda = weight_;
    first.expansions = stats_.expansions;
    first.startCost = std::numeric_limits<double>::infinity();
    first.endCost = solution != kNone ? nodes_[solution].g : first.startCost;
    first.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart_).count();
    first.finished = solution != kNone;
    rounds_.push_back(first);
  }
  if (solution != kNone) {
    reportSolution(solution);
    OMPL_INFORM("%s: solved after %zu expansions (%zu nodes), cost %g", getName().c_str(), stats_.expansions,
                stats_.generated, stats_.solutionCost);
    if (anytime_) improveSolution(ptc);
    return {true, false};
  }
  stats_.bestGoalDistance = closestDistance_;
  stats_.solutionCost = nodes_[closest_].g;
  buildSolution(closest_, true, closestDistance_);
  OMPL_INFORM("%s: %s after %zu expansions; approximate solution %g from the goal", getName().c_str(),
              toString(termination_), stats_.expansions, closestDistance_);
  return {true, true};
}

bool KinodynamicAStar::stopRequested(const ob::PlannerTerminationCondition& ptc) {
  // A condition on CPU time is a system call per evaluation (a quarter of the search's time when
  // asked at every expansion): asked at every kPtcPeriod-th expansion only, the first one included.
  if (ptcSkip_ > 0) {
    --ptcSkip_;
    return false;
  }
  ptcSkip_ = kPtcPeriod - 1;
  return ptc();
}

bool KinodynamicAStar::visit(std::uint32_t node) {
  Node& nd = nodes_[node];
  nd.closed = true;
  nd.expanded = true;
  if (nd.reopened) ++stats_.reexpansions;
  ++stats_.expansions;
  publishedExpansions_.store(stats_.expansions, std::memory_order_relaxed);
  if (expansionCallback_) expansionCallback_(stateOf(node), nd.g, nd.g + weight_ * nd.h);
  bool satisfied = nd.kind == NodeKind::ShotEnd;
  if (!satisfied) goalDistance(stateOf(node), satisfied);
  if (satisfied) return true;
  if ((shotDistance_ > 0.0 || (omni_ != nullptr && lineShotDistance_ > 0.0)) && (!targets_.empty() || goal_.isRegion()))
    tryShot(node);
  expand(node);
  return false;
}

void KinodynamicAStar::buildSolution(std::uint32_t node, bool approximate, double distance) {
  std::vector<std::uint32_t> chain;
  for (std::uint32_t i = node; i != kNone; i = nodes_[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  auto path = std::make_shared<oc::PathControl>(si_);
  writeState(stateOf(chain.front()), scratch_);
  path->append(scratch_);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    writeState(stateOf(chain[k]), scratch_);
    std::copy(controlOf(chain[k]), controlOf(chain[k]) + n_, valuesOf(scratchControl_));
    path->append(scratch_, scratchControl_, nodes_[chain[k]].duration);
  }
  ob::PlannerSolution psol(path);
  psol.setPlannerName(getName());
  if (approximate) psol.setApproximate(distance);
  if (objective_ != nullptr) {
    const ob::Cost c(nodes_[node].g);
    psol.setOptimized(pdef_->getOptimizationObjective(), c, pdef_->getOptimizationObjective()->isSatisfied(c));
  }
  pdef_->addSolutionPath(psol);
}

void KinodynamicAStar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  while (exportedStates_.size() < nodes_.size()) {
    exportedStates_.push_back(si_->allocState());
    exportedControls_.push_back(siC_->allocControl());
  }
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    writeState(stateOf(i), exportedStates_[i]);
    std::copy(controlOf(i), controlOf(i) + n_, valuesOf(exportedControls_[i]));
  }
  for (std::uint32_t i = 0; i < nodes_.size(); ++i) {
    const Node& nd = nodes_[i];
    if (nd.kind == NodeKind::Root) {
      data.addStartVertex(ob::PlannerDataVertex(exportedStates_[i]));
      continue;
    }
    data.addEdge(ob::PlannerDataVertex(exportedStates_[nd.parent]), ob::PlannerDataVertex(exportedStates_[i]),
                 oc::PlannerDataEdgeControl(exportedControls_[i], nd.duration));
    if (nd.kind == NodeKind::ShotEnd || i == solution_) data.markGoalState(exportedStates_[i]);
  }
  data.properties["expansions INTEGER"] = std::to_string(stats_.expansions);
  data.properties["generated nodes INTEGER"] = std::to_string(stats_.generated);
  data.properties["decrease keys INTEGER"] = std::to_string(stats_.decreaseKeys);
  data.properties["shots tried INTEGER"] = std::to_string(stats_.shotsTried);
  data.properties["validity checks INTEGER"] = std::to_string(stats_.validityChecks);
  data.properties["termination ENUM"] = toString(termination_);
}

}  // namespace kinonav
