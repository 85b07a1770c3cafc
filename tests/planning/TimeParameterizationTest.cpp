#include "kinonav/planning/TimeParameterization.h"

#include "kinonav/common/InputError.h"

#include "TestSupport.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {

constexpr double kPi = 3.14159265358979323846;

SpeedLimits limits(double v, double a, double lat, double w = 0.0) {
  SpeedLimits l;
  l.max_speed = v;
  l.max_acceleration = a;
  l.max_lateral_acceleration = lat;
  l.max_yaw_rate = w;
  return l;
}

/// Time of the fastest rest-to-rest motion over a straight distance L: trapezoid or triangle.
double straightLineTime(double L, double v, double a) {
  if (L >= v * v / a) return L / v + v / a;
  return 2.0 * std::sqrt(L / a);
}

double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + u * ab - p).norm();
}

double distanceToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < poly.size(); ++i) best = std::min(best, distanceToSegment(p, poly[i - 1], poly[i]));
  return best;
}

std::vector<Eigen::Vector2d> randomPolyline(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> step(0.05, 3.0), angle(-kPi, kPi);
  std::vector<Eigen::Vector2d> pts{{0.0, 0.0}};
  double heading = angle(rng);
  for (int i = 1; i < n; ++i) {
    heading += 0.9 * angle(rng);
    const double l = step(rng);
    pts.push_back(pts.back() + l * Eigen::Vector2d(std::cos(heading), std::sin(heading)));
  }
  return pts;
}

/// Times at which the profile switches phase (acceleration may jump there).
std::vector<double> switchTimes(const TimeParameterization& tp) {
  std::vector<double> t;
  for (const auto& p : tp.pieces()) {
    t.push_back(p.t0);
    t.push_back(p.t0 + p.tAccel);
    t.push_back(p.t0 + p.tAccel + p.tCruise);
  }
  t.push_back(tp.duration());
  return t;
}

/// Independent speed profile: forward/backward integration on a fine arc-length grid under the
/// pieces' caps, stopping where two straight pieces meet at an angle. Returns the duration.
double bruteForceDuration(const TimeParameterization& tp, double a, int cellsPerMetre = 20000) {
  std::vector<double> cap;
  std::vector<bool> stopAfter;  // a stop at the end of grid cell i
  for (std::size_t k = 0; k < tp.pieces().size(); ++k) {
    const auto& p = tp.pieces()[k];
    const int n = std::max(1, static_cast<int>(std::ceil(p.length * cellsPerMetre)));
    for (int i = 0; i < n; ++i) {
      cap.push_back(p.speedCap);
      stopAfter.push_back(false);
    }
    if (k + 1 < tp.pieces().size()) {
      const auto& q = tp.pieces()[k + 1];
      if (!p.arc && !q.arc && p.direction.dot(q.direction) < 1.0 - 1e-12) stopAfter.back() = true;
    }
  }
  // Node speeds between grid cells; the cell length differs per piece, so integrate per cell.
  std::vector<double> ds;
  for (const auto& p : tp.pieces()) {
    const int n = std::max(1, static_cast<int>(std::ceil(p.length * cellsPerMetre)));
    for (int i = 0; i < n; ++i) ds.push_back(p.length / n);
  }
  const std::size_t m = cap.size();
  std::vector<double> v(m + 1, 0.0);
  for (std::size_t i = 1; i < m; ++i) v[i] = stopAfter[i - 1] ? 0.0 : std::min(cap[i - 1], cap[i]);
  v[0] = v[m] = 0.0;
  for (std::size_t i = 0; i < m; ++i) v[i + 1] = std::min(v[i + 1], std::sqrt(v[i] * v[i] + 2 * a * ds[i]));
  for (std::size_t i = m; i-- > 0;) v[i] = std::min(v[i], std::sqrt(v[i + 1] * v[i + 1] + 2 * a * ds[i]));
  // Within a cell the speed is at most the cap; time of a cell from the exact constant-acceleration
  // motion between its node speeds, or cruising at the cap in the middle.
  double T = 0.0;
  for (std::size_t i = 0; i < m; ++i) {
    const double peak = std::min(cap[i], std::sqrt(0.5 * (v[i] * v[i] + v[i + 1] * v[i + 1]) + a * ds[i]));
    const double sa = (peak * peak - v[i] * v[i]) / (2 * a), sd = (peak * peak - v[i + 1] * v[i + 1]) / (2 * a);
    T += (peak - v[i]) / a + (peak - v[i + 1]) / a + std::max(0.0, ds[i] - sa - sd) / peak;
  }
  return T;
}

}  // namespace

TEST(TimeParameterization, StraightLinesTakeTheAnalyticTrapezoidOrTriangle) {
  const SpeedLimits l = limits(0.8, 0.5, 0.3);
  for (double L : {0.1, 0.5, 1.28, 1.3, 3.0, 25.0}) {
    const Eigen::Vector2d dir(std::cos(0.7), std::sin(0.7));
    // Two points, and the same line through many collinear points (a grid path's straight run).
    std::vector<Eigen::Vector2d> many;
    for (int i = 0; i <= 20; ++i) many.push_back((L * i / 20.0) * dir);
    for (const auto& pts : {std::vector<Eigen::Vector2d>{Eigen::Vector2d::Zero(), L * dir}, many}) {
      const TimeParameterization tp(pts, l);
      EXPECT_NEAR(tp.duration(), straightLineTime(L, 0.8, 0.5), 1e-12) << "L = " << L;
      EXPECT_NEAR(tp.length(), L, 1e-12);
      const auto end = tp.sample(tp.duration());
      EXPECT_NEAR(end.x, L * dir.x(), 1e-9);
      EXPECT_NEAR(end.y, L * dir.y(), 1e-9);
      EXPECT_NEAR(end.yaw, 0.7, 1e-12);
    }
  }
}

TEST(TimeParameterization, RandomPolylinesRespectEveryLimitAndAreConsistent) {
  std::mt19937 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    const auto pts = randomPolyline(rng, 2 + trial % 9);
    const SpeedLimits l = limits(0.3 + 0.1 * (trial % 7), 0.2 + 0.3 * (trial % 3), 0.1 + 0.2 * (trial % 4),
                                 trial % 2 ? 0.7 : 0.0);
    TimeParameterizationOptions opt;
    opt.max_corner_deviation = 0.01 + 0.05 * (trial % 5);
    const TimeParameterization tp(pts, l, opt);
    const double T = tp.duration();
    ASSERT_GT(T, 0.0);
    const auto s0 = tp.sample(0.0), s1 = tp.sample(T);
    EXPECT_EQ(s0.vx, 0.0);
    EXPECT_EQ(s0.vy, 0.0);
    EXPECT_NEAR(std::hypot(s1.vx, s1.vy), 0.0, 1e-9);
    EXPECT_NEAR(s0.x, pts.front().x(), 1e-12);
    EXPECT_NEAR(s1.x, pts.back().x(), 1e-9);
    EXPECT_NEAR(s1.y, pts.back().y(), 1e-9);

    const auto switches = switchTimes(tp);
    const double h = 1e-5;
    const double aBound = std::hypot(l.max_acceleration, l.max_lateral_acceleration);
    for (int k = 1; k < 2000; ++k) {
      const double t = T * k / 2000.0;
      const auto s = tp.sample(t);
      const Eigen::Vector2d v(s.vx, s.vy), a(s.ax, s.ay);
      const double speed = v.norm();
      ASSERT_LE(speed, l.max_speed * (1 + 1e-12));
      // Tangential and centripetal parts (heading = tangent).
      const Eigen::Vector2d tangent(std::cos(s.yaw), std::sin(s.yaw)), normal(-tangent.y(), tangent.x());
      ASSERT_LE(std::abs(a.dot(tangent)), l.max_acceleration * (1 + 1e-9));
      ASSERT_LE(std::abs(a.dot(normal)), l.max_lateral_acceleration * (1 + 1e-9));
      if (l.max_yaw_rate > 0.0) {
        ASSERT_LE(std::abs(s.wz), l.max_yaw_rate * (1 + 1e-9));
      }
      if (speed > 1e-9) {
        EXPECT_NEAR(v.dot(normal), 0.0, 1e-9 * speed);
      }
      // Position and velocity, velocity and acceleration, yaw and yaw rate: central differences.
      if (t - h < 0.0 || t + h > T) continue;
      const auto sm = tp.sample(t - h), sp = tp.sample(t + h);
      // |(p(t+h) - p(t-h))/2h - v(t)| <= h max|a| because v is Lipschitz with constant max|a|.
      EXPECT_NEAR((sp.x - sm.x) / (2 * h), s.vx, h * aBound * 1.01 + 1e-9);
      EXPECT_NEAR((sp.y - sm.y) / (2 * h), s.vy, h * aBound * 1.01 + 1e-9);
      bool nearSwitch = false;
      for (double ts : switches) nearSwitch |= std::abs(ts - t) < 2 * h;
      if (nearSwitch) continue;
      EXPECT_NEAR((sp.vx - sm.vx) / (2 * h), s.ax, 1e-4) << "trial " << trial << " t " << t;
      EXPECT_NEAR((sp.vy - sm.vy) / (2 * h), s.ay, 1e-4) << "trial " << trial << " t " << t;
      if (speed > 1e-6) {
        EXPECT_NEAR(std::remainder(sp.yaw - sm.yaw, 2 * kPi) / (2 * h), s.wz, 1e-4);
      }
      // The blended path stays within max_corner_deviation of the polyline.
      EXPECT_LE(distanceToPolyline({s.x, s.y}, pts), opt.max_corner_deviation + 1e-9);
    }
    // Time-optimal for the blended geometry: agrees with a brute-force profile on a fine grid.
    EXPECT_NEAR(T, bruteForceDuration(tp, l.max_acceleration), 1e-9 * T) << "trial " << trial;

    const Trajectory traj = tp.trajectory();
    ASSERT_GE(traj.size(), 2u);
    EXPECT_EQ(traj.front().t, 0.0);
    EXPECT_DOUBLE_EQ(traj.back().t, T);
    for (std::size_t i = 1; i < traj.size(); ++i) {
      ASSERT_GT(traj.samples()[i].t, traj.samples()[i - 1].t);
      ASSERT_LE(traj.samples()[i].t - traj.samples()[i - 1].t, opt.sample_period + 1e-12);
    }
  }
}

TEST(TimeParameterization, GridStaircaseStaysInsideItsCells) {
  // An 8-connected cell path: E, NE, E, NE, N, N, NW, W (cell centres, 0.05 m cells).
  const double res = 0.05;
  std::vector<std::pair<int, int>> cells{{0, 0}};
  for (auto [dx, dy] : std::vector<std::pair<int, int>>{{1, 0}, {1, 1}, {1, 0}, {1, 1}, {0, 1}, {0, 1}, {-1, 1}, {-1, 0}})
    cells.emplace_back(cells.back().first + dx, cells.back().second + dy);
  std::vector<Eigen::Vector2d> pts;
  for (auto [cx, cy] : cells) pts.emplace_back((cx + 0.5) * res, (cy + 0.5) * res);
  TimeParameterizationOptions opt;
  opt.max_corner_deviation = 1.0;  // only the half-segment rule limits the blends
  const TimeParameterization tp(pts, limits(0.75, 1.0, 0.17, 0.7), opt);
  for (int k = 0; k <= 5000; ++k) {
    const auto s = tp.sample(tp.duration() * k / 5000.0);
    bool inside = false;
    for (auto [cx, cy] : cells)
      inside |= s.x >= cx * res - 1e-12 && s.x <= (cx + 1) * res + 1e-12 && s.y >= cy * res - 1e-12 &&
                s.y <= (cy + 1) * res + 1e-12;
    ASSERT_TRUE(inside) << "sample " << k << " at " << s.x << ", " << s.y;
  }
}

TEST(TimeParameterization, SharpCornersAndReversalsStop) {
  const SpeedLimits l = limits(1.0, 0.5, 0.5);
  TimeParameterizationOptions stopEverywhere;
  stopEverywhere.max_corner_deviation = 0.0;
  const TimeParameterization corner({{0, 0}, {3, 0}, {3, 2}}, l, stopEverywhere);
  EXPECT_NEAR(corner.duration(), straightLineTime(3, 1, 0.5) + straightLineTime(2, 1, 0.5), 1e-12);
  const TimeParameterization reversal({{0, 0}, {3, 0}, {1, 0}}, l);  // blends cannot help here
  EXPECT_NEAR(reversal.duration(), straightLineTime(3, 1, 0.5) + straightLineTime(2, 1, 0.5), 1e-12);
  const auto mid = reversal.sample(straightLineTime(3, 1, 0.5));
  EXPECT_NEAR(mid.x, 3.0, 1e-12);
  EXPECT_NEAR(std::hypot(mid.vx, mid.vy), 0.0, 1e-12);
  // A blended corner is faster than stopping, and slower than the straight distance alone.
  const TimeParameterization blended({{0, 0}, {3, 0}, {3, 2}}, l);
  EXPECT_LT(blended.duration(), corner.duration());
  EXPECT_GT(blended.duration(), straightLineTime(5, 1, 0.5) - 1e-9);
}

TEST(TimeParameterization, ArcSpeedCapsAreTheLateralAndYawRateLimits) {
  // 90-degree corner, deviation 0.1: r = 0.1 / (sqrt(2) - 1).
  TimeParameterizationOptions opt;
  opt.max_corner_deviation = 0.1;
  const TimeParameterization tp({{0, 0}, {5, 0}, {5, 5}}, limits(2.0, 1.0, 0.3, 0.5), opt);
  ASSERT_EQ(tp.pieces().size(), 3u);
  const auto& arc = tp.pieces()[1];
  ASSERT_TRUE(arc.arc);
  const double r = 0.1 / (std::sqrt(2.0) - 1.0);
  EXPECT_NEAR(arc.radius, r, 1e-12);
  EXPECT_NEAR(arc.speedCap, std::min(std::sqrt(0.3 * r), 0.5 * r), 1e-12);
  EXPECT_NEAR(arc.length, r * kPi / 2, 1e-12);
  EXPECT_NEAR(tp.length(), 10.0 - 2 * r + r * kPi / 2, 1e-12);
}

TEST(TimeParameterization, BadInputIsAnInputError) {
  EXPECT_THROW(TimeParameterization({{0, 0}, {1, 0}}, limits(0.0, 1, 1)), InputError);
  EXPECT_THROW(TimeParameterization({{0, 0}, {1, 0}}, limits(1, -1, 1)), InputError);
  EXPECT_THROW(TimeParameterization({{0, 0}, {1, 0}}, limits(1, 1, NAN)), InputError);
  EXPECT_THROW(TimeParameterization({{0, 0}, {1, 0}}, limits(1, 1, 1, -1)), InputError);
  EXPECT_THROW(TimeParameterization({{0, 0}, {NAN, 0}}, limits(1, 1, 1)), InputError);
  EXPECT_THROW(TimeParameterization({}, limits(1, 1, 1)), InputError);
  TimeParameterizationOptions opt;
  opt.sample_period = 0.0;
  EXPECT_THROW(TimeParameterization({{0, 0}, {1, 0}}, limits(1, 1, 1), opt), InputError);
  try {
    TimeParameterization({{0, 0}, {1, 0}}, limits(1, 0, 1));
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_acceleration"), std::string::npos) << e.what();
  }
  // One point (or duplicates only): a single resting sample.
  const TimeParameterization still({{2, 3}, {2, 3}}, limits(1, 1, 1));
  EXPECT_EQ(still.duration(), 0.0);
  const Trajectory t = still.trajectory();
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t.front().x, 2.0);
  EXPECT_EQ(t.front().y, 3.0);
}

TEST(TimeParameterization, GeometricPathsAndRobotLimits) {
  auto space = std::make_shared<ompl::base::SE2StateSpace>();
  ompl::base::RealVectorBounds b(2);
  b.setLow(-10);
  b.setHigh(10);
  space->setBounds(b);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setup();
  ompl::geometric::PathGeometric path(si);
  ompl::base::ScopedState<ompl::base::SE2StateSpace> s(space);
  s->setXY(1, 1);
  s->setYaw(2.0);
  path.append(s.get());
  s->setXY(4, 5);
  path.append(s.get());
  const auto pts = planarPoints(path);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_EQ(pts[1], Eigen::Vector2d(4, 5));

  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const SpeedLimits l = SpeedLimits::fromRobot(robot);
  EXPECT_EQ(l.max_speed, 0.75);
  EXPECT_EQ(l.max_acceleration, 1.0);
  EXPECT_EQ(l.max_lateral_acceleration, 0.17);
  EXPECT_EQ(l.max_yaw_rate, 0.7);
  EXPECT_EQ(SpeedLimits::fromRobot(robot, false).max_yaw_rate, 0.0);
  const Trajectory traj = timeParameterize(path, l);
  EXPECT_NEAR(traj.duration(), straightLineTime(5.0, 0.75, 1.0), 1e-12);
  EXPECT_NEAR(traj.length(), 5.0, 1e-9);
}

namespace {

/// An 8-connected cell path of \p n random moves (cell centres of \p res), as grid A* returns.
std::vector<Eigen::Vector2d> randomStaircase(std::mt19937& rng, int n, double res) {
  std::uniform_int_distribution<int> turn(-1, 1);
  std::uniform_int_distribution<int> first(0, 7);
  int dir = first(rng);
  std::vector<Eigen::Vector2d> pts{{0.0, 0.0}};
  for (int i = 0; i < n; ++i) {
    if (i % 3 == 0) dir = (dir + 8 + turn(rng)) % 8;
    const double a = dir * kPi / 4;
    pts.push_back(pts.back() + res * Eigen::Vector2d(std::round(std::cos(a)), std::round(std::sin(a))));
  }
  return pts;
}

/// World-frame velocity of a sample.
Eigen::Vector2d velocityOf(const TrajectorySample& s) { return {s.vx, s.vy}; }

}  // namespace

TEST(TimeParameterization, TimingModelNames) {
  EXPECT_EQ(parseTimingModel("isotropic", "src"), TimingModel::Isotropic);
  EXPECT_EQ(parseTimingModel("omni", "src"), TimingModel::Omni);
  EXPECT_STREQ(toString(TimingModel::Isotropic), "isotropic");
  EXPECT_STREQ(toString(TimingModel::Omni), "omni");
  try {
    parseTimingModel("diff", "robot.yaml", "planner.params.model");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* part : {"robot.yaml", "planner.params.model", "diff"})
      EXPECT_NE(what.find(part), std::string::npos) << what;
  }
  SpeedLimits l = limits(1, 1, 1);
  l.max_axis_acceleration = -0.5;
  EXPECT_THROW(l.validate(), InputError);
  l.max_axis_acceleration = NAN;
  EXPECT_THROW(l.validate(), InputError);

  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const SpeedLimits iso = SpeedLimits::forModel(robot, TimingModel::Isotropic);
  EXPECT_EQ(iso.max_speed, robot.max_vel_x);
  EXPECT_EQ(iso.max_axis_acceleration, robot.acc_lim_x);
  EXPECT_EQ(iso.max_yaw_rate, 0.0);
  const SpeedLimits omni = SpeedLimits::forModel(robot, TimingModel::Omni);
  EXPECT_EQ(omni.max_axis_acceleration, 0.0);
  EXPECT_EQ(omni.max_acceleration, robot.acc_lim_x);
  EXPECT_EQ(omni.max_lateral_acceleration, robot.acc_lim_y);
  EXPECT_EQ(omni.max_yaw_rate, robot.max_vel_theta);
}

TEST(TimeParameterization, IsotropicStraightLinesAccelerateAtTheBoxLimitOfTheirDirection) {
  // A straight line at angle theta may accelerate until its larger world axis reaches the bound:
  // a = A / max(|cos theta|, |sin theta|), from A on an axis to sqrt(2) A on a diagonal.
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const SpeedLimits iso = SpeedLimits::isotropic(robot);
  const double A = robot.acc_lim_x, v = robot.max_vel_x;
  for (double theta : {0.0, 0.3, kPi / 4, 1.0, kPi / 2, 2.5, -2.0}) {
    for (double L : {0.1, 0.4, 5.0}) {
      const Eigen::Vector2d d(std::cos(theta), std::sin(theta));
      const TimeParameterization tp({{1.0, 2.0}, Eigen::Vector2d(1.0, 2.0) + L * d}, iso);
      const double a = A / std::max(std::abs(d.x()), std::abs(d.y()));
      EXPECT_NEAR(tp.duration(), straightLineTime(L, v, a), 1e-12) << theta << " " << L;
    }
  }
  // The old disc model (acc_lim_x / sqrt(2) in every direction) along the x axis: slower.
  const TimeParameterization axis({{0, 0}, {5, 0}}, iso);
  EXPECT_NEAR(axis.duration(), 5.0 / 0.75 + 0.75 / 1.0, 1e-12);
  EXPECT_LT(axis.duration(), straightLineTime(5.0, 0.75, 1.0 / std::sqrt(2.0)));
}

TEST(TimeParameterization, IsotropicTimingStaysInTheWorldAxisBoxOnRandomPaths) {
  // Random polylines and grid staircases under the isotropic model with random bounds. The
  // acceleration is taken from central differences of the sampled velocity (not from the samples'
  // own ax, ay): a difference quotient is a mean of the acceleration over [t - h, t + h], so it lies in
  // the (convex) box whenever the acceleration does, across phase switches too.
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> speed(0.3, 1.5), accel(0.2, 2.0);
  for (int trial = 0; trial < 60; ++trial) {
    const auto pts = trial % 2 ? randomStaircase(rng, 10 + trial, 0.05 * (1 + trial % 3)) : randomPolyline(rng, 2 + trial % 9);
    SpeedLimits l;
    l.max_speed = speed(rng);
    l.max_axis_acceleration = accel(rng);
    l.max_acceleration = l.max_lateral_acceleration = std::sqrt(2.0) * l.max_axis_acceleration;
    TimeParameterizationOptions opt;
    opt.max_corner_deviation = 0.01 + 0.05 * (trial % 5);
    const TimeParameterization tp(pts, l, opt);
    const double T = tp.duration();
    ASSERT_GT(T, 0.0);
    const double h = 1e-4;
    double largestAxis = 0.0;
    for (int k = 0; k <= 4000; ++k) {
      const double t = std::clamp(T * k / 4000.0, h, T - h);
      const auto s = tp.sample(t);
      ASSERT_LE(velocityOf(s).norm(), l.max_speed * (1 + 1e-12)) << "trial " << trial;
      const Eigen::Vector2d a = (velocityOf(tp.sample(t + h)) - velocityOf(tp.sample(t - h))) / (2 * h);
      ASSERT_LE(a.cwiseAbs().maxCoeff(), l.max_axis_acceleration * (1 + 1e-6)) << "trial " << trial << " t " << t;
      ASSERT_LE(std::max(std::abs(s.ax), std::abs(s.ay)), l.max_axis_acceleration * (1 + 1e-9));
      largestAxis = std::max(largestAxis, a.cwiseAbs().maxCoeff());
    }
    // The bound is used, not just respected (every path starts by accelerating along a line).
    EXPECT_GT(largestAxis, 0.99 * l.max_axis_acceleration) << "trial " << trial;
    // Never slower than the disc inscribed in the box (acc / sqrt(2) tangential and lateral), the
    // limits the benchmark used before the box: every piece's limits are at least those.
    SpeedLimits disc = l;
    disc.max_axis_acceleration = 0.0;
    disc.max_acceleration = disc.max_lateral_acceleration = l.max_axis_acceleration / std::sqrt(2.0);
    EXPECT_LE(T, TimeParameterization(pts, disc, opt).duration() * (1 + 1e-12)) << "trial " << trial;
  }
}

TEST(TimeParameterization, OmniTimingKeepsTheRobotFrameLimitsOnRandomPaths) {
  // The robot faces along the path: in its own frame (yaw of the sample) the velocity is forward
  // only, the acceleration's x part (tangential) within acc_lim_x and its y part (centripetal)
  // within acc_lim_y, the yaw rate within max_vel_theta. Checked with central differences of the
  // sampled velocity and yaw, rotated into the robot frame.
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const SpeedLimits omni = SpeedLimits::forModel(robot, TimingModel::Omni);
  std::mt19937 rng(78);
  for (int trial = 0; trial < 40; ++trial) {
    const auto pts = trial % 2 ? randomStaircase(rng, 10 + trial, 0.05) : randomPolyline(rng, 2 + trial % 9);
    const TimeParameterization tp(pts, omni);
    const double T = tp.duration();
    const double h = 1e-4;
    for (int k = 0; k <= 4000; ++k) {
      const double t = std::clamp(T * k / 4000.0, h, T - h);
      const auto s = tp.sample(t), sm = tp.sample(t - h), sp = tp.sample(t + h);
      const Eigen::Vector2d fwd(std::cos(s.yaw), std::sin(s.yaw)), left(-fwd.y(), fwd.x());
      const Eigen::Vector2d v = velocityOf(s);
      ASSERT_LE(v.dot(fwd), robot.max_vel_x * (1 + 1e-12));
      ASSERT_GE(v.dot(fwd), -1e-12);
      ASSERT_NEAR(v.dot(left), 0.0, 1e-9);
      const Eigen::Vector2d a = (velocityOf(sp) - velocityOf(sm)) / (2 * h);
      // The heading turns by at most max_vel_theta * h over the quotient's window.
      const double slack = 1e-6 + robot.max_vel_x * robot.max_vel_theta * h;
      ASSERT_LE(std::abs(a.dot(fwd)), robot.acc_lim_x * (1 + 1e-6) + slack) << "trial " << trial << " t " << t;
      ASSERT_LE(std::abs(a.dot(left)), robot.acc_lim_y * (1 + 1e-6) + slack) << "trial " << trial << " t " << t;
      if (v.norm() > 1e-6 && sm.t > 0.0 && sp.t < T) {
        // Reversals (a stop and a heading flip) are the one place the yaw jumps.
        const double w = std::remainder(sp.yaw - sm.yaw, 2 * kPi) / (2 * h);
        ASSERT_LE(std::abs(w), robot.max_vel_theta * (1 + 1e-6)) << "trial " << trial << " t " << t;
      }
    }
  }
}
