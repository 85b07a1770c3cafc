#pragma once
/// \file
/// Real roots of low-degree polynomials on an interval, by recursive isolation: the roots of P'
/// split the interval into pieces on which P is monotone, and each sign change is refined by
/// safeguarded Newton (bisection whenever Newton leaves the bracket). Used by the OBVP (eq. 9-11).

#include <cstddef>

namespace kinonav::poly {

/// Largest degree the root finder accepts.
constexpr int kMaxDegree = 8;

/// c[0] + c[1] x + ... + c[degree] x^degree (Horner).
double evaluate(const double* c, int degree, double x);

/// Real roots of c[0] + c[1] x + ... + c[degree] x^degree in the closed interval [lo, hi],
/// ascending, written to \p roots (room for \p degree values); returns how many. Exactly zero
/// leading coefficients lower the degree. Roots of even multiplicity are reported when P vanishes
/// (to rounding) at a critical point; a root that is only tangent and lost in rounding may be
/// missed, which is harmless for minimisation (it is not a sign change of P).
int realRootsInInterval(const double* c, int degree, double lo, double hi, double* roots);

/// Bound on the magnitude of every complex root (Fujiwara's bound); 0 for a constant.
double rootMagnitudeBound(const double* c, int degree);

}  // namespace kinonav::poly
