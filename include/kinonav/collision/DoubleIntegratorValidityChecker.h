#pragma once
/// \file
/// OMPL state validity for the double integrator of the front end (paper §III): states of a
/// RealVectorStateSpace of dimension 4, (x, y, vx, vy), or of the omni planning model, dimension 6,
/// (x, y, yaw, vx, vy, wz). The robot is reduced to its centre on the
/// inflated costmap, as the paper's hard collision constraint does; omni states may in addition
/// hold the footprint at their yaw clear (exact, FootprintChecker).

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/ProblemContext.h"
#include "kinonav/collision/StartEscape.h"
#include "kinonav/map/Costmap.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <cstdint>
#include <memory>

namespace kinonav {

struct DoubleIntegratorValidityOptions {
  /// A position is valid when its cell cost is below this. The default 253 (INSCRIBED) rejects
  /// centres within the inscribed radius, where the footprint collides at every heading;
  /// 254 (LETHAL) rejects only obstacle cells (and everything outside the map).
  std::uint8_t cost_threshold = costs::kInscribed;
  /// Bound on the total speed sqrt(vx^2 + vy^2) [m/s]; 0 = only the per-axis bounds of the space.
  double max_speed = 0.0;
  /// Near a start inside the hard constraint, the relaxed threshold there (StartEscape); the
  /// ProblemContext and clearRadius() keep cost_threshold (stricter, so still conservative).
  StartEscape escape;
  /// Omni (6-D) states only: the footprint of this checker's robot (the robot's own grown by a
  /// margin) at the state's yaw must be clear too, outside the escape disc; inside it the escape's
  /// centre threshold holds, and escape_footprint's footprint when set (the robot's own, so that a
  /// start too close to something leaves it without touching it). Null = the centre alone (the
  /// paper's constraint).
  std::shared_ptr<const FootprintChecker> footprint;
  std::shared_ptr<const FootprintChecker> escape_footprint;
};

/// Valid = inside the state space bounds (position box and per-axis velocity box), below the
/// cost threshold (the escape's near the start), within the total speed bound and, with
/// options.footprint, the footprint clear at the state's yaw. Velocity, yaw and yaw-rate bounds
/// and the speed bound hold up to a relative 1e-9: a state one rounding error beyond a bound it was
/// driven to is at the bound (OMPL's PathControl::check() re-propagates it). clearance() is the costmap's distance to the
/// nearest obstacle at the position (bilinear in the distance field) — approximate, as OMPL's
/// specs say. Thread-safe for concurrent calls (read-only).
class DoubleIntegratorValidityChecker : public ompl::base::StateValidityChecker, public ProblemContextCarrier {
public:
  /// Throws std::invalid_argument unless the space is a 4-D or 6-D RealVectorStateSpace, \p costmap is
  /// set, the threshold is in [1, 255] and max_speed is finite and >= 0.
  DoubleIntegratorValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Costmap> costmap,
                                  DoubleIntegratorValidityOptions options = {});

  bool isValid(const ompl::base::State* state) const override;
  bool isValid(const ompl::base::State* state, double& dist) const override;
  double clearance(const ompl::base::State* state) const override;

  const Costmap& costmap() const { return *costmap_; }
  const DoubleIntegratorValidityOptions& options() const { return options_; }
  /// The same test on plain numbers (no bounds check): cost and speed only.
  bool positionAndSpeedValid(double x, double y, double vx, double vy) const;
  /// A radius r >= 0 such that every point within r of (x, y) is inside the map and has a cell
  /// cost below the threshold (conservative: from the distance field; 0 when it cannot tell,
  /// e.g. for thresholds other than 253 and 254 or when unknown cells are not obstacles; with a
  /// footprint, also clear at every yaw: beyond its circumscribed radius). Lets a
  /// planner accept a whole short motion with one look-up instead of one per cell of travel.
  double clearRadius(double x, double y) const;
  /// The continuous centre test of a short stretch of path that stays within \p margin (per axis)
  /// of the segment (x0, y0)-(x1, y1): true when every cell that the segment widened by \p margin
  /// meets is inside the map and below the threshold. A centre anywhere on such a path is then
  /// valid (cost only; no speed, footprint or bounds). The escape's threshold holds for a cell where
  /// the stretch through it is inside the escape disc. Walks the cells of the segment shifted by
  /// (+-margin, +-margin) (GridRay): a cell meets the widened segment exactly when it meets one of
  /// them, for margin < resolution / 2; a larger margin returns false (cannot tell).
  bool centreSegmentValid(double x0, double y0, double x1, double y1, double margin) const;

private:
  std::shared_ptr<const Costmap> costmap_;
  DoubleIntegratorValidityOptions options_;
};

}  // namespace kinonav
