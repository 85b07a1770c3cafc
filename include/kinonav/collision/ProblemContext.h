#pragma once
/// \file
/// What a kinonav problem tells its planners beyond OMPL's interfaces: the costmap the hard
/// constraint reads, its threshold and the robot the problem is for. kinonav's validity checkers
/// carry it, so that a planner takes it from si_ in setup(), as OMPL's planners take everything
/// else (Kinodynamic A*: the collision resolution; GridAStar: its grid; the TEB refinement: the
/// robot and the band's obstacles), and a planner allocated by name is ready to solve.

#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <memory>
#include <optional>

namespace kinonav {

struct ProblemContext {
  std::shared_ptr<const Costmap> costmap;
  /// The hard constraint: a robot centre is valid when its cell cost is below this.
  std::uint8_t cost_threshold = costs::kInscribed;
  /// True when validity is the robot centre's cell cost alone (no footprint at the pose's yaw).
  bool centre_on_costmap = true;
  /// The robot the problem was built for (none: a problem of points).
  std::optional<RobotModel> robot;
};

/// Base of the validity checkers that carry a ProblemContext (kinonav's checkers derive from it).
class ProblemContextCarrier {
public:
  virtual ~ProblemContextCarrier() = default;
  const ProblemContext& problemContext() const { return context_; }
  /// The robot the problem is for (the setups that build the problem set it).
  void setRobot(const RobotModel& robot) { context_.robot = robot; }

protected:
  explicit ProblemContextCarrier(ProblemContext context) : context_(std::move(context)) {}
  ProblemContext context_;
};

/// The context of \p si's validity checker when it carries one, else nullptr.
inline const ProblemContext* problemContextOf(const ompl::base::SpaceInformation& si) {
  const auto* carrier = dynamic_cast<const ProblemContextCarrier*>(si.getStateValidityChecker().get());
  return carrier != nullptr ? &carrier->problemContext() : nullptr;
}

}  // namespace kinonav
