#include "TebTestSupport.h"

#include "kinonav/optimization/TimedElasticBand.h"

#include <gtest/gtest.h>

namespace kinonav::test {
namespace {

TimedElasticBand straightBand(int poses, double step, double dt) {
  TimedElasticBand band;
  band.start({0, 0, 0});
  for (int i = 1; i < poses; ++i) band.append({step * i, 0, 0.01 * i}, dt);
  return band;
}

TEST(TimedElasticBand, AutoResizeKeepsTheDurationAndBringsIntervalsNearDtRef) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> dt(0.02, 1.5);
  for (int k = 0; k < 100; ++k) {
    TimedElasticBand band;
    band.start({0, 0, 0});
    double x = 0.0;
    for (int i = 1; i < 40; ++i) band.append({x += 0.1, 0.0, 0.0}, dt(rng), i == 20 ? PoseFix::Position : PoseFix::Free, i == 20 ? 0 : -1);
    band.setFix(band.poseCount() - 1, PoseFix::Pose);
    const double before = band.duration();
    band.autoResize(0.3, 0.1, 3, 1000);
    EXPECT_NEAR(band.duration(), before, 1e-9);
    bool pinned = false;
    for (std::size_t i = 0; i < band.segmentCount(); ++i) {
      // Merges stop at fixed poses, so an interval beside one may stay short.
      const bool besideFixed = band.fix(i) != PoseFix::Free || band.fix(i + 1) != PoseFix::Free;
      EXPECT_LE(band.dt(i), 0.4 + 1e-12);
      if (!besideFixed) {
        EXPECT_GE(band.dt(i), 0.2 - 1e-12) << i;
      }
      if (band.viaIndex(i) == 0) pinned = true;
    }
    EXPECT_TRUE(pinned) << "the via pose survived";
    EXPECT_EQ(band.pose(0)[0], 0.0);
    EXPECT_NEAR(band.pose(band.poseCount() - 1)[0], 3.9, 1e-12);
  }
}

TEST(TimedElasticBand, SplitFollowsTheSpeedRamp) {
  // A segment entered from rest and left at twice its mean speed: the speed ramps 0.5 -> 1.5 (in
  // units of the mean), so half the distance is covered at 0.618 T, not at T / 2.
  TimedElasticBand band;
  band.start({0, 0, 0});
  band.append({1.0, 0, 0}, 1.0);
  band.append({3.0, 0, 0}, 1.0);
  band.autoResize(0.3, 0.1, 2, 1000);
  const auto t = band.times();
  bool found = false;
  for (std::size_t i = 0; i < band.poseCount(); ++i)
    if (std::fabs(band.pose(i)[0] - 0.5) < 1e-12) {
      found = true;
      EXPECT_NEAR(t[i], (std::sqrt(1.25) - 0.5), 1e-9);
    }
  EXPECT_TRUE(found);
  // A segment at constant speed is split evenly.
  TimedElasticBand even = straightBand(3, 1.0, 1.0);
  even.autoResize(0.6, 0.1, 2, 1000, 1.0, 1.0);
  EXPECT_NEAR(even.dt(0), 0.5, 1e-9);
  EXPECT_NEAR(even.dt(1), 0.5, 1e-9);
  EXPECT_NEAR(even.dt(2), 0.5, 1e-9);
}

TEST(TimedElasticBand, DwellsAndFixedPosesAreNeverTouched) {
  TimedElasticBand band;
  band.start({0, 0, 0});
  for (int i = 1; i <= 5; ++i) band.append({0.05 * i, 0, 0}, 0.05);
  band.append({0.25, 0, 0}, 2.0, PoseFix::Pose, 0, 2.0);
  band.setFix(5, PoseFix::Pose);
  for (int i = 1; i <= 5; ++i) band.append({0.25 + 0.05 * i, 0, 0}, 0.05);
  band.autoResize(0.3, 0.1, 2, 1000);
  int dwells = 0;
  for (std::size_t i = 0; i < band.segmentCount(); ++i)
    if (band.isDwell(i)) {
      ++dwells;
      EXPECT_DOUBLE_EQ(band.dt(i), 2.0);
      EXPECT_EQ(band.pose(i), band.pose(i + 1));
    }
  EXPECT_EQ(dwells, 1);
}

TEST(TimedElasticBand, PruneAndTimes) {
  TimedElasticBand band = straightBand(6, 0.1, 0.3);
  const auto t = band.times();
  ASSERT_EQ(t.size(), 6u);
  EXPECT_NEAR(t.back(), 1.5, 1e-12);
  band.pruneBefore(2);
  EXPECT_EQ(band.poseCount(), 4u);
  EXPECT_NEAR(band.pose(0)[0], 0.2, 1e-12);
  EXPECT_NEAR(band.duration(), 0.9, 1e-12);
  EXPECT_THROW(band.pruneBefore(10), std::out_of_range);
}

}  // namespace
}  // namespace kinonav::test
