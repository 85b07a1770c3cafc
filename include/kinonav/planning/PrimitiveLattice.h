#pragma once
/// \file
/// Control lattices of Kinodynamic A*'s motion primitives (eq. 6): per axis mu steps on each side
/// of 0 over the control bounds, and their Cartesian product. The isotropic model uses all axes of
/// the world-frame acceleration box with the same mu; the omni model a pruned body-frame lattice.

#include <vector>

namespace kinonav {

/// One axis: lo * k / mu (k = mu..1), 0, hi * k / mu (k = 1..mu) when 0 is inside [lo, hi], else
/// 2 mu + 1 values evenly from lo to hi; duplicates (a zero-width axis) collapsed. \p step
/// receives the spacing (the larger side's when 0 is inside).
std::vector<double> latticeAxis(double lo, double hi, unsigned int mu, double& step);

/// All combinations of the axes' values, n values each (n = axes.size()), the first axis varying
/// fastest.
std::vector<double> latticeProduct(const std::vector<std::vector<double>>& axes);

/// The box lattice of the isotropic model: latticeAxis(low[i], high[i], mu) on every axis, their
/// product; \p step receives each axis's spacing.
std::vector<double> boxLattice(const std::vector<double>& low, const std::vector<double>& high, unsigned int mu,
                               std::vector<double>& step);

}  // namespace kinonav
