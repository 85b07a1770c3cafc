#pragma once
/// \file
/// OMPL state validity for SE(2) poses with the robot's full footprint (FootprintChecker).

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/ProblemContext.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <memory>

namespace kinonav {

/// Valid = inside the SE2StateSpace bounds and the footprint at (x, y, yaw) is collision-free.
/// clearance() is FootprintChecker::signedDistance (exact, 0 in collision). Thread-safe for
/// concurrent calls.
class SE2ValidityChecker : public ompl::base::StateValidityChecker, public ProblemContextCarrier {
public:
  /// Throws std::invalid_argument unless the space is an ompl::base::SE2StateSpace and \p checker is set.
  /// \p costmap (optional) is the one \p checker was built from, for the problem context (the
  /// context's robot is the footprint checker's).
  SE2ValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const FootprintChecker> checker,
                     std::shared_ptr<const Costmap> costmap = nullptr);

  bool isValid(const ompl::base::State* state) const override;
  /// One FCL distance query: valid when in bounds and the signed distance \p dist is > 0.
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;

  const FootprintChecker& footprintChecker() const { return *checker_; }

private:
  std::shared_ptr<const FootprintChecker> checker_;
};

}  // namespace kinonav
