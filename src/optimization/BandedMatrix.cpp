#include "kinonav/optimization/BandedMatrix.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

BandedMatrix::BandedMatrix(int n, int bandwidth)
    : n_(n), b_(std::max(0, std::min(bandwidth, n - 1))), a_(static_cast<std::size_t>(n) * (b_ + 1), 0.0) {}

void BandedMatrix::setZero() { std::fill(a_.begin(), a_.end(), 0.0); }

Eigen::VectorXd BandedMatrix::multiply(const Eigen::VectorXd& x) const {
  Eigen::VectorXd y(n_);
  multiply(x, y);
  return y;
}

void BandedMatrix::multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
  y.setZero(n_);
  for (int i = 0; i < n_; ++i) {
    y[i] += diagonal(i) * x[i];
    for (int j = std::max(0, i - b_); j < i; ++j) {
      const double v = lower(i, j);
      y[i] += v * x[j];
      y[j] += v * x[i];
    }
  }
}

Eigen::MatrixXd BandedMatrix::dense() const {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i)
    for (int j = std::max(0, i - b_); j <= i; ++j) m(i, j) = m(j, i) = lower(i, j);
  return m;
}

bool BandedMatrix::factorize() {
  // Row by row: L(i, j) = (A(i, j) - sum_{k < j} L(i, k) L(j, k)) / L(j, j) over the band only.
  for (int i = 0; i < n_; ++i) {
    double* a = a_.data();
    const std::ptrdiff_t ri = offset(i);  // a[ri + j] = A(i, j)
    const int first = std::max(0, i - b_);
    for (int j = first; j <= i; ++j) {
      const std::ptrdiff_t rj = offset(j);
      double s = a[ri + j];
      for (int k = first; k < j; ++k) s -= a[ri + k] * a[rj + k];  // k >= i - b >= j - b: inside row j's band
      if (j < i) {
        a[ri + j] = s / a[rj + j];
      } else {
        if (!(s > 0.0) || !std::isfinite(s)) return false;
        a[ri + i] = std::sqrt(s);
      }
    }
  }
  return true;
}

void BandedMatrix::solve(Eigen::VectorXd& x) const {
  for (int i = 0; i < n_; ++i) {  // L y = rhs
    const double* a = a_.data();
    const std::ptrdiff_t ri = offset(i);
    double s = x[i];
    for (int k = std::max(0, i - b_); k < i; ++k) s -= a[ri + k] * x[k];
    x[i] = s / a[ri + i];
  }
  for (int i = n_ - 1; i >= 0; --i) {  // L^T x = y
    double s = x[i];
    for (int k = i + 1; k <= std::min(n_ - 1, i + b_); ++k) s -= lower(k, i) * x[k];
    x[i] = s / diagonal(i);
  }
}

}  // namespace kinonav
