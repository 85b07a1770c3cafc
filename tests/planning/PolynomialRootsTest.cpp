#include "kinonav/planning/PolynomialRoots.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace {

using kinonav::poly::evaluate;
using kinonav::poly::realRootsInInterval;
using kinonav::poly::rootMagnitudeBound;

/// Real roots from the companion matrix's eigenvalues (the textbook method), for comparison.
std::vector<double> companionRealRoots(const std::vector<double>& c) {
  const int n = static_cast<int>(c.size()) - 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) M(i, i - 1) = 1.0;
  for (int i = 0; i < n; ++i) M(i, n - 1) = -c[i] / c[n];
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const auto z = es.eigenvalues()[i];
    if (std::fabs(z.imag()) <= 1e-7 * std::max(1.0, std::abs(z))) out.push_back(z.real());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(PolynomialRoots, KnownRootsOfAProduct) {
  // (x - 1)(x + 2)(x - 3)(x - 0.5) = x^4 - 2.5x^3 - 4x^2 + 8.5x - 3
  const double c[5] = {-3.0, 8.5, -4.0, -2.5, 1.0};
  double r[4];
  const int n = realRootsInInterval(c, 4, -10.0, 10.0, r);
  ASSERT_EQ(n, 4);
  EXPECT_NEAR(r[0], -2.0, 1e-13);
  EXPECT_NEAR(r[1], 0.5, 1e-13);
  EXPECT_NEAR(r[2], 1.0, 1e-13);
  EXPECT_NEAR(r[3], 3.0, 1e-13);
  // Only those in the interval.
  EXPECT_EQ(realRootsInInterval(c, 4, 0.0, 2.0, r), 2);
  EXPECT_NEAR(r[0], 0.5, 1e-13);
}

TEST(PolynomialRoots, DoubleRootAndNoRoots) {
  const double square[3] = {1.0, -2.0, 1.0};  // (x - 1)^2
  double r[2];
  ASSERT_EQ(realRootsInInterval(square, 2, -5.0, 5.0, r), 1);
  EXPECT_NEAR(r[0], 1.0, 1e-12);
  const double none[3] = {1.0, 0.0, 1.0};  // x^2 + 1
  EXPECT_EQ(realRootsInInterval(none, 2, -5.0, 5.0, r), 0);
  const double lowered[3] = {2.0, -4.0, 0.0};  // leading zero: 2 - 4x
  ASSERT_EQ(realRootsInInterval(lowered, 2, -5.0, 5.0, r), 1);
  EXPECT_DOUBLE_EQ(r[0], 0.5);
}

TEST(PolynomialRoots, FujiwaraBoundContainsEveryRoot) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coef(-10.0, 10.0);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<double> c(5);
    for (auto& x : c) x = coef(rng);
    const double bound = rootMagnitudeBound(c.data(), 4);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(4, 4);
    for (int i = 1; i < 4; ++i) M(i, i - 1) = 1.0;
    for (int i = 0; i < 4; ++i) M(i, 3) = -c[i] / c[4];
    const auto ev = Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues();
    for (int i = 0; i < 4; ++i) EXPECT_LE(std::abs(ev[i]), bound * (1 + 1e-12));
  }
}

TEST(PolynomialRoots, AgreesWithCompanionMatrixOnRandomQuartics) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> coef(-10.0, 10.0);
  std::uniform_real_distribution<double> rootDist(-5.0, 5.0);
  int compared = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    std::vector<double> c(5);
    if (trial % 2 == 0) {
      for (auto& x : c) x = coef(rng);
    } else {
      // Built from well-separated real roots so that both methods must find all four.
      double roots[4];
      for (double& x : roots) x = rootDist(rng);
      std::sort(roots, roots + 4);
      if (roots[1] - roots[0] < 1e-2 || roots[2] - roots[1] < 1e-2 || roots[3] - roots[2] < 1e-2) continue;
      c = {1.0};
      for (double x : roots) {
        std::vector<double> next(c.size() + 1, 0.0);
        for (std::size_t i = 0; i < c.size(); ++i) {
          next[i + 1] += c[i];
          next[i] -= x * c[i];
        }
        c = next;
      }
    }
    const auto expected = companionRealRoots(c);
    double r[4];
    const double bound = rootMagnitudeBound(c.data(), 4);
    const int n = realRootsInInterval(c.data(), 4, -bound, bound, r);
    // Skip the rare cases where the companion matrix itself is ambiguous (nearly double roots).
    bool clustered = false;
    for (std::size_t i = 1; i < expected.size(); ++i) clustered |= expected[i] - expected[i - 1] < 1e-4;
    if (clustered) continue;
    ASSERT_EQ(n, static_cast<int>(expected.size())) << "trial " << trial;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(r[i], expected[i], 1e-7 * std::max(1.0, std::fabs(expected[i]))) << "trial " << trial;
      // Residual at rounding level.
      double scale = 0.0;
      for (int k = 0; k <= 4; ++k) scale += std::fabs(c[k]) * std::pow(std::fabs(r[i]), k);
      EXPECT_LE(std::fabs(evaluate(c.data(), 4, r[i])), 1e-12 * scale);
    }
    ++compared;
  }
  EXPECT_GT(compared, 3000);
}

}  // namespace
