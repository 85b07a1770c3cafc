#pragma once
/// \file
/// OMPL state validity for geometric planning in the plane (2-D RealVectorStateSpace): the robot
/// reduced to its centre on the inflated costmap, the same hard constraint as the front end's
/// DoubleIntegratorValidityChecker without the velocity part.

#include "kinonav/collision/ProblemContext.h"
#include "kinonav/map/Costmap.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <cstdint>
#include <memory>

namespace kinonav {

/// Valid = inside the state space bounds and the centre's cell cost below the threshold (default
/// 253, inscribed). clearance() is the costmap's distance to the nearest obstacle (approximate, as
/// OMPL's specs say). Thread-safe for concurrent calls (read-only).
class PointValidityChecker : public ompl::base::StateValidityChecker, public ProblemContextCarrier {
public:
  /// Throws std::invalid_argument unless the space is a 2-D RealVectorStateSpace, \p costmap is set
  /// and the threshold is in [1, 255].
  PointValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Costmap> costmap,
                       std::uint8_t costThreshold = costs::kInscribed);

  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;

  const Costmap& costmap() const { return *costmap_; }
  std::uint8_t costThreshold() const { return threshold_; }

private:
  std::shared_ptr<const Costmap> costmap_;
  std::uint8_t threshold_;
};

}  // namespace kinonav
