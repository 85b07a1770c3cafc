#include "kinonav/planning/DoubleIntegratorShot.h"

#include "kinonav/planning/Obvp.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {
constexpr double kEps = 1e-9;
constexpr unsigned int kMaxDim = 16;
}  // namespace

bool runDoubleIntegratorShot(const DoubleIntegratorShotProblem& pr, const double* from, const double* g,
                             bool freeVelocity, double& piece, const ShotStep& step) {
  const unsigned int n = pr.n;
  const ObvpResult r = freeVelocity ? obvpFreeVelocity(from, from + n, g, n, pr.rho)
                                    : obvp(from, from + n, g, g + n, n, pr.rho);
  if (!(r.T > kEps)) return false;  // already there: the goal test of the node decides
  int K = std::max(1, static_cast<int>(std::ceil(r.T / (0.5 * pr.tau))));
  piece = 0.5 * r.T / K;
  if (pr.step > 0.0) {
    piece = pr.step * std::max(1.0, std::round(piece / pr.step));
    K = std::max(1, static_cast<int>(std::lround(r.T / (2.0 * piece))));
  }
  const double segment = 2.0 * piece, T = K * segment;
  const Eigen::Map<const Eigen::VectorXd> p0(from, n), v0(from + n, n), p1(g, n), v1(g + n, n);
  const ObvpCubic cubic = freeVelocity ? obvpFreeVelocityTrajectory(p0, v0, p1, T) : obvpTrajectory(p0, v0, p1, v1, T);
  const Eigen::VectorXd aStart = cubic.acceleration(0.0), aEnd = cubic.acceleration(T);
  for (unsigned int i = 0; i < n; ++i)
    if (!(aStart[i] >= pr.uLow[i] - kEps && aStart[i] <= pr.uHigh[i] + kEps && aEnd[i] >= pr.uLow[i] - kEps &&
          aEnd[i] <= pr.uHigh[i] + kEps))
      return false;
  double next[2 * kMaxDim], u[kMaxDim];
  for (int k = 0; k < K; ++k)
    for (double frac : {1.0 / 6.0, 5.0 / 6.0}) {
      const Eigen::VectorXd a = cubic.acceleration(k * segment + frac * segment);
      for (unsigned int i = 0; i < n; ++i) u[i] = std::clamp(a[i], pr.uLow[i], pr.uHigh[i]);
      if (!step(u, piece, next)) return false;
    }
  return true;
}

}  // namespace kinonav
