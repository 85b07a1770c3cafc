#pragma once
/// \file
/// Levenberg-Marquardt for a BandProblem with the semantics of Ceres' trust-region minimizer as the
/// band uses it (LEVENBERG_MARQUARDT, SPARSE_NORMAL_CHOLESKY, Jacobian column scaling, the bounds
/// dT >= dt_min through the projected Armijo line search with bisection), but with the normal
/// equations assembled directly into a BandedMatrix and solved by a banded Cholesky: the band's
/// J^T J has a bandwidth of about ten variables, so one factorisation is O(n b^2), and the cost
/// functions are evaluated without ceres::Problem's per-block bookkeeping.
///
/// Each step: (S J^T J S + D / mu) x = -S J^T r with S = 1 / (1 + |J_j|) (column scaling, fixed at
/// the start), D = diag(S J^T J S) clamped to [1e-6, 1e32], mu the trust-region radius; delta = S x.
/// The step is shortened by the projected Armijo line search (phi(a) = cost(P(x + a delta)),
/// a halved from 1 while phi(a) > phi(0) + 1e-4 a g.delta) and accepted when the actual decrease
/// is more than 1e-3 of the model's; mu then grows by 1 / max(1/3, 1 - (2 rho - 1)^3), or on a
/// rejection shrinks by 2, 4, 8, ...

#include "kinonav/optimization/BandProblem.h"

namespace kinonav {

struct BandSolverOptions {
  int max_iterations = 5;               ///< LM iterations (successful or not)
  double initial_trust_region = 1e4;    ///< mu at the start (Ceres' default)
  double max_trust_region = 1e16;
  double min_trust_region = 1e-32;
  double min_diagonal = 1e-6;
  double max_diagonal = 1e32;
  double min_relative_decrease = 1e-3;
  double function_tolerance = 1e-6;
  double gradient_tolerance = 1e-10;
  double parameter_tolerance = 1e-8;
  int max_consecutive_invalid_steps = 5;
  int max_line_search_iterations = 20;
  double line_search_sufficient_decrease = 1e-4;
  double min_line_search_step = 1e-9;
  double max_time = 0.0;                ///< seconds; <= 0 for none
};

struct BandSolverSummary {
  int successful_steps = 0;
  int unsuccessful_steps = 0;  ///< rejected or invalid
  int cost_evaluations = 0;    ///< cost-only evaluations (line search)
  int jacobian_evaluations = 0;
  double initial_cost = 0.0;   ///< 1/2 sum r^2 over the blocks that depend on a free parameter
  double final_cost = 0.0;
  bool converged = false;      ///< a function, gradient or parameter tolerance was reached
};

/// Minimises \p problem in place (its parameter blocks hold the result).
BandSolverSummary solveBand(const BandProblem& problem, const BandSolverOptions& options);

}  // namespace kinonav
