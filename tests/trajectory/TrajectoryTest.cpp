#include "kinonav/common/InputError.h"
#include "kinonav/trajectory/Trajectory.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kinonav;

namespace {
// Constant acceleration a along x from rest, sampled every dt: exact for linear interpolation of v.
Trajectory constantAcceleration(double a, double T, double dt) {
  Trajectory tr;
  for (double t = 0; t <= T + 1e-12; t += dt) tr.append({t, 0.5 * a * t * t, 0, 0, a * t, 0, 0, a, 0});
  return tr;
}
}  // namespace

TEST(Trajectory, EffortLengthDuration) {
  const Trajectory tr = constantAcceleration(2.0, 3.0, 0.01);
  EXPECT_NEAR(tr.duration(), 3.0, 1e-9);
  EXPECT_NEAR(tr.effort(), 4.0 * 3.0, 1e-6);  // J = a^2 T (eq. 4)
  EXPECT_NEAR(tr.length(), 9.0, 1e-6);
}

TEST(Trajectory, SampleAtInterpolatesAndWrapsYaw) {
  Trajectory tr({{0, 0, 0, 3.0, 1, 0, 0, 0, 0}, {1, 1, 0, -3.0, 1, 0, 0, 0, 0}});
  const TrajectorySample s = tr.sampleAt(0.5);
  EXPECT_NEAR(s.x, 0.5, 1e-12);
  EXPECT_NEAR(std::fabs(s.yaw), M_PI, 1e-9);  // through pi, not through 0
  EXPECT_NEAR(tr.sampleAt(-1).x, 0.0, 1e-12);
  EXPECT_NEAR(tr.sampleAt(5).x, 1.0, 1e-12);
}

TEST(Trajectory, BodyFrameRotation) {
  TrajectorySample s;
  s.yaw = M_PI / 2;
  s.vx = 0.0;
  s.vy = 1.0;  // moving along +y world while facing +y: pure forward
  const BodyVelocity b = toBodyFrame(s);
  EXPECT_NEAR(b.vx, 1.0, 1e-12);
  EXPECT_NEAR(b.vy, 0.0, 1e-12);
}

TEST(Trajectory, CsvRoundTripAndErrors) {
  test::TempDir dir("traj");
  const Trajectory tr = constantAcceleration(1.0, 1.0, 0.25).resampled(0.1);
  tr.writeCsv(dir.file("t.csv"));
  const Trajectory back = Trajectory::readCsv(dir.file("t.csv"));
  ASSERT_EQ(back.size(), tr.size());
  for (std::size_t i = 0; i < tr.size(); ++i) EXPECT_NEAR(back.samples()[i].x, tr.samples()[i].x, 1e-9);
  EXPECT_THROW(Trajectory::readCsv(dir.write("a.csv", "t,x\n")), InputError);
  EXPECT_THROW(Trajectory::readCsv(dir.write("b.csv", "t,x,y,yaw,vx,vy,wz,ax,ay\n0,1,2,3,4,5,6,7\n")), InputError);
  EXPECT_THROW(Trajectory::readCsv(dir.write("c.csv", "t,x,y,yaw,vx,vy,wz,ax,ay\n0,1,2,3,4,5,6,7,nan\n")), InputError);
  EXPECT_THROW(Trajectory::readCsv(dir.write("d.csv", "t,x,y,yaw,vx,vy,wz,ax,ay\n1,0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0,0\n")),
               InputError);
}
