#include "kinonav/optimization/BandSolver.h"

#include "kinonav/optimization/BandedMatrix.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <chrono>
#include <cmath>
#include <limits>

namespace kinonav {

namespace {

// One residual block that reads at least one free variable (the band's read at most five
// parameter blocks).
struct Block {
  static constexpr int kMaxBlocks = 8;
  const ceres::CostFunction* cost = nullptr;
  int blocks = 0;
  std::array<const double*, kMaxBlocks> values{};  // the parameter blocks, in the cost function's order
  std::array<int, kMaxBlocks> jacobianOffset{};    // into the Jacobian storage; -1 for a constant block
  // The free columns: variable index, and where column c's row r is: jacobian[base + r * stride].
  int columns = 0;
  std::array<int, 3 * kMaxBlocks> var{}, base{}, stride{};
  int residuals = 0;
  int jacobianSize = 0;
};

// The problem's free variables in band order and its residual blocks; evaluates cost, gradient
// and the normal matrix at the parameters' current values.
class Evaluation {
public:
  explicit Evaluation(const BandProblem& problem) {
    const auto& params = problem.parameters();
    std::vector<int> first(params.size(), -1);
    target_.reserve(3 * params.size());
    lower_.reserve(3 * params.size());
    blocks_.reserve(problem.residuals().size());
    // Variables numbered in the order the residual blocks first read them: consecutive poses and
    // intervals get consecutive numbers, so J^T J is banded.
    for (const auto& r : problem.residuals())
      for (int p : r.parameters) {
        const auto& par = params[static_cast<std::size_t>(p)];
        if (par.freedom == BandProblem::Freedom::Constant || first[static_cast<std::size_t>(p)] >= 0) continue;
        first[static_cast<std::size_t>(p)] = static_cast<int>(target_.size());
        const int components = par.freedom == BandProblem::Freedom::HeadingOnly ? 1 : par.size;
        for (int c = 0; c < components; ++c) {
          const int component = par.freedom == BandProblem::Freedom::HeadingOnly ? 2 : c;
          target_.push_back(par.values + component);
          lower_.push_back(par.bounded && component == 0 ? par.lower : -std::numeric_limits<double>::infinity());
        }
        if (par.freedom == BandProblem::Freedom::HeadingOnly) pinnedSquared_ += par.values[0] * par.values[0] + par.values[1] * par.values[1];
        if (par.bounded) constrained_ = true;
      }
    for (const auto& r : problem.residuals()) {
      Block b;
      b.cost = r.cost.get();
      b.residuals = r.cost->num_residuals();
      if (r.parameters.size() > static_cast<std::size_t>(Block::kMaxBlocks))
        throw std::logic_error("BandSolver: a residual block on more than 8 parameter blocks");
      int lo = std::numeric_limits<int>::max(), hi = -1;
      for (const int p : r.parameters) {
        const auto& par = params[static_cast<std::size_t>(p)];
        const int k = b.blocks++;
        b.values[k] = par.values;
        const int v0 = first[static_cast<std::size_t>(p)];
        b.jacobianOffset[k] = v0 < 0 ? -1 : b.jacobianSize;
        if (v0 < 0) continue;
        const bool headingOnly = par.freedom == BandProblem::Freedom::HeadingOnly;
        for (int c = 0; c < (headingOnly ? 1 : par.size); ++c) {
          if (par.size > 3) throw std::logic_error("BandSolver: a parameter block of more than 3 values");
          b.var[b.columns] = v0 + c;
          b.base[b.columns] = b.jacobianSize + (headingOnly ? 2 : c);
          b.stride[b.columns] = par.size;
          ++b.columns;
          lo = std::min(lo, v0 + c);
          hi = std::max(hi, v0 + c);
        }
        b.jacobianSize += b.residuals * par.size;
      }
      if (b.columns == 0) continue;  // constant: Ceres leaves it out of the solve too
      bandwidth_ = std::max(bandwidth_, hi - lo);
      maxResiduals_ = std::max(maxResiduals_, b.residuals);
      maxJacobian_ = std::max(maxJacobian_, b.jacobianSize);
      maxColumns_ = std::max(maxColumns_, b.columns);
      blocks_.push_back(std::move(b));
    }
    residual_.resize(static_cast<std::size_t>(maxResiduals_));
    jacobian_.resize(static_cast<std::size_t>(maxJacobian_));
    columns_.resize(static_cast<std::size_t>(maxResiduals_) * maxColumns_);
  }

  int variables() const { return static_cast<int>(target_.size()); }
  int bandwidth() const { return bandwidth_; }
  bool constrained() const { return constrained_; }
  double pinnedSquared() const { return pinnedSquared_; }

  Eigen::VectorXd state() const {
    Eigen::VectorXd x(variables());
    for (int v = 0; v < variables(); ++v) x[v] = *target_[static_cast<std::size_t>(v)];
    return x;
  }
  void setState(const Eigen::VectorXd& x) {
    for (int v = 0; v < variables(); ++v) *target_[static_cast<std::size_t>(v)] = x[v];
  }
  /// y = P(x + alpha delta): the bounds dT >= dt_min by projection (Ceres' Plus with bounds).
  void plus(const Eigen::VectorXd& x, double alpha, const Eigen::VectorXd& delta, Eigen::VectorXd& y) const {
    y = x + alpha * delta;
    for (int v = 0; v < variables(); ++v) y[v] = std::max(y[v], lower_[static_cast<std::size_t>(v)]);
  }

  /// 1/2 sum r^2 at the current state; +inf where a residual is not finite, or as soon as the sum
  /// so far exceeds \p limit (the blocks' costs are not negative: the whole sum would too).
  double cost(double limit = std::numeric_limits<double>::infinity()) {
    double total = 0.0;
    for (const Block& b : blocks_) {
      b.cost->Evaluate(b.values.data(), residual_.data(), nullptr);
      double s = 0.0;
      for (int k = 0; k < b.residuals; ++k) s += residual_[static_cast<std::size_t>(k)] * residual_[static_cast<std::size_t>(k)];
      total += 0.5 * s;
      if (total > limit) return std::numeric_limits<double>::infinity();
    }
    return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
  }

  /// Cost, gradient g = J^T r and H = J^T J at the current state; false where not finite.
  bool linearize(double& cost, Eigen::VectorXd& g, BandedMatrix& h) {
    cost = 0.0;
    g.setZero(variables());
    h.setZero();
    std::array<double*, Block::kMaxBlocks> jacobians{};
    for (const Block& b : blocks_) {
      for (int k = 0; k < b.blocks; ++k)
        jacobians[k] = b.jacobianOffset[k] >= 0 ? jacobian_.data() + b.jacobianOffset[k] : nullptr;
      b.cost->Evaluate(b.values.data(), residual_.data(), jacobians.data());
      const int m = b.residuals;
      const int nc = b.columns;
      double s = 0.0;
      for (int k = 0; k < m; ++k) s += residual_[static_cast<std::size_t>(k)] * residual_[static_cast<std::size_t>(k)];
      cost += 0.5 * s;
      // The free columns, column-major (row-major m x size per parameter block in Ceres).
      for (int c = 0; c < nc; ++c) {
        const double* jc = jacobian_.data() + b.base[c];
        for (int row = 0; row < m; ++row) columns_[static_cast<std::size_t>(c * m + row)] = jc[row * b.stride[c]];
      }
      for (int c = 0; c < nc; ++c) {
        const double* jc = columns_.data() + c * m;
        const int vc = b.var[c];
        double gc = 0.0;
        for (int row = 0; row < m; ++row) gc += jc[row] * residual_[static_cast<std::size_t>(row)];
        g[vc] += gc;
        for (int d = 0; d <= c; ++d) {
          const double* jd = columns_.data() + d * m;
          const int vd = b.var[d];
          double hcd = 0.0;
          for (int row = 0; row < m; ++row) hcd += jc[row] * jd[row];
          h.lower(std::max(vc, vd), std::min(vc, vd)) += hcd;
        }
      }
    }
    return std::isfinite(cost) && g.allFinite();
  }

private:
  std::vector<double*> target_;
  std::vector<double> lower_;
  std::vector<Block> blocks_;
  int bandwidth_ = 0, maxResiduals_ = 0, maxJacobian_ = 0, maxColumns_ = 0;
  bool constrained_ = false;
  double pinnedSquared_ = 0.0;  // the pinned positions of heading-only poses (Ceres' ambient |x|)
  std::vector<double> residual_, jacobian_, columns_;
};

}  // namespace

BandSolverSummary solveBand(const BandProblem& problem, const BandSolverOptions& o) {
  using Clock = std::chrono::steady_clock;
  const auto began = Clock::now();
  auto outOfTime = [&] {
    return o.max_time > 0.0 && std::chrono::duration<double>(Clock::now() - began).count() >= o.max_time;
  };
  BandSolverSummary summary;
  Evaluation eval(problem);
  const int n = eval.variables();
  if (n == 0) {
    summary.initial_cost = summary.final_cost = eval.cost();
    return summary;
  }
  Eigen::VectorXd x = eval.state();
  Eigen::VectorXd g(n);
  BandedMatrix h(n, eval.bandwidth()), a(n, eval.bandwidth());
  double cost = 0.0;
  ++summary.jacobian_evaluations;
  if (!eval.linearize(cost, g, h)) {
    summary.initial_cost = summary.final_cost = cost;
    return summary;
  }
  summary.initial_cost = cost;
  // Jacobian column scaling, fixed from the first Jacobian: s_j = 1 / (1 + |J_j|).
  Eigen::VectorXd scale(n), diagonal(n);
  for (int j = 0; j < n; ++j) scale[j] = 1.0 / (1.0 + std::sqrt(h.diagonal(j)));
  Eigen::VectorXd projected(n);
  auto gradientConverged = [&] {  // |x - P(x - g)|_inf <= tolerance
    eval.plus(x, -1.0, g, projected);
    return (x - projected).lpNorm<Eigen::Infinity>() <= o.gradient_tolerance;
  };
  double radius = o.initial_trust_region, decrease = 2.0;
  bool reuseDiagonal = false;
  int invalidInARow = 0;
  auto reject = [&] {
    ++summary.unsuccessful_steps;
    radius /= decrease;
    decrease *= 2.0;
    reuseDiagonal = true;
  };
  summary.converged = gradientConverged();
  Eigen::VectorXd step(n), delta(n), candidate(n), hDelta(n);
  for (int iteration = 0; !summary.converged && iteration < o.max_iterations && radius >= o.min_trust_region &&
                          !outOfTime();
       ++iteration) {
    // (S H S + D / mu) x = -S g, D = clamped diag(S H S); delta = S x.
    if (!reuseDiagonal)
      for (int j = 0; j < n; ++j)
        diagonal[j] = std::clamp(scale[j] * scale[j] * h.diagonal(j), o.min_diagonal, o.max_diagonal);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - eval.bandwidth()); j < i; ++j) a.lower(i, j) = scale[i] * scale[j] * h.lower(i, j);
      a.diagonal(i) = scale[i] * scale[i] * h.diagonal(i) + diagonal[i] / radius;
    }
    bool valid = a.factorize();
    double modelDecrease = 0.0;
    if (valid) {
      step = -scale.cwiseProduct(g);
      a.solve(step);
      delta = scale.cwiseProduct(step);
      // model decrease = -(g . delta + 1/2 delta^T H delta)
      h.multiply(delta, hDelta);
      modelDecrease = -(g.dot(delta) + 0.5 * delta.dot(hDelta));
      valid = delta.allFinite() && modelDecrease > 0.0;
    }
    if (!valid) {
      reject();
      if (++invalidInARow >= o.max_consecutive_invalid_steps) break;
      continue;
    }
    invalidInARow = 0;
    // Projected Armijo line search with bisection (costs only), from the full step.
    // Only the Armijo test reads a rejected point's cost, so its evaluation stops once the sum
    // passes the test's bound (the same decisions, fewer residuals evaluated).
    const double slope = g.dot(delta);
    auto armijoBound = [&](double alpha) { return cost + o.line_search_sufficient_decrease * slope * alpha; };
    const bool lineSearch = eval.constrained() && o.max_line_search_iterations > 0;
    auto phi = [&](double alpha, double limit) {
      eval.plus(x, alpha, delta, candidate);
      eval.setState(candidate);
      ++summary.cost_evaluations;
      return eval.cost(limit);
    };
    double candidateCost = phi(1.0, lineSearch ? armijoBound(1.0) : std::numeric_limits<double>::infinity());
    if (lineSearch) {
      const double deltaMax = delta.lpNorm<Eigen::Infinity>();
      double alpha = 1.0;
      bool found = true;
      for (int it = 0; !(candidateCost <= armijoBound(alpha));) {
        if (++it >= o.max_line_search_iterations || 0.5 * alpha * deltaMax < o.min_line_search_step) {
          found = false;
          break;
        }
        alpha *= 0.5;
        candidateCost = phi(alpha, armijoBound(alpha));
      }
      if (!found) candidateCost = phi(1.0, std::numeric_limits<double>::infinity());  // Ceres keeps the full step
    }
    // Ceres' convergence tests on the candidate (which is then not taken).
    const double xNorm = std::sqrt(x.squaredNorm() + eval.pinnedSquared());
    if ((x - candidate).norm() <= o.parameter_tolerance * (xNorm + o.parameter_tolerance) ||
        std::fabs(cost - candidateCost) <= o.function_tolerance * cost) {
      summary.converged = true;
      break;
    }
    const double rho = (cost - candidateCost) / modelDecrease;
    if (!(rho > o.min_relative_decrease)) {
      reject();
      continue;
    }
    x = candidate;
    eval.setState(x);
    ++summary.jacobian_evaluations;
    if (!eval.linearize(cost, g, h)) break;  // cannot happen after a finite cost
    ++summary.successful_steps;
    radius = std::min(o.max_trust_region, radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * rho - 1.0, 3)));
    decrease = 2.0;
    reuseDiagonal = false;
    summary.converged = gradientConverged();
  }
  eval.setState(x);
  summary.final_cost = cost;
  return summary;
}

}  // namespace kinonav
