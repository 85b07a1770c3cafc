#include "kinonav/pipeline/TebRefinePlanner.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/QueryCheck.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kinonav {

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace {

constexpr const char* kInnerPrefix = "inner";

bool isSE2(const ob::SpaceInformation& si) {
  return dynamic_cast<const ob::SE2StateSpace*>(si.getStateSpace().get()) != nullptr;
}

bool isPlane(const ob::SpaceInformation& si) {
  const auto* rv = dynamic_cast<const ob::RealVectorStateSpace*>(si.getStateSpace().get());
  return rv != nullptr && rv->getDimension() == 2;
}

/// The double integrator's closed form over \p dt with constant acceleration \p u (per axis).
void integrate(const double* x, const double* u, double dt, double* out) {
  for (int i = 0; i < 2; ++i) {
    out[i] = x[i] + x[2 + i] * dt + 0.5 * u[i] * dt * dt;
    out[2 + i] = x[2 + i] + u[i] * dt;
  }
}

}  // namespace

TebRefineVariant tebRefineVariant(PlannerKind kind) {
  TebRefineVariant v;
  v.kind = kind;
  if (kind == PlannerKind::Control) {
    v.name = "teb_refine";
    v.default_inner = "kinodynamic_astar";
    v.description = "kinonav: plan with the control planner 'inner' (default kinodynamic_astar), then refine with the "
                    "TEB post-optimizer (paper section IV); the refined path only if it passes the problem's checks";
  } else {
    v.name = "geometric_teb_refine";
    v.default_inner = "grid_astar";
    v.description = "kinonav: plan with the geometric planner 'inner' (default grid_astar) on SE(2) or R^2, then refine "
                    "with the TEB post-optimizer; the refined path only if it passes the problem's checks";
  }
  return v;
}

TebRefinePlanner::TebRefinePlanner(const ob::SpaceInformationPtr& si, const std::string& defaultInner,
                                   const std::string& registryName)
    : ob::Planner(si, registryName) {
  control_ = dynamic_cast<const oc::SpaceInformation*>(si.get()) != nullptr;
  specs_.approximateSolutions = true;  // passed through from the inner planner, never refined
  params().declareParam<std::string>(
      "inner", [this](const std::string& name) { setInner(name); }, [this] { return innerName_; });
  params().declareParam<std::string>(
      "robot", [this](const std::string& path) { setRobotFile(path); }, [this] { return robotFile_; });
  params().declareParam<double>(
      "limit_tolerance", [this](double v) { setLimitTolerance(v); }, [this] { return limitTolerance_; });
  params()["limit_tolerance"].setRangeSuggestion("0.:1e-6:0.1");
  params().declareParam<double>(
      "segment_duration", [this](double v) { setSegmentDuration(v); }, [this] { return segmentDuration_; });
  params()["segment_duration"].setRangeSuggestion("0.01:0.01:1.");
  params().declareParam<double>(
      "tracking_tolerance", [this](double v) { setTrackingTolerance(v); }, [this] { return trackingTolerance_; });
  params()["tracking_tolerance"].setRangeSuggestion("0.:0.01:1.");
  // TEB parameters are write-only (TebConfig has no reader by name); their values are checked as set.
  for (const std::string& name : TebConfig::parameterNames())
    if (!params().hasParam(name))
      params().declareParam<std::string>(name, [this, name](const std::string& value) {
        config_.set(name, value, "planner '" + getName() + "'");
        config_.validate("planner '" + getName() + "'");
      });
  setInner(defaultInner);
}

TebRefinePlanner::~TebRefinePlanner() = default;

std::string TebRefinePlanner::requirement(const ob::SpaceInformationPtr& si) {
  if (!si) return "no SpaceInformation";
  if (const auto* csi = dynamic_cast<const oc::SpaceInformation*>(si.get())) {
    try {
      if (doubleIntegratorDimension(*csi) != 2) return "needs the planar double integrator (x, y, vx, vy)";
    } catch (const std::exception& e) {
      return std::string("needs the planar double integrator (x, y, vx, vy): ") + e.what();
    }
    return "";
  }
  if (isSE2(*si) || isPlane(*si)) return "";
  return "needs an SE(2) or R^2 state space; got '" + si->getStateSpace()->getName() + "'";
}

void TebRefinePlanner::setInner(const std::string& name) {
  if (inner_ && name == innerName_) return;  // keep the planner (and what configured it)
  const std::string source = "planner '" + getName() + "'";
  ob::PlannerPtr planner;
  try {
    planner = PlannerRegistry::instance().allocate(name, si_);
  } catch (const InputError& e) {
    throw InputError(source, "inner", e.what());
  }
  if (dynamic_cast<const TebRefinePlanner*>(planner.get()) != nullptr)
    throw InputError(source, "inner", "'" + name + "' refines already; choose the planner to refine");
  std::vector<std::string> stale;
  for (const auto& kv : params().getParams())
    if (kv.first.rfind(std::string(kInnerPrefix) + ".", 0) == 0) stale.push_back(kv.first);
  for (const auto& key : stale) params().remove(key);
  inner_ = planner;
  innerName_ = name;
  params().include(inner_->params(), kInnerPrefix);
  if (pdef_) inner_->setProblemDefinition(pdef_);
  setup_ = false;
}

void TebRefinePlanner::setRobot(const RobotModel& robot) { robot_ = robot; }

void TebRefinePlanner::setRobotFile(const std::string& path) {
  robot_ = RobotModel::fromYaml(path);
  robotFile_ = path;
}

void TebRefinePlanner::setCostmap(std::shared_ptr<const Costmap> costmap) { costmap_ = std::move(costmap); }

void TebRefinePlanner::setLimitTolerance(double tolerance) {
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
    throw InputError("planner '" + getName() + "'", "limit_tolerance", "must be >= 0, got " + numberText(tolerance));
  limitTolerance_ = tolerance;
}

void TebRefinePlanner::setSegmentDuration(double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw InputError("planner '" + getName() + "'", "segment_duration", "must be > 0, got " + numberText(seconds));
  segmentDuration_ = seconds;
}

void TebRefinePlanner::setTrackingTolerance(double metres) {
  if (!(metres >= 0.0) || !std::isfinite(metres))
    throw InputError("planner '" + getName() + "'", "tracking_tolerance", "must be >= 0, got " + numberText(metres));
  trackingTolerance_ = metres;
}

void TebRefinePlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  if (inner_) inner_->setProblemDefinition(pdef);
}

void TebRefinePlanner::clear() {
  ob::Planner::clear();
  if (inner_) inner_->clear();
  outcome_ = TebRefineOutcome();
}

void TebRefinePlanner::setup() {
  ob::Planner::setup();
  const std::string why = requirement(si_);
  if (!why.empty()) throw InputError("planner '" + getName() + "'", "", why);
  config_.validate("planner '" + getName() + "'");
  resolveRobot();  // a missing robot is a configuration error, not a reason to skip refinement
  if (pdef_) inner_->setProblemDefinition(pdef_);
  if (!inner_->isSetup()) inner_->setup();
}

RobotModel TebRefinePlanner::resolveRobot() const {
  if (robot_) return *robot_;
  if (const ProblemContext* context = problemContextOf(*si_); context != nullptr && context->robot)
    return *context->robot;
  if (control_) {
    // A point robot with the SI's own limits: the speed bound of the velocity axes and the
    // acceleration bound of the controls, split over two body axes so that any heading keeps each
    // world axis within its bound (|a_axis| <= |a| <= sqrt 2 * bound / sqrt 2).
    const auto* space = si_->getStateSpace()->as<ob::RealVectorStateSpace>();
    const ob::RealVectorBounds& b = space->getBounds();
    double speed = std::numeric_limits<double>::infinity();
    for (int i = 2; i < 4; ++i) speed = std::min({speed, std::fabs(b.low[i]), std::fabs(b.high[i])});
    if (const auto* checker = dynamic_cast<const DoubleIntegratorValidityChecker*>(si_->getStateValidityChecker().get()))
      if (checker->options().max_speed > 0.0) speed = std::min(speed, checker->options().max_speed);
    const auto* controls =
        static_cast<const oc::SpaceInformation*>(si_.get())->getControlSpace()->as<oc::RealVectorControlSpace>();
    const ob::RealVectorBounds& cb = controls->getBounds();
    double acc = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2; ++i) acc = std::min({acc, std::fabs(cb.low[i]), std::fabs(cb.high[i])});
    RobotModel r;
    r.name = "point robot of the SpaceInformation";
    r.max_vel_x = r.max_vel_x_backwards = r.max_vel_y = r.max_vel_trans = speed;
    r.acc_lim_x = r.acc_lim_y = acc / std::sqrt(2.0);
    r.max_vel_theta = r.acc_lim_theta = M_PI;
    return r;
  }
  throw InputError("planner '" + getName() + "'", "robot",
                   "needs the robot's limits on a geometric problem: set parameter 'robot' to a robot YAML file or "
                   "call setRobot()");
}

ob::PlannerStatus TebRefinePlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  outcome_ = TebRefineOutcome();
  inner_->setProblemDefinition(pdef_);
  const ob::PlannerStatus status = inner_->solve(ptc);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    outcome_.reason = "the inner planner '" + innerName_ + "' found no exact solution (" + status.asString() + ")";
    return status;
  }
  const ob::PathPtr innerPath = pdef_->getSolutionPath();
  ob::PathPtr refined;
  try {
    refined = refine(innerPath);
  } catch (const std::exception& e) {
    outcome_.reason = std::string("refinement failed: ") + e.what();
  }
  if (refined) {
    outcome_.refined = true;
    pdef_->clearSolutionPaths();
    pdef_->addSolutionPath(refined, false, 0.0, getName());
    OMPL_INFORM("%s: refined the path of %s (%.2f s)", getName().c_str(), innerName_.c_str(), outcome_.report.duration);
  } else {
    OMPL_WARN("%s: kept the path of %s unrefined: %s", getName().c_str(), innerName_.c_str(), outcome_.reason.c_str());
  }
  return status;
}

ob::PathPtr TebRefinePlanner::refine(const ob::PathPtr& innerPath) {
  const RobotModel robot = resolveRobot();
  TebOptimizer optimizer(robot, config_);
  if (costmap_)
    optimizer.setCostmap(*costmap_);
  else if (const ProblemContext* context = problemContextOf(*si_); context != nullptr && context->costmap)
    optimizer.setCostmap(*context->costmap);

  const ob::State* start = pdef_->getStartState(0);
  TebTask task;
  if (control_) {
    const auto& path = static_cast<const oc::PathControl&>(*innerPath);
    const double* x0 = path.getState(0)->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* x1 = path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
    task.start_velocity = PlanarVelocity{x0[2], x0[3], 0.0};
    task.goal_velocity = PlanarVelocity{x1[2], x1[3], 0.0};
    optimizer.optimize(path, task);
  } else {
    const auto& path = static_cast<const og::PathGeometric&>(*innerPath);
    task.start_velocity = PlanarVelocity{};
    task.goal_velocity = PlanarVelocity{};
    if (isSE2(*si_)) {
      task.start_yaw = start->as<ob::SE2StateSpace::StateType>()->getYaw();
      task.goal_yaw_from_input = true;
    }
    optimizer.optimize(path, task);
  }
  outcome_.attempted = true;
  outcome_.report = optimizer.report();
  const BandProfile profile = optimizer.profile();
  outcome_.trajectory = optimizer.resampled(0.05);

  // The robot's limits, as the optimizer measured them on its band.
  for (const LimitCheck& l : outcome_.report.limits)
    if (l.relativeExcess() > limitTolerance_) {
      outcome_.reason = "the refined trajectory exceeds " + l.name + ": peak " + numberText(l.peak) + " > limit " +
                        numberText(l.limit);
      return nullptr;
    }
  if (outcome_.report.clearance.checked && !outcome_.report.clearance.collisionFree()) {
    outcome_.reason = "the refined footprint overlaps obstacles at " +
                      std::to_string(outcome_.report.clearance.colliding_samples) + " samples";
    return nullptr;
  }

  const ob::StateSpacePtr& space = si_->getStateSpace();
  const double longestSegment = si_->getStateValidityCheckingResolution() * space->getMaximumExtent();
  const auto fail = [this](const std::string& why) -> ob::PathPtr {
    outcome_.reason = "the refined path fails the problem's checks: " + why;
    return nullptr;
  };
  const auto valid = [this](const ob::State* s) { return si_->satisfiesBounds(s) && si_->isValid(s); };

  if (control_) {
    // The double integrator tracks the refined trajectory: one constant acceleration per step of
    // about segment_duration, the least-squares choice for reaching the trajectory's position and
    // velocity at the step's end (|p1 - p_ref|^2 + d^2 |v1 - v_ref|^2 with p1 = p + v d + u d^2/2,
    // v1 = v + u d):  u = -(e_p + 2 d e_v) / (2.5 d^2),  e_p = p + v d - p_ref, e_v = v - v_ref,
    // which is the trajectory's own acceleration where it is a double integrator's, clamped to the
    // control bounds. The path is what the SI's propagator makes of these controls (exact closed
    // form), so it is consistent by construction; it must stay within tracking_tolerance of the
    // refined trajectory.
    const auto csi = std::static_pointer_cast<oc::SpaceInformation>(si_);
    const auto* cspace = csi->getControlSpace()->as<oc::RealVectorControlSpace>();
    const ob::RealVectorBounds& cb = cspace->getBounds();
    auto path = std::make_shared<oc::PathControl>(csi);
    // Each control lasts a whole number of the SI's propagation steps, so that OMPL's own
    // PathControl::check() (which propagates whole steps) reproduces the path; the last controls
    // may run past the trajectory's end, tracking its final state.
    const double t0 = profile.startTime(), t1 = profile.endTime(), duration = t1 - t0;
    const double stepSize = csi->getPropagationStepSize();
    const double d = std::max(1.0, std::round(segmentDuration_ / stepSize)) * stepSize;
    const int steps = std::max(1, static_cast<int>(std::ceil(duration / d - 1e-9)));
    ob::State* state = si_->allocState();
    ob::State* next = si_->allocState();
    ob::State* probe = si_->allocState();
    oc::Control* control = csi->allocControl();
    si_->copyState(state, start);
    path->append(state);
    double* x = state->as<ob::RealVectorStateSpace::StateType>()->values;
    double* y = next->as<ob::RealVectorStateSpace::StateType>()->values;
    double* p = probe->as<ob::RealVectorStateSpace::StateType>()->values;
    double* u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
    std::string problem;
    double worstDeviation = 0.0;
    for (int k = 0; k < steps && problem.empty(); ++k) {
      const TrajectorySample target = profile.at(std::min(t0 + (k + 1) * d, t1));
      const double pRef[2] = {target.x, target.y}, vRef[2] = {target.vx, target.vy};
      for (int i = 0; i < 2; ++i) {
        const double ep = x[i] + x[2 + i] * d - pRef[i], ev = x[2 + i] - vRef[i];
        u[i] = -(ep + 2.0 * d * ev) / (2.5 * d * d);
      }
      // Catching up never makes the double integrator faster than the trajectory is over the step
      // (its speed is within the robot's limits, the SI's speed bound included).
      const TrajectorySample here = profile.at(std::min(t0 + k * d, t1));
      const double speedCap = std::max(std::hypot(vRef[0], vRef[1]), std::hypot(here.vx, here.vy));
      const double vx1 = x[2] + u[0] * d, vy1 = x[3] + u[1] * d, speed1 = std::hypot(vx1, vy1);
      if (speed1 > speedCap) {
        const double scale = speedCap / speed1;
        u[0] = (vx1 * scale - x[2]) / d;
        u[1] = (vy1 * scale - x[3]) / d;
      }
      for (int i = 0; i < 2; ++i) u[i] = std::clamp(u[i], cb.low[i], cb.high[i]);
      // Dense check along the step: points at most one longest valid segment apart.
      const double speed = std::max(std::hypot(x[2], x[3]), std::hypot(x[2] + u[0] * d, x[3] + u[1] * d));
      const double move = speed * d + std::hypot(u[0], u[1]) * d * (1.0 + 0.5 * d);
      const int checks = std::max(1, static_cast<int>(std::ceil(move / longestSegment)));
      for (int c = 1; c <= checks && problem.empty(); ++c) {
        integrate(x, u, d * c / checks, p);
        if (!valid(probe))
          problem = "state (" + numberText(p[0]) + ", " + numberText(p[1]) + ", " + numberText(p[2]) + ", " +
                    numberText(p[3]) + ") at t = " + numberText((k + double(c) / checks) * d) + " s is invalid";
      }
      integrate(x, u, d, y);
      worstDeviation = std::max(worstDeviation, std::hypot(y[0] - pRef[0], y[1] - pRef[1]));
      path->append(next, control, d);
      si_->copyState(state, next);
    }
    outcome_.tracking_deviation = worstDeviation;
    const bool reachesGoal = problem.empty() && pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1));
    si_->freeState(state);
    si_->freeState(next);
    si_->freeState(probe);
    csi->freeControl(control);
    if (!problem.empty()) return fail(problem);
    if (worstDeviation > trackingTolerance_)
      return fail("the double integrator within its control bounds follows the refined trajectory only within " +
                  numberText(worstDeviation) + " m (tracking_tolerance " + numberText(trackingTolerance_) + " m)");
    if (!reachesGoal) return fail("its end does not satisfy the goal");
    return path;
  }

  // Geometric: the band's poses as states; motions between them checked by the SI.
  auto path = std::make_shared<og::PathGeometric>(si_);
  const Trajectory poses = profile.atPoses();
  const bool se2 = isSE2(*si_);
  ob::State* state = si_->allocState();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const TrajectorySample& s = poses.samples()[k];
    if (k == 0) {
      si_->copyState(state, start);
    } else if (se2) {
      auto* st = state->as<ob::SE2StateSpace::StateType>();
      st->setXY(s.x, s.y);
      st->setYaw(s.yaw);
    } else {
      double* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = s.x;
      v[1] = s.y;
    }
    path->append(state);
  }
  si_->freeState(state);
  for (std::size_t k = 0; k < path->getStateCount(); ++k)
    if (!valid(path->getState(k))) return fail("pose " + std::to_string(k) + " is invalid");
  for (std::size_t k = 1; k < path->getStateCount(); ++k)
    if (!si_->checkMotion(path->getState(k - 1), path->getState(k)))
      return fail("the motion between poses " + std::to_string(k - 1) + " and " + std::to_string(k) + " is invalid");
  if (!pdef_->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)))
    return fail("its end does not satisfy the goal");
  return path;
}

void TebRefinePlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  if (inner_) inner_->getPlannerData(data);
  data.properties["teb_refined BOOLEAN"] = outcome_.refined ? "1" : "0";
  data.properties["teb_attempted BOOLEAN"] = outcome_.attempted ? "1" : "0";
}

}  // namespace kinonav
