#include "TebTestSupport.h"

#include "kinonav/optimization/BandTiming.h"

#include <gtest/gtest.h>

#include <iostream>
#include <numeric>

namespace kinonav::test {
namespace {

BandLimits miniLimits() {
  BandLimits l;
  l.max_vel_x = 0.75, l.max_vel_x_backwards = 0.1, l.max_vel_y = 0.2, l.max_vel_theta = 0.7, l.max_vel_trans = 0.75;
  l.acc_lim_x = 1.0, l.acc_lim_y = 0.17, l.acc_lim_theta = 0.52;
  return l;
}

TEST(BandTiming, Debug) {
  std::vector<TimedElasticBand::Pose> hold, face;
  for (int i = 0; i <= 20; ++i) hold.push_back({0.0, 0.05 * i, 0.0});
  face.push_back({0, 0, 0});
  for (int i = 0; i <= 20; ++i) face.push_back({0.0, 0.05 * i, M_PI / 2});
  face.push_back({0, 1, 0});
  const auto dh = fastestIntervals(hold, miniLimits(), BodyVelocity{}, BodyVelocity{}, 0.01);
  const auto df = fastestIntervals(face, miniLimits(), BodyVelocity{}, BodyVelocity{}, 0.01);
  std::cout << "hold " << std::accumulate(dh.begin(), dh.end(), 0.0) << " face " << std::accumulate(df.begin(), df.end(), 0.0) << "\n";
  for (double d : df) std::cout << d << " ";
  std::cout << "\n";
}

}  // namespace
}  // namespace kinonav::test
