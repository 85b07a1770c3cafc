#pragma once
/// \file
/// The cubic shot of the analytic expansion (AnalyticExpansion) of Kinodynamic A*'s isotropic model:
/// the OBVP cubic (eq. 9-11) from a state to a goal state of the n-D double integrator, executed
/// as constant-acceleration pieces that end exactly on the cubic.
///
/// Duration: the optimal T_h (eq. 11) as whole pieces of about tau / 4, each a whole number of
/// propagation steps (K segments of two pieces; K chosen so that T = 2 K piece is the whole-piece
/// duration nearest to T_h: rounding each piece up instead would stretch a 3 s shot to 4.8 s at a
/// 0.1 s step). The cubic is the fixed-time OBVP solution for that T. Its acceleration is affine
/// in t, so inside the (convex) control box at both ends means inside throughout. Each segment
/// [t_k, t_k + d] becomes two pieces holding a(t_k + d/6) then a(t_k + 5d/6) for d/2 each, which
/// end exactly on the cubic's position and velocity at t_k + d.

#include <functional>

namespace kinonav {

struct DoubleIntegratorShotProblem {
  unsigned int n = 0;                ///< position dimensions
  double rho = 1.0;                  ///< time weight of the OBVP
  double tau = 0.5;                  ///< primitive duration (pieces of about tau / 4)
  double step = 0.0;                 ///< propagation step (0 = pieces of any length)
  const double* uLow = nullptr;      ///< control box (n values each)
  const double* uHigh = nullptr;
};

/// Checks and takes one piece: control \p u for \p duration from the current state; writes its
/// end into \p next (2n values). false = refused.
using ShotStep = std::function<bool(const double* u, double duration, double* next)>;

/// Runs the shot from \p from ([p; v]) to \p goal ([p; v], the velocity ignored when \p
/// freeVelocity); \p piece receives the pieces' duration. false when the two states coincide at
/// rest, the cubic leaves the control box, or a step refuses a piece.
bool runDoubleIntegratorShot(const DoubleIntegratorShotProblem& problem, const double* from, const double* goal,
                             bool freeVelocity, double& piece, const ShotStep& step);

}  // namespace kinonav
