#include "kinonav/navigation/RegistryGlobalPlanner.h"

#include "kinonav/collision/ProblemContext.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/common/YamlFields.h"
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryConversion.h"
#include "kinonav/robot/GrownFootprint.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

/// Keys the adapter reads itself (never handed to the planner).
double takeNumber(std::map<std::string, std::string>& params, const std::string& key, double fallback, bool positive,
                  const std::string& source, const std::string& planner) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  double v = 0.0;
  if (!parseFiniteDouble(it->second, v) || (positive ? !(v > 0.0) : v < 0.0))
    throw InputError(source, "params." + key,
                     "planner '" + planner + "': expected a number " + (positive ? "> 0" : ">= 0") + ", got '" +
                         it->second + "'");
  params.erase(it);
  return v;
}

/// A small empty costmap for checking parameters before the run.
std::shared_ptr<const Costmap> emptyCostmap(const RobotModel& robot) {
  return std::make_shared<const Costmap>(OccupancyGrid(40, 40, 0.1), robot);
}

/// The front end's hard constraint for SE(2) states (paper sec. III-C, as the double integrator's
/// checker): inside the bounds and the centre's cell cost below the threshold, so that a geometric
/// front end is held to exactly the constraint Kinodynamic A* is held to.
class CentreCostValidityChecker : public ob::StateValidityChecker, public ProblemContextCarrier {
public:
  CentreCostValidityChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const Costmap> costmap,
                            std::uint8_t threshold, const RobotModel& robot, const StartEscape& escape)
      : ob::StateValidityChecker(si), ProblemContextCarrier({costmap, threshold, true, robot}),
        costmap_(std::move(costmap)), threshold_(threshold), escape_(escape) {}
  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return si_->satisfiesBounds(state) &&
           costmap_->cost(s->getX(), s->getY()) < escape_.thresholdAt(s->getX(), s->getY(), threshold_);
  }
  double clearance(const ob::State* state) const override {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return costmap_->distance(s->getX(), s->getY());
  }

private:
  std::shared_ptr<const Costmap> costmap_;
  std::uint8_t threshold_;
  StartEscape escape_;
};

ob::SpaceInformationPtr se2Space(const std::shared_ptr<const Costmap>& costmap, std::uint8_t threshold,
                                 const RobotModel& robot, const StartEscape& escape = {}) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  const OccupancyGrid& g = costmap->grid();
  bounds.setLow(0, g.originX());
  bounds.setHigh(0, g.originX() + g.widthMeters());
  bounds.setLow(1, g.originY());
  bounds.setHigh(1, g.originY() + g.heightMeters());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CentreCostValidityChecker>(si, costmap, threshold, robot, escape));
  // Motions are checked every half cell.
  si->setStateValidityCheckingResolution(0.5 * costmap->resolution() / space->getMaximumExtent());
  si->setup();
  return si;
}

/// Where a start inside the strict constraint may go at the inscribed one: the disc in which braking
/// at the robot's limits can end (body-frame forward and lateral stopping distances added, an upper
/// bound of the distance travelled), widened by what the start speed carries the robot over
/// kEscapeDrift (a search brakes in coarse steps: Kinodynamic A*'s primitives last tau = 0.5 s and
/// may not walk backwards faster than max_vel_x_backwards) and by a cell diagonal.
constexpr double kEscapeDrift = 1.0;  // [s]

StartEscape startEscape(const TrajectorySample& start, const Costmap& costmap, const RobotModel& robot) {
  const Eigen::Vector2d vb = PlaneRotation(start.yaw).toBody(start.vx, start.vy);
  const double ax = robot.acc_lim_x > 0.0 ? robot.acc_lim_x : 1.0;
  const double ay = robot.acc_lim_y > 0.0 ? robot.acc_lim_y : ax;
  StartEscape escape;
  escape.x = start.x;
  escape.y = start.y;
  escape.radius = vb.x() * vb.x() / (2.0 * ax) + vb.y() * vb.y() / (2.0 * ay) + vb.norm() * kEscapeDrift +
                  std::sqrt(2.0) * costmap.resolution();
  escape.cost_threshold = costs::kInscribed;
  return escape;
}

}  // namespace

RegistryGlobalPlanner::RegistryGlobalPlanner(RobotModel robot, GlobalPlannerSettings settings, const std::string& source)
    : robot_(std::move(robot)), settings_(std::move(settings)) {
  registerPipelinePlanners();  // planner.name may be teb_refine
  PlannerRegistry& registry = PlannerRegistry::instance();
  if (!registry.has(settings_.name)) {
    std::string known;
    for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
    throw InputError(source, "planner.name", "unknown planner '" + settings_.name + "' (known: " + known + ")");
  }
  control_ = registry.entry(settings_.name).kind == PlannerKind::Control;
  std::map<std::string, std::string> params = settings_.params;
  goalTolerance_ = takeNumber(params, "goal_position_tolerance", goalTolerance_, true, source, settings_.name);
  goalVelocityTolerance_ = takeNumber(params, "goal_velocity_tolerance", goalVelocityTolerance_, true, source, settings_.name);
  samplePeriod_ = takeNumber(params, "sample_period", samplePeriod_, true, source, settings_.name);
  // The planning model selects the control problem: "model: omni" plans within the robot's
  // body-frame limits, the default of Kinodynamic A* (it wins the closed loop: see
  // benchmarks/results/closed_loop_breakdown.md); "model: isotropic" is the paper's baseline and
  // the default of the other control planners.
  const PlanningModel fallback = settings_.name == "kinodynamic_astar" ? PlanningModel::Omni : PlanningModel::Isotropic;
  if (control_) model_ = takePlanningModel(params, fallback, source + ": planner.params");
  // A geometric planner's path is timed under `model`, the name Kinodynamic A* plans under; by
  // default under the robot-frame limits, as the loop's default front end plans (a fair baseline:
  // issue 13 item 3), "model: isotropic" for the paper's comparison.
  if (!control_ && params.count("model")) {
    timingModel_ = parseTimingModel(params.at("model"), source, "planner.params.model");
    params.erase("model");
  }
  constraint_ = hardConstraintFromString(settings_.hard_constraint, source, "planner.hard_constraint");
  // The oriented footprint needs a yaw: omni control planners only (the others keep "circumscribed").
  if (constraint_ == HardConstraint::Footprint && control_ && model_ == PlanningModel::Omni) {
    footprint_ = true;
    planFootprint_ = grownFootprint(robot_, settings_.hard_margin);
    blockedFootprint_ = grownFootprint(robot_, 0.5 * settings_.hard_margin);
  }
  // rho / rho_c shape the control problem's objective; keep them for the planner only if it declares them.
  std::map<std::string, std::string> probe = params;
  rho_ = takeNumber(probe, "rho", rho_, true, source, settings_.name);
  rhoC_ = takeNumber(probe, "rho_c", rhoC_, false, source, settings_.name);
  try {
    ob::PlannerPtr planner;
    if (control_) {
      ControlSetupParams csp;
      csp.model = model_;
      csp.rho = rho_;
      csp.rho_c = rhoC_;
      const ControlSetup setup = makeControlSetup(emptyCostmap(robot_), robot_, csp);
      planner = registry.allocate(settings_.name, setup.simple->getSpaceInformation());
    } else {
      planner = registry.allocate(settings_.name, se2Space(emptyCostmap(robot_), costs::kInscribed, robot_));
    }
    for (const char* key : {"rho", "rho_c"})
      if (params.count(key) && !planner->params().hasParam(key)) params.erase(key);
    plannerParams_ = params;
    // Let the registry reject unknown keys and bad values now, naming the planner.
    if (control_) {
      ControlSetupParams csp;
      csp.model = model_;
      csp.rho = rho_;
      csp.rho_c = rhoC_;
      const ControlSetup setup = makeControlSetup(emptyCostmap(robot_), robot_, csp);
      registry.allocate(settings_.name, setup.simple->getSpaceInformation(), plannerParams_);
    } else {
      registry.allocate(settings_.name, se2Space(emptyCostmap(robot_), costs::kInscribed, robot_), plannerParams_);
    }
  } catch (const InputError& e) {
    throw InputError(source, "planner", e.what());
  }
}

std::uint8_t RegistryGlobalPlanner::hardCostThreshold(const Costmap& costmap) const {
  // "footprint": the centre below inscribed, the footprint at the planned yaw checked on top.
  if (holdsFootprint()) return costs::kInscribed;
  const HardConstraint centre =
      constraint_ == HardConstraint::Inscribed ? HardConstraint::Inscribed : HardConstraint::Circumscribed;
  return centreCostThreshold(centre, costmap, robot_, settings_.hard_margin);
}

GlobalPlanResult RegistryGlobalPlanner::plan(const GlobalPlanRequest& request) {
  if (!request.costmap) throw std::invalid_argument("RegistryGlobalPlanner: no costmap");
  // A robot standing where the strict constraint forbids (an obstacle came close, or it was
  // pushed there) plans with the constraint relaxed just enough for its own cell ("never closer
  // than now"), at most to the inscribed one, so that it can leave; and near the start, where its
  // braking can end, to the inscribed one (StartEscape: it may still be drifting, and no search
  // stops it to the centimetre).
  const std::uint8_t strict = hardCostThreshold(*request.costmap);
  const std::uint8_t here = request.costmap->cost(request.start.x, request.start.y);
  // With the footprint constraint, a start whose footprint is not clear by the margin leaves through
  // the escape disc, held there to the centre constraint and its footprint without the margin.
  const auto footprint =
      footprint_ ? std::make_shared<const FootprintChecker>(*request.costmap, planFootprint_) : nullptr;
  const bool inside =
      here >= strict || (footprint && footprint->inCollision(request.start.x, request.start.y, request.start.yaw));
  const std::uint8_t threshold =
      here >= strict ? static_cast<std::uint8_t>(std::min<int>(here + 1, costs::kInscribed)) : strict;
  StartEscape escape = inside ? startEscape(request.start, *request.costmap, robot_) : StartEscape{};
  // A footprint within the margin of an obstacle gets clear by moving the margin (at rest the disc
  // alone would be a cell diagonal).
  if (inside && footprint) escape.radius += settings_.hard_margin;
  // In the disc the footprint itself stays clear (unless the robot already touches something).
  std::shared_ptr<const FootprintChecker> escapeFootprint;
  if (inside && footprint) {
    escapeFootprint = std::make_shared<const FootprintChecker>(*request.costmap, robot_);
    if (escapeFootprint->inCollision(request.start.x, request.start.y, request.start.yaw)) escapeFootprint.reset();
  }
  GlobalPlanResult result =
      control_ ? planControl(request, threshold, escape, footprint, escapeFootprint)
               : planGeometric(request, threshold, escape);
  // The threshold the plan keeps to (what the navigator's blocked check holds it to): the relaxed
  // one, raised where the plan leaves through the escape disc.
  result.cost_threshold = threshold;
  if (holdsFootprint()) result.escape = escape;
  for (const TrajectorySample& s : result.trajectory.samples())
    if (escape.thresholdAt(s.x, s.y, threshold) != threshold)
      result.cost_threshold =
          std::max(result.cost_threshold, std::min<int>(request.costmap->cost(s.x, s.y) + 1, costs::kInscribed));
  if (inside)
    result.message += " (start inside the strict constraint: relaxed to " + std::to_string(threshold) + ", " +
                      std::to_string(escape.cost_threshold) + " within " + std::to_string(escape.radius) + " m)";
  return result;
}

bool RegistryGlobalPlanner::sampleBlocked(const Costmap& costmap, const TrajectorySample& s, int threshold,
                                          const StartEscape& escape) const {
  if (costmap.cost(s.x, s.y) >= threshold) return true;
  if (!footprint_ || escape.contains(s.x, s.y)) return false;
  if (!blockedChecker_ || blockedCostmap_ != costmap.id()) {
    blockedChecker_ = std::make_shared<const FootprintChecker>(costmap, blockedFootprint_);
    blockedCostmap_ = costmap.id();
  }
  return blockedChecker_->inCollision(s.x, s.y, s.yaw);
}

GlobalPlanResult RegistryGlobalPlanner::planControl(const GlobalPlanRequest& r, std::uint8_t threshold,
                                                   const StartEscape& escape,
                                                   std::shared_ptr<const FootprintChecker> footprint,
                                                   std::shared_ptr<const FootprintChecker> escapeFootprint) {
  GlobalPlanResult out;
  ControlSetupParams csp;
  csp.model = model_;
  csp.rho = rho_;
  csp.rho_c = rhoC_;
  csp.cost_threshold = threshold;
  csp.escape = escape;
  csp.footprint = std::move(footprint);
  csp.escape_footprint = std::move(escapeFootprint);
  const ControlSetup setup = makeControlSetup(r.costmap, robot_, csp);
  ControlQuery query;
  query.start_x = r.start.x, query.start_y = r.start.y, query.start_yaw = r.start.yaw;
  query.start_vx = r.start.vx, query.start_vy = r.start.vy, query.start_wz = r.start.wz;
  query.goal_x = r.goal.x, query.goal_y = r.goal.y, query.goal_yaw = r.goal.yaw;
  query.position_tolerance = goalTolerance_;
  query.velocity_tolerance = goalVelocityTolerance_;
  setup.setQuery(query, "navigation state");
  // As `kinonav plan` does: the planner takes the problem's settings in setup() (speed bound,
  // collision resolution, robot), the scenario's parameters override them.
  const ob::PlannerPtr planner = setup.allocatePlanner(settings_.name, plannerParams_);
  auto* kastar = dynamic_cast<KinodynamicAStar*>(planner.get());
  // Join the executed motion without an acceleration jump: the world-frame acceleration, or for the
  // omni model its body-frame form u = R^T a - wz S v_b (OmniMotion; yaw acceleration 0).
  if (kastar && model_ == PlanningModel::Isotropic) kastar->setStartAcceleration({r.start.ax, r.start.ay});
  if (kastar && model_ == PlanningModel::Omni) {
    const PlaneRotation startFrame(r.start.yaw);
    const Eigen::Vector2d vb = startFrame.toBody(r.start.vx, r.start.vy);
    const Eigen::Vector2d ab = startFrame.toBody(r.start.ax, r.start.ay);
    kastar->setStartAcceleration({ab.x() + r.start.wz * vb.y(), ab.y() - r.start.wz * vb.x(), 0.0});
  }
  setup.simple->setPlanner(planner);
  const ob::PlannerStatus status = setup.simple->solve(r.time_limit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.message = std::string(status.asString());
    if (kastar) out.message += " (" + std::string(toString(kastar->lastTermination())) + ")";
    return out;
  }
  out.trajectory = toTrajectory(setup.simple->getSolutionPath(), samplePeriod_, r.start.yaw);
  out.solved = !out.trajectory.empty();
  return out;
}

GlobalPlanResult RegistryGlobalPlanner::planGeometric(const GlobalPlanRequest& r, std::uint8_t threshold,
                                                     const StartEscape& escape) {
  GlobalPlanResult out;
  const ob::SpaceInformationPtr si = se2Space(r.costmap, threshold, robot_, escape);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> start(si), goal(si);
  start->setXY(r.start.x, r.start.y);
  start->setYaw(normalizeAngle(r.start.yaw));
  goal->setXY(r.goal.x, r.goal.y);
  goal->setYaw(normalizeAngle(r.goal.yaw));
  pdef->addStartState(start);
  auto goalState = std::make_shared<ob::GoalState>(si);
  goalState->setState(goal);
  goalState->setThreshold(goalTolerance_);
  pdef->setGoal(goalState);
  // Grid A* takes cells of the costmap's resolution from the problem context (each checked once by
  // the hard constraint above).
  const ob::PlannerPtr planner = PlannerRegistry::instance().allocate(settings_.name, si, plannerParams_);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const ob::PlannerStatus status = planner->solve(r.time_limit);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    out.message = std::string(status.asString());
    return out;
  }
  const auto path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  TimeParameterizationOptions options;
  options.sample_period = samplePeriod_;
  // Timed under the same limit model as the kinodynamic front end (heading along the path either way:
  // what a position-only front end hands the back end).
  out.trajectory = timeParameterize(*path, SpeedLimits::forModel(robot_, timingModel_), options);
  out.solved = !out.trajectory.empty();
  return out;
}

}  // namespace kinonav
