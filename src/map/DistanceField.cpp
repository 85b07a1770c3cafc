#include "kinonav/map/DistanceField.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav {

namespace {

constexpr double kInf = 1e20;

// Felzenszwalb-Huttenlocher 1-D squared distance transform of f (length n) into d[from, to), O(n):
// the lower envelope needs the whole line, the output only the cells asked for.
// v (n) and z (n + 1) are scratch buffers.
void squaredDistance1D(const double* f, int n, double* d, int from, int to, int* v, double* z) {
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] >= kInf) continue;  // no parabola from a cell without a finite value
    if (f[v[k]] >= kInf) {       // first finite cell replaces the placeholder
      v[k] = q;
      z[k] = -kInf;
      z[k + 1] = kInf;
      continue;
    }
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (f[v[0]] >= kInf) {  // the whole line has no finite value
    std::fill(d + from, d + to, kInf);
    return;
  }
  k = 0;
  for (int q = from; q < to; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = double(q) - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

}  // namespace

DistanceField::DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options)
    : options_(options), geometry_(grid.geometry()) {
  if (!(options_.max_distance > 0.0)) throw std::invalid_argument("DistanceField: max_distance must be > 0");
  dist_.resize(static_cast<std::size_t>(geometry_.width) * geometry_.height);
  const CellBox all{0, 0, geometry_.width - 1, geometry_.height - 1};
  if (!all.empty()) transform(grid, all, all);
  if (std::isfinite(options_.max_distance)) {
    auto offsets = std::make_shared<Offsets>();
    const int r = offsets->reach = reachCells();
    const float cap = static_cast<float>(options_.max_distance);
    offsets->value.resize(static_cast<std::size_t>(2 * r + 1) * (2 * r + 1));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const double sq = double(dx) * dx + double(dy) * dy;  // as transform() stores it
        offsets->value[static_cast<std::size_t>(dy + r) * (2 * r + 1) + (dx + r)] =
            std::min(static_cast<float>(std::sqrt(sq) * geometry_.resolution), cap);
      }
    offsets_ = std::move(offsets);
  }
}

int DistanceField::reachCells() const {
  return static_cast<int>(std::ceil(options_.max_distance / geometry_.resolution)) + 1;
}

CellBox DistanceField::affectedBy(const CellBox& changed) const {
  if (!std::isfinite(options_.max_distance))
    throw std::invalid_argument("DistanceField: an unbounded field (max_distance infinite) has no local updates");
  return changed.grown(reachCells()).clipped(geometry_.width, geometry_.height);
}

std::vector<CellBox> DistanceField::update(const OccupancyGrid& grid, const std::vector<CellBox>& changed) {
  const GridGeometry& g = grid.geometry();
  if (g.width != geometry_.width || g.height != geometry_.height || g.resolution != geometry_.resolution ||
      g.originX != geometry_.originX || g.originY != geometry_.originY)
    throw std::invalid_argument("DistanceField::update: the grid's geometry differs from the field's");
  if (changed.empty()) return {};
  if (!offsets_)
    throw std::invalid_argument("DistanceField: an unbounded field (max_distance infinite) has no local updates");
  const int w = geometry_.width, h = geometry_.height;
  const int r = offsets_->reach, side = 2 * r + 1;
  const float* offset = offsets_->value.data();
  const float cap = static_cast<float>(options_.max_distance);
  // The cells whose obstacle status flipped; a stored 0 is an obstacle (any other cell is at least a
  // cell, or the cap, away from one).
  std::vector<std::pair<int, int>> added, removed;
  for (const CellBox& box : changed) {
    const CellBox b = box.clipped(w, h);
    for (int cy = b.y0; cy <= b.y1; ++cy)
      for (int cx = b.x0; cx <= b.x1; ++cx) {
        const bool was = dist_[geometry_.index(cx, cy)] == 0.0f, is = isObstacle(grid.at(cx, cy));
        if (was != is) (is ? added : removed).emplace_back(cx, cy);
      }
  }
  // Visits the cells within reach of (cx, cy) with the value a lone obstacle there gives them.
  const auto aroundCell = [&](int cx, int cy, auto&& visit) {
    const int x0 = std::max(cx - r, 0), x1 = std::min(cx + r, w - 1);
    for (int y = std::max(cy - r, 0); y <= std::min(cy + r, h - 1); ++y) {
      const float* values = offset + static_cast<std::size_t>(y - cy + r) * side + (x0 - cx + r);
      float* stored = &dist_[geometry_.index(x0, y)];
      for (int x = x0; x <= x1; ++x, ++values, ++stored) visit(x, y, *values, *stored);
    }
  };
  // A removed obstacle: the cells it was nearest to (read before anything is written). Cells at the
  // cap stay there (removing an obstacle only moves others away).
  std::vector<CellBox> recompute;
  for (const auto& [cx, cy] : removed) {
    CellBox nearest;
    aroundCell(cx, cy, [&](int x, int y, float value, float stored) {
      if (value < cap && stored == value) nearest = nearest.united(CellBox{x, y, x, y});
    });
    recompute.push_back(nearest);
  }
  // A new obstacle: the stored value is min(previous, distance to it) (float and cap are monotone).
  std::vector<CellBox> dirty;
  for (const auto& [cx, cy] : added) {
    CellBox lowered;
    aroundCell(cx, cy, [&](int x, int y, float value, float& stored) {
      if (value < stored) {
        stored = value;
        lowered = lowered.united(CellBox{x, y, x, y});
      }
    });
    if (!lowered.empty()) dirty.push_back(lowered);
  }
  // The cells a removal may have moved away: exact transform of each (merged) box from the obstacles
  // within max_distance of it, over the new grid (additions included).
  mergeWhereCheaper(recompute, r);
  for (const CellBox& box : recompute) transform(grid, box.grown(r).clipped(w, h), box);
  dirty.insert(dirty.end(), recompute.begin(), recompute.end());
  mergeWhereCheaper(dirty, 0);
  return dirty;
}

void DistanceField::assign(const DistanceField& other, const CellBox& box) {
  const GridGeometry& g = other.geometry_;
  if (g.width != geometry_.width || g.height != geometry_.height || g.resolution != geometry_.resolution ||
      g.originX != geometry_.originX || g.originY != geometry_.originY ||
      !(other.options_.max_distance == options_.max_distance) ||
      other.options_.unknown_is_obstacle != options_.unknown_is_obstacle ||
      other.options_.border_is_obstacle != options_.border_is_obstacle)
    throw std::invalid_argument("DistanceField::assign: the fields differ in geometry or options");
  const CellBox b = box.clipped(geometry_.width, geometry_.height);
  for (int cy = b.y0; cy <= b.y1; ++cy)
    std::copy(&other.dist_[geometry_.index(b.x0, cy)], &other.dist_[geometry_.index(b.x1, cy)] + 1, &dist_[geometry_.index(b.x0, cy)]);
}

void DistanceField::transform(const OccupancyGrid& grid, const CellBox& window, const CellBox& target) {
  // Padded by one cell on the sides where the window reaches the grid's edge, so the out-of-map
  // ring can act as an obstacle there.
  const bool border = options_.border_is_obstacle;
  const int padLeft = border && window.x0 == 0 ? 1 : 0, padRight = border && window.x1 == geometry_.width - 1 ? 1 : 0;
  const int padBottom = border && window.y0 == 0 ? 1 : 0, padTop = border && window.y1 == geometry_.height - 1 ? 1 : 0;
  const int W = window.x1 - window.x0 + 1 + padLeft + padRight;
  const int H = window.y1 - window.y0 + 1 + padBottom + padTop;
  std::vector<double> f(static_cast<std::size_t>(W) * H, kInf);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const int gx = window.x0 + x - padLeft, gy = window.y0 + y - padBottom;
      bool obstacle;
      if (!grid.inside(gx, gy)) {
        obstacle = true;  // only reached when padding: the border ring
      } else {
        const CellState s = grid.at(gx, gy);
        obstacle = s == CellState::Occupied || (s == CellState::Unknown && options_.unknown_is_obstacle);
      }
      if (obstacle) f[static_cast<std::size_t>(y) * W + x] = 0.0;
    }

  const int n = std::max(W, H);
  std::vector<double> line(n), out(n), z(n + 1);
  std::vector<int> v(n);
  // Columns, then rows (separable transform). Only the target's rows and columns are read back:
  // the column pass writes the target's rows, the row pass runs on those rows only and writes the
  // target's columns (the same values as the whole window's transform there).
  const int rowFrom = target.y0 - window.y0 + padBottom, rowTo = target.y1 - window.y0 + padBottom + 1;
  const int colFrom = target.x0 - window.x0 + padLeft, colTo = target.x1 - window.x0 + padLeft + 1;
  for (int x = 0; x < W; ++x) {
    for (int y = 0; y < H; ++y) line[y] = f[static_cast<std::size_t>(y) * W + x];
    squaredDistance1D(line.data(), H, out.data(), rowFrom, rowTo, v.data(), z.data());
    for (int y = rowFrom; y < rowTo; ++y) f[static_cast<std::size_t>(y) * W + x] = out[y];
  }
  for (int y = rowFrom; y < rowTo; ++y) {
    double* row = &f[static_cast<std::size_t>(y) * W];
    squaredDistance1D(row, W, out.data(), colFrom, colTo, v.data(), z.data());
    std::copy(out.begin() + colFrom, out.begin() + colTo, row + colFrom);
  }

  const float far = std::numeric_limits<float>::max();
  const float cap = std::isfinite(options_.max_distance) ? static_cast<float>(options_.max_distance) : far;
  for (int cy = target.y0; cy <= target.y1; ++cy)
    for (int cx = target.x0; cx <= target.x1; ++cx) {
      const double sq = f[static_cast<std::size_t>(cy - window.y0 + padBottom) * W + (cx - window.x0 + padLeft)];
      const float d = sq >= kInf ? far : static_cast<float>(std::sqrt(sq) * geometry_.resolution);
      dist_[geometry_.index(cx, cy)] = std::min(d, cap);
    }
}

double DistanceField::distance(double x, double y) const {
  const GridGeometry& g = geometry_;
  const double fx = std::floor(g.gridX(x));
  const double fy = std::floor(g.gridY(y));
  if (!(fx >= 0 && fy >= 0 && fx < g.width && fy < g.height)) return 0.0;
  return cellDistance(static_cast<int>(fx), static_cast<int>(fy));
}

double DistanceField::interpolate(double x, double y, Eigen::Vector2d* gradient) const {
  if (gradient) gradient->setZero();
  const int width = geometry_.width, height = geometry_.height;
  const double resolution = geometry_.resolution;
  const double gx = geometry_.gridX(x), gy = geometry_.gridY(y);
  if (!(gx >= 0 && gy >= 0 && gx < width && gy < height)) return 0.0;
  // Between the centres of the four surrounding cells, clamped at the grid's edge.
  const double u = std::clamp(gx - 0.5, 0.0, width - 1.0), w = std::clamp(gy - 0.5, 0.0, height - 1.0);
  const int x0 = std::min(static_cast<int>(u), width - 1), y0 = std::min(static_cast<int>(w), height - 1);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const double tx = u - x0, ty = w - y0;
  const double d00 = cellDistance(x0, y0), d10 = cellDistance(x1, y0);
  const double d01 = cellDistance(x0, y1), d11 = cellDistance(x1, y1);
  const double d0 = d00 + tx * (d10 - d00), d1 = d01 + tx * (d11 - d01);
  if (gradient) {
    // Where the coordinate is clamped (outer half cell) the value does not change along it.
    const bool flatX = x1 == x0 || gx - 0.5 < 0.0 || gx - 0.5 > width - 1.0;
    const bool flatY = y1 == y0 || gy - 0.5 < 0.0 || gy - 0.5 > height - 1.0;
    const double ddx = ((d10 - d00) * (1 - ty) + (d11 - d01) * ty) / resolution;
    const double ddy = (d1 - d0) / resolution;
    *gradient = Eigen::Vector2d(flatX ? 0.0 : ddx, flatY ? 0.0 : ddy);
  }
  return d0 + ty * (d1 - d0);
}

}  // namespace kinonav
