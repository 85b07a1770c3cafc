#pragma once
/// \file
/// Exact propagation of the double integrator x' = A x + B u (eq. 2-3, 6) on a RealVectorStateSpace
/// of dimension 2n (n positions, then n velocities) with a RealVectorControlSpace of dimension n.

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

namespace kinonav {

class DoubleIntegratorPropagator : public ompl::control::StatePropagator {
public:
  /// Throws ompl::Exception unless the state space is a RealVectorStateSpace of dimension 2n and
  /// the control space a RealVectorControlSpace of dimension n (n >= 1).
  explicit DoubleIntegratorPropagator(const ompl::control::SpaceInformationPtr& si);

  /// p += v t + u t^2 / 2, v += u t for constant u over \p duration (negative durations run backward).
  void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                 ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return true; }

  unsigned int dimension() const { return n_; }

  /// The closed form on raw arrays: \p x holds [p; v] (2n values), \p u n values; \p out may alias \p x.
  static void integrate(const double* x, const double* u, double t, unsigned int n, double* out) {
    const double half_t2 = 0.5 * t * t;
    for (unsigned int i = 0; i < n; ++i) {
      const double p = x[i], v = x[n + i];
      out[i] = p + v * t + u[i] * half_t2;  // eq. 6
      out[n + i] = v + u[i] * t;
    }
  }

private:
  unsigned int n_ = 0;
};

/// n of a double-integrator problem: checks the spaces as the propagator does and returns n.
unsigned int doubleIntegratorDimension(const ompl::control::SpaceInformation& si);

}  // namespace kinonav
