#include "kinonav/planning/PolynomialRoots.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav::poly {

double evaluate(const double* c, int degree, double x) {
  double r = c[degree];
  for (int i = degree - 1; i >= 0; --i) r = r * x + c[i];
  return r;
}

namespace {

/// Value and derivative (Horner).
void evaluateWithDerivative(const double* c, int degree, double x, double& f, double& df) {
  f = c[degree];
  df = 0.0;
  for (int i = degree - 1; i >= 0; --i) {
    df = df * x + f;
    f = f * x + c[i];
  }
}

/// Sum |c_i| |x|^i: the size of the rounding error when evaluating P(x).
double evaluationScale(const double* c, int degree, double x) {
  const double ax = std::fabs(x);
  double r = std::fabs(c[degree]);
  for (int i = degree - 1; i >= 0; --i) r = r * ax + std::fabs(c[i]);
  return r;
}

/// The unique root of P in [a, b] where P(a) and P(b) have opposite signs.
double refineBracketedRoot(const double* c, int degree, double a, double b, double fa) {
  double x = 0.5 * (a + b);
  for (int iter = 0; iter < 200; ++iter) {
    double f = 0.0, df = 0.0;
    evaluateWithDerivative(c, degree, x, f, df);
    if (f == 0.0) return x;
    // Shrink the bracket on the side whose sign matches.
    if ((f < 0.0) == (fa < 0.0)) {
      a = x;
      fa = f;
    } else {
      b = x;
    }
    double next = (df != 0.0) ? x - f / df : a - 1.0;  // Newton, or force bisection
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const double tol = 4.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::fabs(next));
    if (std::fabs(next - x) <= tol || (b - a) <= tol) return next;
    x = next;
  }
  return x;
}

}  // namespace

double rootMagnitudeBound(const double* c, int degree) {
  while (degree > 0 && c[degree] == 0.0) --degree;
  if (degree <= 0) return 0.0;
  double bound = 0.0;
  for (int k = 1; k <= degree; ++k) {
    double ratio = std::fabs(c[degree - k] / c[degree]);
    if (k == degree) ratio *= 0.5;
    bound = std::max(bound, std::pow(ratio, 1.0 / k));
  }
  return 2.0 * bound;
}

int realRootsInInterval(const double* c, int degree, double lo, double hi, double* roots) {
  if (degree > kMaxDegree) throw std::invalid_argument("realRootsInInterval: degree above kMaxDegree");
  while (degree > 0 && c[degree] == 0.0) --degree;
  if (degree <= 0 || !(lo <= hi)) return 0;
  if (degree == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  // Critical points of P inside (lo, hi) split it into monotone pieces.
  double derivative[kMaxDegree];
  for (int i = 0; i < degree; ++i) derivative[i] = (i + 1) * c[i + 1];
  double critical[kMaxDegree];
  const int nCritical = realRootsInInterval(derivative, degree - 1, lo, hi, critical);

  double points[kMaxDegree + 2];
  int nPoints = 0;
  points[nPoints++] = lo;
  for (int i = 0; i < nCritical; ++i)
    if (critical[i] > points[nPoints - 1] && critical[i] < hi) points[nPoints++] = critical[i];
  points[nPoints++] = hi;

  constexpr double kTangentTolerance = 64.0 * std::numeric_limits<double>::epsilon();
  int count = 0;
  auto add = [&](double x) {
    if (count > 0 && std::fabs(x - roots[count - 1]) <= 1e-14 * std::max(1.0, std::fabs(x))) return;
    if (count < degree) roots[count++] = x;
  };
  double fa = evaluate(c, degree, points[0]);
  if (fa == 0.0) add(points[0]);
  for (int k = 0; k + 1 < nPoints; ++k) {
    const double a = points[k], b = points[k + 1];
    const double fb = evaluate(c, degree, b);
    if (fa != 0.0 && fb != 0.0 && ((fa < 0.0) != (fb < 0.0))) {
      add(refineBracketedRoot(c, degree, a, b, fa));
    } else if (fb == 0.0) {
      add(b);
    } else if (k + 1 < nPoints - 1 && std::fabs(fb) <= kTangentTolerance * evaluationScale(c, degree, b)) {
      add(b);  // touches zero at a critical point: an even-multiplicity root
    }
    fa = fb;
  }
  return count;
}

}  // namespace kinonav::poly
