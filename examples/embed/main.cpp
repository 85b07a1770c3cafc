// An OMPL app with its own SpaceInformation (its own double-integrator propagator and validity
// checker) that asks kinonav's planner registry for Kinodynamic A* by name and solves.
//   embed_example            the built-in kinodynamic_astar
//   embed_example <plugin>   the same planner loaded from the installed plugin module <plugin>
#include <kinonav/kinonav.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <iostream>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

/// The app's own planar double integrator: state (x, y, vx, vy), control (ax, ay).
class PointMassPropagator : public oc::StatePropagator {
public:
  using oc::StatePropagator::StatePropagator;
  void propagate(const ob::State* from, const oc::Control* u, double t, ob::State* to) const override {
    const double* x = from->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* a = u->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* y = to->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 2; ++i) {
      const double p = x[i], v = x[2 + i];
      y[i] = p + v * t + 0.5 * a[i] * t * t;
      y[2 + i] = v + a[i] * t;
    }
  }
};

/// The app's own world: a 10 m x 6 m room with two round pillars.
bool isFree(const ob::State* s) {
  const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return std::hypot(x[0] - 3.5, x[1] - 2.0) > 1.0 && std::hypot(x[0] - 6.5, x[1] - 4.0) > 1.0;
}

}  // namespace

int main(int argc, char** argv) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds bounds(4);
  bounds.setLow(0, 0.0), bounds.setHigh(0, 10.0);
  bounds.setLow(1, 0.0), bounds.setHigh(1, 6.0);
  for (int i = 2; i < 4; ++i) bounds.setLow(i, -1.0), bounds.setHigh(i, 1.0);
  space->setBounds(bounds);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds accelerations(2);
  accelerations.setLow(-0.8);
  accelerations.setHigh(0.8);
  controls->setBounds(accelerations);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<PointMassPropagator>(si));
  si->setStateValidityChecker([si = si.get()](const ob::State* s) { return si->satisfiesBounds(s) && isFree(s); });
  si->setPropagationStepSize(0.1);
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  start = std::vector<double>{1.0, 1.0, 0.0, 0.0};
  goal = std::vector<double>{9.0, 5.0, 0.0, 0.0};
  pdef->setStartAndGoalStates(start, goal, 0.3);

  kinonav::PlannerRegistry& registry = kinonav::PlannerRegistry::instance();
  std::string name = "kinodynamic_astar";
  try {
    if (argc > 1) {
      registry.addPluginDirectory(KINONAV_PLUGIN_DIR);
      name = registry.loadPlugin(argv[1]);
    }
    std::cout << "planner " << name << " from " << registry.entry(name).origin << "\n";
    ob::PlannerPtr planner =
        registry.allocate(name, si, {{"tau", "0.5"}, {"resolution", "0.2"}, {"collision_resolution", "0.05"}});
    planner->setProblemDefinition(pdef);
    planner->setup();
    const ob::PlannerStatus status = planner->solve(10.0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      std::cout << "no exact solution: " << status.asString() << "\n";
      return 3;
    }
  } catch (const kinonav::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  // Check the plan with the app's own propagator and checker: re-propagate every control.
  const auto& path = *pdef->getSolutionPath()->as<oc::PathControl>();
  ob::State* x = si->allocState();
  double duration = 0.0;
  for (std::size_t i = 0; i < path.getControlCount(); ++i) {
    for (double t = 0.0; t <= path.getControlDuration(i); t += 0.02) {
      si->getStatePropagator()->propagate(path.getState(i), path.getControl(i), t, x);
      if (!si->isValid(x)) {
        std::cerr << "invalid state along control " << i << "\n";
        return 1;
      }
    }
    duration += path.getControlDuration(i);
  }
  si->freeState(x);
  std::cout << "solved: " << path.getControlCount() << " controls, " << duration << " s\n";
  return 0;
}
