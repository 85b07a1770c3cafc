#include "kinonav/collision/DoubleIntegratorValidityChecker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav {

namespace {
const double* values(const ompl::base::State* state) {
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

// Planners drive velocities to their bounds, and a rotation or a sum of accelerations lands one
// rounding error beyond (0.75 -> 0.7500000000000001): such states are at the bound, not beyond it.
// Without the tolerance OMPL's PathControl::check() rejected paths that ran at full speed.
constexpr double kRoundingTolerance = 1e-9;
double withTolerance(double bound) { return bound + kRoundingTolerance * std::max(1.0, std::fabs(bound)); }
}  // namespace

DoubleIntegratorValidityChecker::DoubleIntegratorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                                 std::shared_ptr<const Costmap> costmap,
                                                                 DoubleIntegratorValidityOptions options)
    : ompl::base::StateValidityChecker(si), ProblemContextCarrier({costmap, options.cost_threshold, options.footprint == nullptr, {}}),
      costmap_(std::move(costmap)), options_(options) {
  if (!si) throw std::invalid_argument("DoubleIntegratorValidityChecker: no space information");
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  if (!space || (space->getDimension() != 4 && space->getDimension() != 6))
    throw std::invalid_argument("DoubleIntegratorValidityChecker: needs a 4-D RealVectorStateSpace (x, y, vx, vy) or "
                                "the 6-D omni one (x, y, yaw, vx, vy, wz), got '" +
                                si->getStateSpace()->getName() + "' of dimension " +
                                std::to_string(si->getStateSpace()->getDimension()));
  if (!costmap_) throw std::invalid_argument("DoubleIntegratorValidityChecker: no costmap");
  if (options_.cost_threshold < 1)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: cost_threshold must be in [1, 255], got 0");
  if ((options_.footprint || options_.escape_footprint) && space->getDimension() != 6)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: a footprint needs the 6-D omni space (a yaw)");
  if (!std::isfinite(options_.max_speed) || options_.max_speed < 0.0)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: max_speed must be finite and >= 0, got " +
                                std::to_string(options_.max_speed));
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool DoubleIntegratorValidityChecker::positionAndSpeedValid(double x, double y, double vx, double vy) const {
  if (options_.max_speed > 0.0) {
    const double limit = withTolerance(options_.max_speed);
    if (!(vx * vx + vy * vy <= limit * limit)) return false;
  }
  return costmap_->cost(x, y) < options_.escape.thresholdAt(x, y, options_.cost_threshold);
}

double DoubleIntegratorValidityChecker::clearRadius(double x, double y) const {
  // Valid cells: field distance > l (l1 for 253 = inscribed, 0 for 254 = lethal; see Costmap).
  // The field holds the distance from cell centres to the nearest obstacle cell centre, which is
  // 1-Lipschitz between centres; a point within r of (x, y) has its cell centre within
  // r + sqrt(2) res of the centre of (x, y)'s cell. Unknown cells must be in the field.
  if (!costmap_->params().unknown_is_obstacle) return 0.0;
  double l = 0.0;
  if (options_.cost_threshold == costs::kInscribed)
    l = costmap_->l1();
  else if (options_.cost_threshold != costs::kLethal)
    return 0.0;
  const OccupancyGrid& grid = costmap_->grid();
  int cx = 0, cy = 0;
  if (!grid.worldToCell(x, y, cx, cy)) return 0.0;
  const double res = grid.resolution();
  // Margin: the l1 tolerance of Costmap (1e-6 res) and the field's float storage, both far below.
  const double fromObstacles = costmap_->distanceField().cellDistance(cx, cy) - l - std::sqrt(2.0) * res - 1e-3 * res;
  // Inside the map: the disc must not reach the map's edge (outside is lethal).
  const double fromEdges = std::min({x - grid.originX(), grid.originX() + grid.widthMeters() - x, y - grid.originY(),
                                     grid.originY() + grid.heightMeters() - y}) - 1e-3 * res;
  const double centre = std::max(0.0, std::min(fromObstacles, fromEdges));
  if (!options_.footprint) return centre;
  // The footprint lies within its circumscribed radius R of its centre q: clear at every heading when
  // the true distance D(q) to the obstacle squares exceeds R. With h half a cell diagonal,
  // D(q) >= d(c_q) - 2h (an obstacle square reaches h beyond its centre, q is within h of its cell
  // centre c_q) and d(c_q) >= d(c_p) - r - 2h for |q - p| <= r: r < d(c_p) - R - 4h.
  const double R = options_.footprint->circumscribedRadius();
  return std::max(0.0, std::min(centre, std::min(fromObstacles + l - std::sqrt(2.0) * res, fromEdges) - R));
}

bool DoubleIntegratorValidityChecker::isValid(const ompl::base::State* state) const {
  const double* v = values(state);
  // The space's bounds: positions exactly (the map's edge), velocities, yaw and yaw rate up to rounding.
  const ompl::base::RealVectorBounds& bounds = si_->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
  for (std::size_t i = 0; i < bounds.low.size(); ++i) {
    const bool position = i < 2;
    const double low = position ? bounds.low[i] : -withTolerance(-bounds.low[i]);
    const double high = position ? bounds.high[i] : withTolerance(bounds.high[i]);
    if (!(v[i] >= low && v[i] <= high)) return false;
  }
  const unsigned int n = si_->getStateDimension() / 2;  // velocities start at n
  if (!positionAndSpeedValid(v[0], v[1], v[n], v[n + 1])) return false;
  if (!options_.footprint) return true;
  // Inside the escape disc the escape's centre threshold alone holds (the start may be too close).
  if (options_.escape.contains(v[0], v[1]))
    return !options_.escape_footprint || !options_.escape_footprint->inCollision(v[0], v[1], v[2]);
  return !options_.footprint->inCollision(v[0], v[1], v[2]);
}

bool DoubleIntegratorValidityChecker::isValid(const ompl::base::State* state, double& dist) const {
  dist = clearance(state);
  return isValid(state);
}

double DoubleIntegratorValidityChecker::clearance(const ompl::base::State* state) const {
  const double* v = values(state);
  return costmap_->distance(v[0], v[1]);
}

}  // namespace kinonav
