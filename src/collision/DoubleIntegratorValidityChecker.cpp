#include "kinonav/collision/DoubleIntegratorValidityChecker.h"

#include "kinonav/map/GridRay.h"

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

bool DoubleIntegratorValidityChecker::centreSegmentValid(double x0, double y0, double x1, double y1,
                                                         double margin) const {
  const GridGeometry& grid = costmap_->grid().geometry();
  if (!(margin >= 0.0 && margin < 0.5 * grid.resolution)) return false;
  // A point q of the path lies in the box of half-width margin around a segment point c; a cell
  // (wider than the box) that holds q holds a corner of that box, and the corners trace the four
  // shifted segments. The escape's threshold holds on a shifted segment's piece in a cell when the
  // piece is inside the disc shrunk by 2 sqrt(2) margin: q is within 2 sqrt(2) margin of it.
  const std::uint8_t base = options_.cost_threshold;
  // First the cells of the widened segment's bounding box (2 x 2 for a segment within a cell): when
  // they are all below the threshold, so are those the walk below would test.
  const int bx0 = static_cast<int>(std::floor(grid.gridX(std::min(x0, x1) - margin)));
  const int bx1 = static_cast<int>(std::floor(grid.gridX(std::max(x0, x1) + margin)));
  const int by0 = static_cast<int>(std::floor(grid.gridY(std::min(y0, y1) - margin)));
  const int by1 = static_cast<int>(std::floor(grid.gridY(std::max(y0, y1) + margin)));
  if ((bx1 - bx0 + 1) * (by1 - by0 + 1) <= 9) {
    bool all = true;
    for (int cy = by0; cy <= by1 && all; ++cy)
      for (int cx = bx0; cx <= bx1 && all; ++cx) all = costmap_->cellCost(cx, cy) < base;
    if (all) return true;
  }
  const Eigen::Vector2d delta(x1 - x0, y1 - y0);
  const double length = delta.norm();
  const Eigen::Vector2d direction = length > 0.0 ? Eigen::Vector2d(delta / length) : Eigen::Vector2d::Zero();
  const StartEscape& escape = options_.escape;
  const std::uint8_t relaxed = escape.thresholdAt(escape.x, escape.y, base);
  const double inner = escape.radius - 2.0 * std::sqrt(2.0) * margin;
  const auto inEscape = [&](const Eigen::Vector2d& p) {
    return inner > 0.0 && (p - Eigen::Vector2d(escape.x, escape.y)).squaredNorm() <= inner * inner;
  };
  const int shifts = margin > 0.0 ? 4 : 1;
  for (int k = 0; k < shifts; ++k) {
    const Eigen::Vector2d origin(x0 + (shifts == 1 ? 0.0 : (k & 1 ? margin : -margin)),
                                 y0 + (shifts == 1 ? 0.0 : (k & 2 ? margin : -margin)));
    GridRay ray(grid, origin, direction);
    for (double in = 0.0;;) {
      const double out = std::min(ray.nextBoundary(), length);
      std::uint8_t threshold = base;
      if (relaxed > base && inEscape(origin + in * direction) && inEscape(origin + out * direction)) threshold = relaxed;
      if (costmap_->cellCost(ray.cx(), ray.cy()) >= threshold) return false;
      if (ray.nextBoundary() > length) break;  // a segment ending on a boundary also tests the cell beyond
      in = ray.step();
    }
  }
  return true;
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
