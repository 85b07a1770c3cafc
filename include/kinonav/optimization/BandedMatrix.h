#pragma once
/// \file
/// A symmetric matrix that is zero beyond a few diagonals (the band's normal matrix J^T J: each
/// residual reads a few consecutive poses and intervals), stored as its lower band, with an
/// in-place Cholesky factorisation and solve in O(n b^2) (b = bandwidth).

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace kinonav {

class BandedMatrix {
public:
  BandedMatrix() = default;
  /// n x n, A(i, j) = 0 for |i - j| > bandwidth; all zero.
  BandedMatrix(int n, int bandwidth);

  int size() const { return n_; }
  int bandwidth() const { return b_; }
  void setZero();
  /// A(i, j) for j <= i <= j + bandwidth (the lower band; A is symmetric). Row i is stored as
  /// A(i, i - b) ... A(i, i), so the factorisation's inner products run over contiguous memory.
  double& lower(int i, int j) { return a_[index(i, j)]; }
  double lower(int i, int j) const { return a_[index(i, j)]; }
  double& diagonal(int i) { return lower(i, i); }
  double diagonal(int i) const { return lower(i, i); }
  /// y = A x.
  Eigen::VectorXd multiply(const Eigen::VectorXd& x) const;
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const;
  /// The full matrix (tests).
  Eigen::MatrixXd dense() const;

  /// Overwrites the lower band with L, A = L L^T. False (and the contents undefined) when a pivot
  /// is not positive and finite: A is not positive definite to working precision.
  bool factorize();
  /// Solves L L^T x = rhs in place, after factorize().
  void solve(Eigen::VectorXd& rhs) const;

private:
  /// A(i, j) is a_[offset(i) + j].
  std::ptrdiff_t offset(int i) const { return static_cast<std::ptrdiff_t>(i) * (b_ + 1) + b_ - i; }
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(offset(i) + j); }
  int n_ = 0;
  int b_ = 0;
  std::vector<double> a_;
};

}  // namespace kinonav
