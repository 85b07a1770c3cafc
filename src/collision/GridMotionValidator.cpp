#include "kinonav/collision/GridMotionValidator.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav {

namespace {
const double* values(const ompl::base::State* state) {
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}
}  // namespace

GridMotionValidator::GridMotionValidator(const ompl::base::SpaceInformationPtr& si)
    : ompl::base::MotionValidator(si),
      checker_(std::dynamic_pointer_cast<const PointValidityChecker>(si ? si->getStateValidityChecker() : nullptr)) {
  if (!checker_) throw std::invalid_argument("GridMotionValidator: the space information needs a PointValidityChecker");
}

double GridMotionValidator::firstBlocked(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const Costmap& costmap = checker_->costmap();
  const OccupancyGrid& grid = costmap.grid();
  const std::uint8_t threshold = checker_->costThreshold();
  const double res = grid.resolution();
  const double* a = values(s1);
  const double* b = values(s2);
  // Continuous cell coordinates: cell (i, j) covers [i, i + 1) x [j, j + 1).
  const double ax = (a[0] - grid.originX()) / res, ay = (a[1] - grid.originY()) / res;
  const double dx = (b[0] - a[0]) / res, dy = (b[1] - a[1]) / res;
  if (!std::isfinite(ax + ay + dx + dy)) return 0.0;
  auto blocked = [&](long i, long j) {
    if (i < 0 || j < 0 || i >= grid.width() || j >= grid.height()) return true;  // off the map
    return costmap.cellCost(static_cast<int>(i), static_cast<int>(j)) >= threshold;
  };
  long i = static_cast<long>(std::floor(ax)), j = static_cast<long>(std::floor(ay));
  const long endI = static_cast<long>(std::floor(ax + dx)), endJ = static_cast<long>(std::floor(ay + dy));
  if (blocked(i, j)) return 0.0;
  const long stepI = dx > 0 ? 1 : -1, stepJ = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // Segment fraction at which the next vertical / horizontal cell boundary is crossed, and per cell.
  const double deltaI = dx != 0.0 ? std::fabs(1.0 / dx) : inf, deltaJ = dy != 0.0 ? std::fabs(1.0 / dy) : inf;
  double nextI = dx > 0 ? (std::floor(ax) + 1.0 - ax) * deltaI : dx < 0 ? (ax - std::floor(ax)) * deltaI : inf;
  double nextJ = dy > 0 ? (std::floor(ay) + 1.0 - ay) * deltaJ : dy < 0 ? (ay - std::floor(ay)) * deltaJ : inf;
  // At most |endI - i| + |endJ - j| boundary crossings reach the end cell.
  const long crossings = std::labs(endI - i) + std::labs(endJ - j);
  for (long k = 0; k < crossings && (i != endI || j != endJ); ++k) {
    const double t = std::min(nextI, nextJ);
    if (t > 1.0) break;  // rounding: already at the end cell
    if (nextI == nextJ) {
      // Exactly through a cell corner: the segment touches both side neighbours at one point.
      if (blocked(i + stepI, j) || blocked(i, j + stepJ)) return t;
      i += stepI, j += stepJ;
      nextI += deltaI, nextJ += deltaJ;
      ++k;
    } else if (nextI < nextJ) {
      i += stepI;
      nextI += deltaI;
    } else {
      j += stepJ;
      nextJ += deltaJ;
    }
    if (blocked(i, j)) return t;
  }
  return blocked(endI, endJ) ? 1.0 : 2.0;
}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  if (!si_->isValid(s2)) {
    ++invalid_;
    return false;
  }
  if (firstBlocked(s1, s2) <= 1.0) {
    ++invalid_;
    return false;
  }
  ++valid_;
  return true;
}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                      std::pair<ompl::base::State*, double>& lastValid) const {
  double t = firstBlocked(s1, s2);
  if (t > 1.0 && si_->isValid(s2)) {
    ++valid_;
    return true;
  }
  if (t > 1.0) t = 1.0;  // s2 itself is invalid (e.g. out of the space's bounds)
  // Step back a little from the boundary of the blocked cell (a hundredth of a cell).
  const double length = si_->distance(s1, s2);
  const double back = length > 0.0 ? 0.01 * checker_->costmap().resolution() / length : 1.0;
  const double fraction = std::max(0.0, t - back);
  if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, fraction, lastValid.first);
  lastValid.second = fraction;
  ++invalid_;
  return false;
}

}  // namespace kinonav
