#include "kinonav/collision/GridMotionValidator.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;

namespace kinonav {
namespace {

// A random grid with scattered single blocked cells (the hardest case for sampled checking:
// small targets whose corners a chord can clip), origin off zero.
std::shared_ptr<const Costmap> scatteredCostmap(unsigned seed) {
  OccupancyGrid g(60, 50, 0.1, -1.3, 0.7);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(0, 59), uy(0, 49);
  for (int k = 0; k < 80; ++k) g.set(ux(rng), uy(rng), CellState::Occupied);
  RobotModel point;  // zero-size robot: only the occupied cells are blocked
  return std::make_shared<Costmap>(g, point, CostmapParams{});
}

ob::SpaceInformationPtr planeFor(const std::shared_ptr<const Costmap>& costmap, std::uint8_t threshold) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  const OccupancyGrid& g = costmap->grid();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.originX());
  bounds.setHigh(0, g.originX() + g.width() * g.resolution());
  bounds.setLow(1, g.originY());
  bounds.setHigh(1, g.originY() + g.height() * g.resolution());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<PointValidityChecker>(si, costmap, threshold));
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si));
  si->setup();
  return si;
}

// Against brute force: 20 000 samples per segment (a sample every ~0.3 mm at most). The validator
// must reject every segment with an invalid sample (no missed cell) and accept the others unless
// the segment only grazes a blocked cell between samples; its first blocked fraction must lie
// just before the first invalid sample.
TEST(GridMotionValidator, AgreesWithDenseSamplingOnRandomSegments) {
  int rejected = 0, grazes = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const auto costmap = scatteredCostmap(seed);
    const auto si = planeFor(costmap, costs::kInscribed);
    const auto& validator = *si->getMotionValidator();
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> ux(-1.3, 4.7), uy(0.7, 5.7);
    ob::ScopedState<> a(si), b(si), q(si), last(si);
    for (int k = 0; k < 400; ++k) {
      do a[0] = ux(rng), a[1] = uy(rng); while (!si->isValid(a.get()));
      do b[0] = ux(rng), b[1] = uy(rng); while (!si->isValid(b.get()));
      // Every tenth segment axis-aligned or through a cell corner exactly (the traversal's ties).
      if (k % 10 == 0) b[1] = a[1];
      if (k % 10 == 1) {
        a[0] = -1.3 + 0.1 * std::floor((a[0] + 1.3) / 0.1);
        a[1] = 0.7 + 0.1 * std::floor((a[1] - 0.7) / 0.1);
        b[0] = a[0] + 0.1 * 7, b[1] = a[1] + 0.1 * 7;
        if (!si->isValid(a.get()) || !si->isValid(b.get())) continue;
      }
      const int n = 20000;
      double firstInvalid = 2.0;
      for (int i = 0; i <= n; ++i) {
        si->getStateSpace()->interpolate(a.get(), b.get(), double(i) / n, q.get());
        if (!si->isValid(q.get())) {
          firstInvalid = double(i) / n;
          break;
        }
      }
      std::pair<ob::State*, double> lastValid(last.get(), 0.0);
      const bool ok = validator.checkMotion(a.get(), b.get(), lastValid);
      EXPECT_EQ(ok, validator.checkMotion(a.get(), b.get()));
      if (firstInvalid <= 1.0) {
        ASSERT_FALSE(ok) << "missed a blocked cell at fraction " << firstInvalid << " seed " << seed << " k " << k;
        EXPECT_LE(lastValid.second, firstInvalid);
        // Either it stops just before the first invalid sample, or earlier where the segment grazes
        // a blocked cell between samples: then a blocked cell lies within 1 mm of where it stopped.
        const double back = 0.01 * 0.1 / si->distance(a.get(), b.get());
        if (lastValid.second < firstInvalid - 2.0 / n - 2.0 * back) {
          si->getStateSpace()->interpolate(a.get(), b.get(), lastValid.second + back, q.get());
          bool nearBlocked = false;
          for (int d = 0; d < 16 && !nearBlocked; ++d) {
            ob::ScopedState<> p(si);
            p[0] = q[0] + 1e-3 * std::cos(d * M_PI / 8), p[1] = q[1] + 1e-3 * std::sin(d * M_PI / 8);
            nearBlocked = costmap->cost(p[0], p[1]) >= costs::kInscribed;
          }
          EXPECT_TRUE(nearBlocked) << "stopped at " << lastValid.second << " with nothing blocked near, first invalid sample "
                                   << firstInvalid << " seed " << seed << " k " << k;
          ++grazes;
        }
        EXPECT_TRUE(si->isValid(last.get())) << "lastValid must be valid";
        ++rejected;
      } else if (!ok) {
        ++grazes;  // touches a blocked cell only between samples (a corner)
        EXPECT_TRUE(si->isValid(last.get()));
      }
    }
  }
  EXPECT_GT(rejected, 300);  // the grid is busy enough that the test means something
  EXPECT_LT(grazes, 40);
}

TEST(GridMotionValidator, RejectsAChordThroughABlockedCellCornerThatSamplingMisses) {
  OccupancyGrid g(20, 20, 0.05);
  g.set(10, 10, CellState::Occupied);  // [0.50, 0.55) x [0.50, 0.55)
  RobotModel point;
  const auto costmap = std::make_shared<Costmap>(g, point, CostmapParams{});
  const auto si = planeFor(costmap, costs::kInscribed);
  si->setStateValidityCheckingResolution(0.05 / si->getStateSpace()->getMaximumExtent());  // one cell
  ob::ScopedState<> a(si), b(si);
  // Clips the cell's lower-left corner by 2 mm; samples 5 cm apart step over it.
  a[0] = 0.30, a[1] = 0.702;
  b[0] = 0.702, b[1] = 0.30;
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
  ob::DiscreteMotionValidator sampled(si);
  EXPECT_TRUE(sampled.checkMotion(a.get(), b.get())) << "the case must be one that sampling misses";
  // A chord 2 mm outside the corner passes.
  a[1] = 0.698, b[0] = 0.698;
  EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
}

TEST(GridMotionValidator, NeedsAPointValidityChecker) {
  auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
  EXPECT_THROW(GridMotionValidator{si}, std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
