// Each TEB residual functor against hand-computed values and its autodiff Jacobian against central
// finite differences (ceres::NumericDiffCostFunction on the same functor).

#include "TebTestSupport.h"

#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/optimization/residuals/AccelerationResidual.h"
#include "kinonav/optimization/residuals/DiffDriveKinematicsResidual.h"
#include "kinonav/optimization/residuals/MotionPreferenceResidual.h"
#include "kinonav/optimization/residuals/ObstacleResidual.h"
#include "kinonav/optimization/residuals/PathAttractionResidual.h"
#include "kinonav/optimization/residuals/PoseTermsResidual.h"
#include "kinonav/optimization/residuals/SegmentTermsResidual.h"
#include "kinonav/optimization/residuals/Penalties.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"
#include "kinonav/optimization/residuals/TimeResidual.h"
#include "kinonav/optimization/residuals/VelocityResidual.h"
#include "kinonav/optimization/residuals/YawChangeResidual.h"

#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <array>
#include <memory>

namespace kinonav::test {
namespace {

using namespace kinonav::residuals;

// Evaluates a functor's residuals with doubles.
template <int kResiduals, int... kBlocks, typename Functor>
std::array<double, kResiduals> evaluate(const Functor& f, const std::vector<std::vector<double>>& params) {
  ceres::AutoDiffCostFunction<Functor, kResiduals, kBlocks...> cost(new Functor(f));
  std::vector<const double*> ptrs;
  for (const auto& p : params) ptrs.push_back(p.data());
  std::array<double, kResiduals> r{};
  EXPECT_TRUE(cost.Evaluate(ptrs.data(), r.data(), nullptr));
  return r;
}

// Autodiff Jacobians against central differences; returns the largest absolute difference.
template <int kResiduals, int... kBlocks, typename Functor>
double jacobianError(const Functor& f, const std::vector<std::vector<double>>& params) {
  ceres::AutoDiffCostFunction<Functor, kResiduals, kBlocks...> autodiff(new Functor(f));
  ceres::NumericDiffOptions options;
  options.relative_step_size = 1e-7;
  ceres::NumericDiffCostFunction<Functor, ceres::CENTRAL, kResiduals, kBlocks...> numeric(
      new Functor(f), ceres::TAKE_OWNERSHIP, kResiduals, options);
  std::vector<const double*> ptrs;
  for (const auto& p : params) ptrs.push_back(p.data());
  const std::vector<int> sizes = {kBlocks...};
  std::vector<std::vector<double>> ja, jn;
  std::vector<double*> pa, pn;
  for (int s : sizes) {
    ja.emplace_back(static_cast<std::size_t>(kResiduals * s));
    jn.emplace_back(static_cast<std::size_t>(kResiduals * s));
  }
  for (std::size_t b = 0; b < sizes.size(); ++b) pa.push_back(ja[b].data()), pn.push_back(jn[b].data());
  std::array<double, kResiduals> ra{}, rn{};
  EXPECT_TRUE(autodiff.Evaluate(ptrs.data(), ra.data(), pa.data()));
  EXPECT_TRUE(numeric.Evaluate(ptrs.data(), rn.data(), pn.data()));
  double worst = 0.0;
  for (std::size_t b = 0; b < sizes.size(); ++b)
    for (std::size_t k = 0; k < ja[b].size(); ++k) worst = std::max(worst, std::fabs(ja[b][k] - jn[b][k]));
  return worst;
}

std::vector<double> randomPose(std::mt19937& rng, double spread = 1.0) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), 3.0 * u(rng)};
}
std::vector<double> randomInterval(std::mt19937& rng) { return {std::uniform_real_distribution<double>(0.1, 0.6)(rng)}; }

TEST(Residuals, PenaltiesAreHingesThatNeverInvert) {
  EXPECT_DOUBLE_EQ(penaltyInterval(0.8, 0.1, 0.75, 0.05), 0.8 - 0.70);
  EXPECT_DOUBLE_EQ(penaltyInterval(-0.2, 0.1, 0.75, 0.05), 0.15);
  EXPECT_DOUBLE_EQ(penaltyInterval(0.3, 0.1, 0.75, 0.05), 0.0);
  // A bound below the margin shrinks to zero, not below: standing still is never penalised.
  EXPECT_DOUBLE_EQ(penaltySymmetric(0.0, 0.03, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(penaltySymmetric(0.01, 0.03, 0.05), 0.01);
  EXPECT_DOUBLE_EQ(penaltySymmetric(-0.01, 0.03, 0.05), 0.01);
  EXPECT_DOUBLE_EQ(penaltyAbove(0.0, 0.02, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(penaltyBelow(0.05, 0.1, 0.01), 0.06);
  EXPECT_DOUBLE_EQ(penaltyBelow(0.2, 0.1, 0.01), 0.0);
}

TEST(Residuals, SegmentVelocityUsesTheMeanHeading) {
  const double a[3] = {0, 0, 0}, b[3] = {1.0, 0.5, 0.2};
  const auto v = segmentVelocity(a, b, 2.0);
  const double c = std::cos(0.1), s = std::sin(0.1);
  EXPECT_NEAR(v.vx, (c * 1.0 + s * 0.5) / 2.0, 1e-15);
  EXPECT_NEAR(v.vy, (-s * 1.0 + c * 0.5) / 2.0, 1e-15);
  EXPECT_NEAR(v.omega, 0.1, 1e-15);
  // A forward arc (chord along the mean heading) has no lateral speed.
  const double arcEnd[3] = {std::cos(0.15) * 0.3, std::sin(0.15) * 0.3, 0.3};
  EXPECT_NEAR(segmentVelocity(a, arcEnd, 1.0).vy, 0.0, 1e-15);
}

TEST(Residuals, VelocityHandValuesAndJacobian) {
  VelocityBounds b;
  b.max_vel_x = 0.5, b.max_vel_x_backwards = 0.1, b.max_vel_y = 0.15, b.max_vel_theta = 0.05, b.max_vel_trans = 0.5;
  b.sqrt_weight_x = 2.0, b.sqrt_weight_y = 3.0, b.sqrt_weight_theta = 4.0, b.sqrt_weight_trans = 5.0;
  const VelocityResidual f(b);
  const auto r = evaluate<4, 3, 3, 1>(f, {{0, 0, 0}, {1.0, 0.5, 0.2}, {2.0}});
  const double c = std::cos(0.1), s = std::sin(0.1);
  const double vx = (c + 0.5 * s) / 2, vy = (-s + 0.5 * c) / 2;
  EXPECT_NEAR(r[0], 2.0 * (vx - 0.5), 1e-12);
  EXPECT_NEAR(r[1], 3.0 * (vy - 0.15), 1e-12);
  EXPECT_NEAR(r[2], 4.0 * (0.1 - 0.05), 1e-12);
  EXPECT_NEAR(r[3], 5.0 * (std::hypot(vx, vy) - 0.5), 1e-12);
  // Backwards beyond the backward limit; inside every limit all residuals vanish.
  const auto back = evaluate<4, 3, 3, 1>(f, {{0, 0, 0}, {-0.4, 0, 0}, {1.0}});
  EXPECT_NEAR(back[0], 2.0 * 0.3, 1e-12);
  const auto inside = evaluate<4, 3, 3, 1>(f, {{0, 0, 0}, {0.2, 0.05, 0.01}, {1.0}});
  for (double v : inside) EXPECT_EQ(v, 0.0);
  std::mt19937 rng(1);
  for (int k = 0; k < 50; ++k)
    EXPECT_LT((jacobianError<4, 3, 3, 1>(f, {randomPose(rng, 0.3), randomPose(rng, 0.3), randomInterval(rng)})), 1e-5);
}

TEST(Residuals, AccelerationHandValuesAndJacobian) {
  AccelerationBounds b;
  b.acc_lim_x = 0.5, b.acc_lim_y = 0.2, b.acc_lim_theta = 0.3;
  const AccelerationResidual f(b);
  // Straight line along x: 0.1 m in 0.5 s, then 0.4 m in 0.5 s -> (0.8 - 0.2) / 0.5 = 1.2 m/s^2.
  const auto r = evaluate<3, 3, 3, 3, 1, 1>(f, {{0, 0, 0}, {0.1, 0, 0}, {0.5, 0, 0}, {0.5}, {0.5}});
  EXPECT_NEAR(r[0], 1.2 - 0.5, 1e-12);
  EXPECT_NEAR(r[1], 0.0, 1e-12);
  EXPECT_NEAR(r[2], 0.0, 1e-12);
  // From rest: 0.1 m in 0.5 s has velocity 0.2 at t = 0.25 -> 0.8 m/s^2.
  const AccelerationStartResidual start(b, BoundaryVelocity{0, 0, 0});
  EXPECT_NEAR((evaluate<3, 3, 3, 1>(start, {{0, 0, 0}, {0.1, 0, 0}, {0.5}})[0]), 0.8 - 0.5, 1e-12);
  // Into a stop: the same segment decelerating to zero.
  const AccelerationGoalResidual goal(b, BoundaryVelocity{0, 0, 0});
  EXPECT_NEAR((evaluate<3, 3, 3, 1>(goal, {{0, 0, 0}, {0.1, 0, 0}, {0.5}})[0]), 0.8 - 0.5, 1e-12);
  // Rotation from a measured yaw rate 0.5 to 0.1 rad/s over half of 0.5 s: 1.6 rad/s^2.
  const AccelerationStartResidual turning(b, BoundaryVelocity{0, 0, 0.5});
  EXPECT_NEAR((evaluate<3, 3, 3, 1>(turning, {{0, 0, 0}, {0, 0, 0.05}, {0.5}})[2]), 1.6 - 0.3, 1e-12);
  std::mt19937 rng(2);
  for (int k = 0; k < 50; ++k) {
    EXPECT_LT((jacobianError<3, 3, 3, 3, 1, 1>(f, {randomPose(rng, 0.3), randomPose(rng, 0.3), randomPose(rng, 0.3),
                                                   randomInterval(rng), randomInterval(rng)})),
              1e-4);
    EXPECT_LT((jacobianError<3, 3, 3, 1>(start, {randomPose(rng, 0.3), randomPose(rng, 0.3), randomInterval(rng)})), 1e-4);
    EXPECT_LT((jacobianError<3, 3, 3, 1>(goal, {randomPose(rng, 0.3), randomPose(rng, 0.3), randomInterval(rng)})), 1e-4);
  }
}

TEST(Residuals, TimeYawMotionAndAttraction) {
  const TimeResidual time(2.0);
  EXPECT_NEAR((evaluate<1, 1>(time, {{0.3}})[0]), std::sqrt(0.6), 1e-15);  // squared: 2 * 0.3
  const YawChangeResidual yaw(0.5);
  EXPECT_NEAR((evaluate<1, 3, 3, 1>(yaw, {{0, 0, 0.1}, {1, 1, 0.4}, {0.25}})[0]), std::sqrt(0.5 / 0.25) * 0.3, 1e-15);
  const MotionPreferenceResidual motion(0.2, 1.5);
  const auto m = evaluate<2, 3, 3, 1>(motion, {{0, 0, 0}, {0.2, 0.1, 0}, {0.5}});
  EXPECT_NEAR(m[0], std::sqrt(0.2 * 0.5) * 0.4, 1e-15);  // squared: gamma_x vx^2 dT
  EXPECT_NEAR(m[1], std::sqrt(1.5 * 0.5) * 0.2, 1e-15);
  const PathAttractionResidual attraction(1.0, 2.0, 3.0);
  const auto p = evaluate<2, 3>(attraction, {{1.5, 1.0, 0.3}});
  EXPECT_NEAR(p[0], 1.5, 1e-15);
  EXPECT_NEAR(p[1], -3.0, 1e-15);
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    EXPECT_LT((jacobianError<1, 1>(time, {randomInterval(rng)})), 1e-5);
    EXPECT_LT((jacobianError<1, 3, 3, 1>(yaw, {randomPose(rng), randomPose(rng), randomInterval(rng)})), 1e-4);
    EXPECT_LT((jacobianError<2, 3, 3, 1>(motion, {randomPose(rng), randomPose(rng), randomInterval(rng)})), 1e-4);
    EXPECT_LT((jacobianError<2, 3>(attraction, {randomPose(rng)})), 1e-6);
  }
}

TEST(Residuals, DiffDriveKinematics) {
  const DiffDriveKinematicsResidual f(1.0, 1.0);
  // Along the heading: no violation; sideways at heading 0: (1 + 1) * dy.
  EXPECT_NEAR((evaluate<2, 3, 3>(f, {{0, 0, 0.3}, {std::cos(0.3), std::sin(0.3), 0.3}})[0]), 0.0, 1e-15);
  EXPECT_NEAR((evaluate<2, 3, 3>(f, {{0, 0, 0}, {0, 0.2, 0}})[0]), 0.4, 1e-15);
  // A forward arc satisfies it exactly; driving backwards costs the forward-drive term.
  EXPECT_NEAR((evaluate<2, 3, 3>(f, {{0, 0, 0}, {std::cos(0.15) * 0.3, std::sin(0.15) * 0.3, 0.3}})[0]), 0.0, 1e-15);
  EXPECT_NEAR((evaluate<2, 3, 3>(f, {{0, 0, 0}, {-0.2, 0, 0}})[1]), 0.2, 1e-15);
  std::mt19937 rng(4);
  for (int k = 0; k < 50; ++k) EXPECT_LT((jacobianError<2, 3, 3>(f, {randomPose(rng), randomPose(rng)})), 1e-5);
}

TEST(Residuals, ObstacleClearanceOfAFootprintCircle) {
  // A wall filling x >= 2 m.
  OccupancyGrid grid = freeGrid(4.0, 4.0);
  fillBox(grid, 2.0, 0.0, 4.0, 4.0);
  const ObstacleGrid obstacles(grid);
  ObstacleTerm term;
  term.min_obstacle_dist = 0.2, term.inflation_dist = 0.5, term.epsilon = 0.0;
  term.sqrt_weight_obstacle = 10.0, term.sqrt_weight_inflation = 1.0;
  // A circle of radius 0.2 placed 0.3 m ahead of the pose.
  const ObstacleResidual f(&obstacles, 0.3, 0.0, 0.2, term);
  const double pose[3] = {1.2, 2.0, 0.0};
  const double clearance = obstacles.clearance(1.5, 2.0, nullptr) - 0.2;
  const auto r = evaluate<2, 3>(f, {{pose[0], pose[1], pose[2]}});
  EXPECT_NEAR(r[0], 10.0 * std::max(0.0, 0.2 - clearance), 1e-12);
  EXPECT_NEAR(r[1], 1.0 * std::max(0.0, 0.5 - clearance), 1e-12);
  // The wall's face is at x = 2.0 (its first cells are centred at 2.025): 0.5 m from the circle's
  // centre, 0.3 m from its rim.
  EXPECT_NEAR(clearance, 0.3, 0.005);
  // Turned by 90 degrees the circle moves away from the wall.
  const auto turned = evaluate<2, 3>(f, {{1.2, 2.0, M_PI / 2}});
  EXPECT_LT(turned[1], r[1]);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(0.6, 1.6), y(0.8, 3.2), th(-3, 3);
  for (int k = 0; k < 50; ++k) EXPECT_LT((jacobianError<2, 3>(f, {{x(rng), y(rng), th(rng)}})), 1e-4);
}

// Each Create() gives Ceres the functor's residual count and parameter block sizes (the sizes the
// problem's AddResidualBlock calls pass blocks of), and evaluates to the functor's own residuals.
TEST(Residuals, CreateOwnsTheCostFunctionSizes) {
  auto sizes = [](const std::unique_ptr<ceres::CostFunction>& f) { return f->parameter_block_sizes(); };
  const std::vector<int32_t> segment{3, 3, 1}, pose{3};
  VelocityBounds vb;
  AccelerationBounds ab;
  const TimeResidual time(2.0);
  const VelocityResidual velocity(vb);
  const MotionPreferenceResidual motion(1.0, 2.0);
  const YawChangeResidual yaw(0.5);
  const std::unique_ptr<ceres::CostFunction> t(TimeResidual::Create(2.0));
  EXPECT_EQ(t->num_residuals(), TimeResidual::kResiduals);
  EXPECT_EQ(sizes(t), std::vector<int32_t>{1});
  for (ceres::CostFunction* raw : {YawChangeResidual::Create(0.5), MotionPreferenceResidual::Create(1.0, 2.0),
                                   VelocityResidual::Create(vb), SegmentTermsResidual::Create(time, velocity, motion, yaw),
                                   AccelerationStartResidual::Create(ab, {}), AccelerationGoalResidual::Create(ab, {})}) {
    const std::unique_ptr<ceres::CostFunction> f(raw);
    EXPECT_EQ(sizes(f), segment);
  }
  const std::unique_ptr<ceres::CostFunction> segmentTerms(SegmentTermsResidual::Create(time, velocity, motion, yaw));
  EXPECT_EQ(segmentTerms->num_residuals(), SegmentTermsResidual::kResiduals);
  const std::unique_ptr<ceres::CostFunction> acceleration(AccelerationResidual::Create(ab));
  EXPECT_EQ(acceleration->num_residuals(), AccelerationResidual::kResiduals);
  EXPECT_EQ(sizes(acceleration), (std::vector<int32_t>{3, 3, 3, 1, 1}));
  const std::unique_ptr<ceres::CostFunction> diff(DiffDriveKinematicsResidual::Create(1.0, 1.0));
  EXPECT_EQ(diff->num_residuals(), DiffDriveKinematicsResidual::kResiduals);
  EXPECT_EQ(sizes(diff), (std::vector<int32_t>{3, 3}));
  const std::unique_ptr<ceres::CostFunction> attraction(PathAttractionResidual::Create(1.0, 2.0, 3.0));
  EXPECT_EQ(sizes(attraction), pose);

  // The per-pose block: its residual count follows its terms, none at all gives no cost function.
  EXPECT_EQ(PoseTermsResidual::Create(std::nullopt, {}), nullptr);
  const std::unique_ptr<ceres::CostFunction> poseTerms(PoseTermsResidual::Create(PathAttractionResidual(1.0, 2.0, 3.0), {}));
  ASSERT_NE(poseTerms, nullptr);
  EXPECT_EQ(poseTerms->num_residuals(), 2);
  EXPECT_EQ(sizes(poseTerms), pose);
  const std::vector<double> p{0.5, -1.0, 0.2};
  const double* blocks[] = {p.data()};
  double viaCreate[2], direct[2];
  ASSERT_TRUE(poseTerms->Evaluate(blocks, viaCreate, nullptr));
  PathAttractionResidual(1.0, 2.0, 3.0)(p.data(), direct);
  EXPECT_EQ(viaCreate[0], direct[0]);
  EXPECT_EQ(viaCreate[1], direct[1]);
}

}  // namespace
}  // namespace kinonav::test
