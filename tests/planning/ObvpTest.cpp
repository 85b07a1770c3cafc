#include "kinonav/planning/Obvp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

namespace {

using kinonav::obvp;
using kinonav::obvpFreeVelocity;
using Eigen::VectorXd;

/// Brute-force min over T > 0: a fine log-spaced grid, then golden section around every grid
/// local minimum. Independent of the quartic.
std::pair<double, double> bruteForceMinimum(const std::function<double(double)>& J, double lo, double hi) {
  const int N = 6000;
  std::vector<double> T(N), v(N);
  for (int i = 0; i < N; ++i) {
    T[i] = lo * std::pow(hi / lo, static_cast<double>(i) / (N - 1));
    v[i] = J(T[i]);
  }
  double bestJ = std::numeric_limits<double>::infinity(), bestT = 0.0;
  for (int i = 0; i < N; ++i) {
    const bool localMin = (i == 0 || v[i] <= v[i - 1]) && (i == N - 1 || v[i] <= v[i + 1]);
    if (!localMin) continue;
    double a = T[std::max(0, i - 1)], b = T[std::min(N - 1, i + 1)];
    const double g = (std::sqrt(5.0) - 1.0) / 2.0;
    double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = J(x1), f2 = J(x2);
    for (int it = 0; it < 200 && (b - a) > 1e-15 * b; ++it) {
      if (f1 < f2) {
        b = x2; x2 = x1; f2 = f1; x1 = b - g * (b - a); f1 = J(x1);
      } else {
        a = x1; x1 = x2; f1 = f2; x2 = a + g * (b - a); f2 = J(x2);
      }
    }
    const double Tm = 0.5 * (a + b), Jm = std::min({J(Tm), v[i]});
    if (Jm < bestJ) { bestJ = Jm; bestT = Tm; }
  }
  return {bestJ, bestT};
}

/// The textbook expanded fixed-end cost (not the sum-of-squares form the library uses).
double fixedEndCost(const VectorXd& p0, const VectorXd& v0, const VectorXd& p1, const VectorXd& v1, double rho,
                    double T) {
  const VectorXd dp = p1 - p0;
  return 12.0 * dp.squaredNorm() / std::pow(T, 3) - 12.0 * (v0 + v1).dot(dp) / (T * T) +
         4.0 * (v0.squaredNorm() + v0.dot(v1) + v1.squaredNorm()) / T + rho * T;
}

/// Free-end cost by minimising the fixed-end effort over v1 (a quadratic per axis:
/// 4/T (v0^2 + v0 v1 + v1^2) - 12/T^2 v1 dp + ...; its vertex), independent of 3|d|^2/T^3.
double freeEndCostByMinimisingOverV1(const VectorXd& p0, const VectorXd& v0, const VectorXd& p1, double rho,
                                     double T) {
  const VectorXd dp = p1 - p0;
  VectorXd v1(dp.size());
  for (int i = 0; i < dp.size(); ++i) {
    const double a = 4.0 / T, b = 4.0 * v0[i] / T - 12.0 * dp[i] / (T * T);
    v1[i] = -b / (2.0 * a);
  }
  return fixedEndCost(p0, v0, p1, v1, rho, T);
}

/// Effort of a cubic by Simpson's rule on |a(t)|^2 (exact for a quadratic integrand up to rounding).
double numericEffort(const kinonav::ObvpCubic& c) {
  const int N = 200;
  double s = 0.0;
  for (int i = 0; i <= N; ++i) {
    const double t = c.T * i / N;
    const double w = (i == 0 || i == N) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    s += w * c.acceleration(t).squaredNorm();
  }
  return s * c.T / (3.0 * N);
}

struct Case {
  VectorXd p0, v0, p1, v1;
  double rho;
};

Case randomCase(std::mt19937& rng, int dim, int trial) {
  std::uniform_real_distribution<double> pos(-15.0, 15.0), vel(-3.0, 3.0), logRho(-2.0, 2.0);
  Case c;
  c.p0 = VectorXd(dim); c.v0 = VectorXd(dim); c.p1 = VectorXd(dim); c.v1 = VectorXd(dim);
  for (int i = 0; i < dim; ++i) {
    c.p0[i] = pos(rng); c.p1[i] = pos(rng); c.v0[i] = vel(rng); c.v1[i] = vel(rng);
  }
  c.rho = std::pow(10.0, logRho(rng));
  switch (trial % 8) {  // special structure in a share of the cases
    case 1: c.p1 = c.p0; break;                          // dp = 0
    case 2: c.v0.setZero(); break;                       // from rest
    case 3: c.v1.setZero(); break;                       // to rest
    case 4: c.v0.setZero(); c.v1.setZero(); break;       // rest to rest
    case 5: c.v1 = -c.v0; break;                         // v0 + v1 = 0
    case 6: c.p1 = c.p0 + 1e-3 * (c.p1 - c.p0); break;   // very close
    default: break;
  }
  return c;
}

void checkFixedAgainstBruteForce(int dim, int cases, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < cases; ++trial) {
    const Case c = randomCase(rng, dim, trial);
    const auto r = obvp(c.p0, c.v0, c.p1, c.v1, c.rho);
    const auto J = [&](double T) { return fixedEndCost(c.p0, c.v0, c.p1, c.v1, c.rho, T); };
    const auto [bfJ, bfT] = bruteForceMinimum(J, 1e-5, 1e5);
    ASSERT_GT(r.T, 0.0);
    EXPECT_NEAR(r.cost, bfJ, 1e-6 * bfJ) << "dim " << dim << " trial " << trial << " bf T " << bfT << " T " << r.T;
    EXPECT_NEAR(r.cost, J(r.T), 1e-9 * r.cost);  // the cost is J at the reported T
    // The cubic for that T joins the states and its effort + rho T is the cost.
    const auto cubic = kinonav::obvpTrajectory(c.p0, c.v0, c.p1, c.v1, r.T);
    EXPECT_LE((cubic.position(r.T) - c.p1).norm(), 1e-9 * (1.0 + c.p1.norm()));
    EXPECT_LE((cubic.velocity(r.T) - c.v1).norm(), 1e-9 * (1.0 + c.v1.norm()));
    EXPECT_NEAR(cubic.effort() + c.rho * r.T, r.cost, 1e-8 * r.cost);
    EXPECT_NEAR(numericEffort(cubic), cubic.effort(), 1e-8 * (1.0 + cubic.effort()));
  }
}

void checkFreeAgainstBruteForce(int dim, int cases, unsigned seed) {
  std::mt19937 rng(seed);
  for (int trial = 0; trial < cases; ++trial) {
    const Case c = randomCase(rng, dim, trial);
    const auto r = obvpFreeVelocity(c.p0, c.v0, c.p1, c.rho);
    const auto J = [&](double T) { return freeEndCostByMinimisingOverV1(c.p0, c.v0, c.p1, c.rho, T); };
    const auto [bfJ, bfT] = bruteForceMinimum(J, 1e-5, 1e5);
    ASSERT_GT(r.T, 0.0);
    EXPECT_NEAR(r.cost, bfJ, 1e-6 * bfJ) << "dim " << dim << " trial " << trial << " bf T " << bfT;
    // The free-end cubic reaches p1 with u(T) = 0, its cost is the reported one, and it is no
    // worse than the fixed-end optimum for any end velocity (here: v1 of the case).
    const auto cubic = kinonav::obvpFreeVelocityTrajectory(c.p0, c.v0, c.p1, r.T);
    EXPECT_LE((cubic.position(r.T) - c.p1).norm(), 1e-9 * (1.0 + c.p1.norm()));
    EXPECT_LE(cubic.acceleration(r.T).norm(), 1e-9 * (1.0 + cubic.a0.norm()));
    EXPECT_NEAR(cubic.effort() + c.rho * r.T, r.cost, 1e-8 * r.cost);
    EXPECT_LE(r.cost, obvp(c.p0, c.v0, c.p1, c.v1, c.rho).cost * (1 + 1e-12));
    // Its end velocity is the minimiser over v1 at that T.
    const VectorXd v1 = cubic.velocity(r.T);
    EXPECT_NEAR(kinonav::obvpCostAt(c.p0, c.v0, c.p1, v1, c.rho, r.T), r.cost, 1e-8 * r.cost);
  }
}

TEST(Obvp, FixedEndMatchesBruteForce2D) { checkFixedAgainstBruteForce(2, 2500, 1); }
TEST(Obvp, FixedEndMatchesBruteForce3D) { checkFixedAgainstBruteForce(3, 2500, 2); }
TEST(Obvp, FreeEndMatchesBruteForce2D) { checkFreeAgainstBruteForce(2, 1500, 3); }
TEST(Obvp, FreeEndMatchesBruteForce3D) { checkFreeAgainstBruteForce(3, 1500, 4); }

TEST(Obvp, SmallAndLargeRho) {
  std::mt19937 rng(5);
  for (double rho : {1e-8, 1e-6, 1e-4, 1e4, 1e6}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Case c = randomCase(rng, 2, trial);
      const auto r = obvp(c.p0, c.v0, c.p1, c.v1, rho);
      const auto J = [&](double T) { return fixedEndCost(c.p0, c.v0, c.p1, c.v1, rho, T); };
      const auto [bfJ, bfT] = bruteForceMinimum(J, 1e-6, 1e8);
      EXPECT_NEAR(r.cost, bfJ, 1e-6 * bfJ) << "rho " << rho << " trial " << trial;
      const auto rf = obvpFreeVelocity(c.p0, c.v0, c.p1, rho);
      const auto Jf = [&](double T) { return freeEndCostByMinimisingOverV1(c.p0, c.v0, c.p1, rho, T); };
      EXPECT_NEAR(rf.cost, bruteForceMinimum(Jf, 1e-6, 1e8).first, 1e-6 * rf.cost) << "rho " << rho;
    }
  }
}

TEST(Obvp, ClosedFormSpecialCases) {
  const double rho = 2.0;
  const VectorXd z = VectorXd::Zero(2);
  // Rest to rest, distance L: J = 12L^2/T^3 + rho T, minimum at T = (36 L^2/rho)^(1/4).
  VectorXd p1(2); p1 << 3.0, 4.0;  // L = 5
  const double T = std::pow(36.0 * 25.0 / rho, 0.25);
  const auto r = obvp(z, z, p1, z, rho);
  EXPECT_NEAR(r.T, T, 1e-12 * T);
  EXPECT_NEAR(r.cost, 12.0 * 25.0 / (T * T * T) + rho * T, 1e-12 * r.cost);
  // Same place, at rest: zero cost in zero time.
  const auto still = obvp(p1, z, p1, z, rho);
  EXPECT_EQ(still.cost, 0.0);
  EXPECT_EQ(still.T, 0.0);
  EXPECT_EQ(obvpFreeVelocity(p1, z, p1, rho).cost, 0.0);
  // Same place, moving: T = 2 sqrt(V/rho).
  VectorXd v(2); v << 1.0, -0.5;
  const auto loop = obvp(p1, v, p1, v, rho);
  const double V = 3.0 * v.squaredNorm();
  EXPECT_NEAR(loop.T, 2.0 * std::sqrt(V / rho), 1e-12);
  EXPECT_NEAR(loop.cost, 4.0 * V / loop.T + rho * loop.T, 1e-12);
  // Free end from the same place: T = sqrt(3/rho)|v0|, J = 2 sqrt(3 rho) |v0|.
  const auto freeLoop = obvpFreeVelocity(p1, v, p1, rho);
  EXPECT_NEAR(freeLoop.T, std::sqrt(3.0 / rho) * v.norm(), 1e-12);
  EXPECT_NEAR(freeLoop.cost, 2.0 * std::sqrt(3.0 * rho) * v.norm(), 1e-12);
  // Coasting already reaches the goal at the right velocity: only the time cost is left.
  VectorXd from(2); from << 0.0, 0.0;
  VectorXd to = from + v * 2.0;
  const auto coast = obvpFreeVelocity(from, v, to, 1e-9);
  EXPECT_NEAR(coast.T, 2.0, 1e-6);
}

TEST(Obvp, RejectsBadInput) {
  const VectorXd z = VectorXd::Zero(2);
  EXPECT_THROW(obvp(z, z, z, z, 0.0), std::invalid_argument);
  EXPECT_THROW(obvp(z, z, z, z, -1.0), std::invalid_argument);
  EXPECT_THROW(obvp(z, z, z, z, std::nan("")), std::invalid_argument);
  EXPECT_THROW(obvp(z, z, VectorXd::Zero(3), z, 1.0), std::invalid_argument);
  EXPECT_THROW(kinonav::obvpTrajectory(z, z, z, z, 0.0), std::invalid_argument);
}

}  // namespace

namespace {

TEST(Obvp, MinimumDurationRestrictsTheSearch) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> frac(0.0, 3.0);
  for (int trial = 0; trial < 800; ++trial) {
    const Case c = randomCase(rng, 2, trial);
    const auto unconstrained = obvp(c.p0, c.v0, c.p1, c.v1, c.rho);
    const double minT = frac(rng) * std::max(unconstrained.T, 0.1);
    const auto r = obvp(c.p0.data(), c.v0.data(), c.p1.data(), c.v1.data(), 2, c.rho, minT);
    EXPECT_GE(r.T, minT);
    const auto J = [&](double T) { return fixedEndCost(c.p0, c.v0, c.p1, c.v1, c.rho, T); };
    const double lo = std::max(minT, 1e-5);
    const double bf = bruteForceMinimum(J, lo, 1e5).first;
    EXPECT_NEAR(r.cost, bf, 1e-6 * bf) << "trial " << trial;
    EXPECT_GE(r.cost, unconstrained.cost * (1 - 1e-12));
    const auto rf = obvpFreeVelocity(c.p0.data(), c.v0.data(), c.p1.data(), 2, c.rho, minT);
    const auto Jf = [&](double T) { return freeEndCostByMinimisingOverV1(c.p0, c.v0, c.p1, c.rho, T); };
    EXPECT_NEAR(rf.cost, bruteForceMinimum(Jf, lo, 1e5).first, 1e-6 * rf.cost) << "trial " << trial;
  }
}

}  // namespace
