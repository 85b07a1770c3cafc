#include "kinonav/map/PolygonWorldGenerator.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"
#include "kinonav/map/FreeSpaceComponents.h"
#include "kinonav/map/GridGeometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace kinonav {

namespace {

using Polygon = std::vector<Eigen::Vector2d>;
constexpr double kTwoPi = 2.0 * M_PI;

/// Uniform numbers from the raw 64-bit stream: identical on every standard library.
class Random {
public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) {  // [lo, hi]
    return std::min(hi, lo + static_cast<int>(uniform() * (hi - lo + 1)));
  }

private:
  std::mt19937_64 engine_;
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool segmentsCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool pointInPolygon(const Polygon& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

double pointPolygonDistance(const Polygon& poly, const Eigen::Vector2d& p) {
  if (pointInPolygon(poly, p)) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++)
    best = std::min(best, pointSegmentDistance(p, poly[j], poly[i]));
  return best;
}

/// Exact distance between two simple polygons; 0 when they touch, cross or nest.
double polygonDistance(const Polygon& a, const Polygon& b) {
  if (pointInPolygon(a, b[0]) || pointInPolygon(b, a[0])) return 0.0;
  double best = INFINITY;
  for (std::size_t i = 0, pi = a.size() - 1; i < a.size(); pi = i++)
    for (std::size_t j = 0, pj = b.size() - 1; j < b.size(); pj = j++) {
      if (segmentsCross(a[pi], a[i], b[pj], b[j])) return 0.0;
      best = std::min({best, pointSegmentDistance(a[i], b[pj], b[j]), pointSegmentDistance(b[j], a[pi], a[i])});
    }
  return best;
}

bool isConvex(const Polygon& poly) {
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % n];
    const Eigen::Vector2d& c = poly[(i + 2) % n];
    if (cross(b - a, c - b) < 0.0) return false;  // a right turn in a counter-clockwise polygon
  }
  return true;
}

/// Angles of n vertices: one per sector of 2 pi / n, jittered inside it, so consecutive gaps stay
/// below pi and a polygon built by angle is simple.
std::vector<double> sectorAngles(Random& rng, int n) {
  const double phase = rng.uniform(0.0, kTwoPi);
  std::vector<double> angles(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) angles[static_cast<std::size_t>(k)] = phase + (k + rng.uniform(0.15, 0.85)) * kTwoPi / n;
  return angles;
}

/// An obstacle of circumradius <= R around the origin, counter-clockwise.
PolygonObstacle randomShape(Random& rng, double R, bool convex) {
  PolygonObstacle shape;
  shape.convex = convex;
  const double rotation = rng.uniform(0.0, kTwoPi);
  const Eigen::Rotation2D<double> rot(rotation);
  if (convex) {
    // Points on an ellipse, in angle order, are in convex position.
    const int n = rng.integer(5, 9);
    const double aspect = rng.uniform(0.45, 1.0);
    for (const double t : sectorAngles(rng, n))
      shape.vertices.push_back(rot * Eigen::Vector2d(R * std::cos(t), aspect * R * std::sin(t)));
  } else {
    // Star-shaped: random radii by angle give dents; force at least one reflex vertex.
    const int n = rng.integer(7, 13);
    const std::vector<double> angles = sectorAngles(rng, n);
    std::vector<double> radii(static_cast<std::size_t>(n));
    for (double& r : radii) r = R * rng.uniform(0.35, 1.0);
    for (int tries = 0;; ++tries) {
      shape.vertices.clear();
      for (int k = 0; k < n; ++k)
        shape.vertices.push_back(rot * Eigen::Vector2d(radii[static_cast<std::size_t>(k)] * std::cos(angles[static_cast<std::size_t>(k)]),
                                                       radii[static_cast<std::size_t>(k)] * std::sin(angles[static_cast<std::size_t>(k)])));
      if (!isConvex(shape.vertices) || tries == 8) break;
      const int dent = rng.integer(0, n - 1);
      radii[static_cast<std::size_t>(dent)] = R * rng.uniform(0.2, 0.35);
      const int a = (dent + 1) % n, b = (dent + n - 1) % n;
      radii[static_cast<std::size_t>(a)] = std::max(radii[static_cast<std::size_t>(a)], 0.85 * R);
      radii[static_cast<std::size_t>(b)] = std::max(radii[static_cast<std::size_t>(b)], 0.85 * R);
    }
    shape.convex = isConvex(shape.vertices);
  }
  return shape;
}

double circumradius(const Polygon& poly, const Eigen::Vector2d& centre) {
  double r = 0.0;
  for (const auto& v : poly) r = std::max(r, (v - centre).norm());
  return r;
}

struct Placed {
  PolygonObstacle obstacle;
  Eigen::Vector2d centre;
  double radius;
};

}  // namespace

void PolygonWorldParams::validate() const {
  const std::string src = "polygon world parameters";
  auto show = [](double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  };
  auto finitePositive = [&](double v, const char* field) {
    if (!std::isfinite(v) || !(v > 0.0)) throw InputError(src, field, "must be a finite number > 0, got " + show(v));
  };
  if (const auto problem = checkResolution(resolution)) throw InputError(src, problem->field, problem->message);
  finitePositive(width, "width");
  finitePositive(height, "height");
  finitePositive(wall_thickness, "wall_thickness");
  finitePositive(min_obstacle_radius, "min_obstacle_radius");
  finitePositive(max_obstacle_radius, "max_obstacle_radius");
  finitePositive(min_gap, "min_gap");
  for (const auto& [v, field] : {std::pair<double, const char*>{width, "width"}, {height, "height"}}) {
    const double cells = v / resolution;
    if (std::fabs(cells - std::round(cells)) > 1e-6 * std::max(1.0, cells))
      throw InputError(src, field, show(v) + " m is not a whole number of " + show(resolution) + " m cells");
    if (cells > 20000) throw InputError(src, field, show(v) + " m is more than 20000 cells");
  }
  if (const std::string problem = mapCellBudgetProblem(static_cast<std::uint64_t>(std::lround(width / resolution)),
                                                       static_cast<std::uint64_t>(std::lround(height / resolution)),
                                                       "the map");
      !problem.empty())
    throw InputError(src, "width", problem);
  if (wall_thickness < resolution)
    throw InputError(src, "wall_thickness", "must be at least one cell (" + show(resolution) + " m), got " + show(wall_thickness));
  if (min_obstacle_radius < 2.0 * resolution)
    throw InputError(src, "min_obstacle_radius", "must be at least two cells (" + show(2 * resolution) + " m), got " + show(min_obstacle_radius));
  if (max_obstacle_radius < min_obstacle_radius)
    throw InputError(src, "max_obstacle_radius", "must be >= min_obstacle_radius (" + show(min_obstacle_radius) + "), got " + show(max_obstacle_radius));
  if (min_gap < 2.0 * resolution)
    throw InputError(src, "min_gap", "must be at least two cells (" + show(2 * resolution) + " m) to keep the grid connected, got " + show(min_gap));
  const double inner = std::min(width, height) - 2.0 * (wall_thickness + min_gap);
  if (inner < 2.0 * min_obstacle_radius)
    throw InputError(src, "width", "the map (" + show(width) + " x " + show(height) +
                                       " m) leaves no room for an obstacle inside walls and gaps");
  if (obstacle_count < 0 || obstacle_count > 100000)
    throw InputError(src, "obstacle_count", "must be between 0 and 100000, got " + std::to_string(obstacle_count));
  if (!(nonconvex_fraction >= 0.0 && nonconvex_fraction <= 1.0))
    throw InputError(src, "nonconvex_fraction", "must be between 0 and 1, got " + show(nonconvex_fraction));
  if (!std::isfinite(corner_clear_radius) || corner_clear_radius < 0.0)
    throw InputError(src, "corner_clear_radius", "must be a finite number >= 0, got " + show(corner_clear_radius));
  if (corner_clear_radius > 0.0 && 2.0 * (wall_thickness + 2.0 * corner_clear_radius + 0.5) > std::min(width, height))
    throw InputError(src, "corner_clear_radius", show(corner_clear_radius) + " m corner discs do not fit in the map");
  if (placement_attempts < 1)
    throw InputError(src, "placement_attempts", "must be >= 1, got " + std::to_string(placement_attempts));
}

PolygonWorldGenerator::PolygonWorldGenerator(PolygonWorldParams params) : params_(std::move(params)) {
  params_.validate();
}

std::string PolygonWorldGenerator::describe() const {
  std::ostringstream os;
  os << "polygon world " << params_.width << "x" << params_.height << " m, " << params_.resolution << " m cells, "
     << params_.obstacle_count << " obstacles of radius " << params_.min_obstacle_radius << "-"
     << params_.max_obstacle_radius << " m, gap " << params_.min_gap << " m, seed " << params_.seed;
  return os.str();
}

PolygonWorld PolygonWorldGenerator::generate() const {
  const PolygonWorldParams& p = params_;
  Random rng(p.seed);
  const int W = static_cast<int>(std::lround(p.width / p.resolution));
  const int H = static_cast<int>(std::lround(p.height / p.resolution));
  const double t = p.wall_thickness;

  PolygonWorld world;
  world.requested = p.obstacle_count;
  if (p.corner_clear_radius > 0.0) {
    const double off = t + p.corner_clear_radius + 0.5;
    world.clear_zone_centres = {{off, off}, {p.width - off, p.height - off}};
  }

  constexpr int kMaxLayouts = 10;
  for (int layout = 1;; ++layout) {
    // --- place obstacles, each min_gap from the walls, the others and outside the clear discs
    // Shapes first, placed largest first: small ones fill the gaps the big ones leave.
    std::vector<std::pair<double, PolygonObstacle>> shapes;
    for (int i = 0; i < p.obstacle_count; ++i) {
      const double R = p.min_obstacle_radius * std::pow(p.max_obstacle_radius / p.min_obstacle_radius, rng.uniform());
      const bool convex = rng.uniform() >= p.nonconvex_fraction;
      shapes.emplace_back(R, randomShape(rng, R, convex));
    }
    std::stable_sort(shapes.begin(), shapes.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    std::vector<Placed> placed;
    for (const auto& [R, shape] : shapes) {
      const double margin = t + p.min_gap;
      for (int attempt = 0; attempt < p.placement_attempts; ++attempt) {
        const double lo = margin + R;
        const Eigen::Vector2d c(rng.uniform(lo, std::max(lo, p.width - lo)), rng.uniform(lo, std::max(lo, p.height - lo)));
        Polygon poly;
        for (const auto& v : shape.vertices) poly.push_back(v + c);
        bool ok = true;
        for (const auto& v : poly)
          if (v.x() < margin || v.y() < margin || v.x() > p.width - margin || v.y() > p.height - margin) ok = false;
        for (std::size_t z = 0; ok && z < world.clear_zone_centres.size(); ++z)
          ok = pointPolygonDistance(poly, world.clear_zone_centres[z]) >= p.corner_clear_radius;
        const double r = circumradius(poly, c);
        for (std::size_t k = 0; ok && k < placed.size(); ++k) {
          const double centres = (placed[k].centre - c).norm();
          if (centres - placed[k].radius - r >= p.min_gap) continue;  // bounding circles already far enough
          ok = polygonDistance(placed[k].obstacle.vertices, poly) >= p.min_gap;
        }
        if (ok) {
          placed.push_back({PolygonObstacle{poly, shape.convex}, c, r});
          break;
        }
      }
    }

    // --- rasterise: walls, then every cell whose centre lies in an obstacle
    OccupancyGrid grid(W, H, p.resolution, 0.0, 0.0, CellState::Free);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) {
        const Eigen::Vector2d c = grid.cellCenter(cx, cy);
        if (c.x() < t || c.y() < t || c.x() > p.width - t || c.y() > p.height - t) grid.set(cx, cy, CellState::Occupied);
      }
    for (const Placed& o : placed) {
      const int x0 = std::max(0, static_cast<int>(std::floor((o.centre.x() - o.radius) / p.resolution)));
      const int x1 = std::min(W - 1, static_cast<int>(std::ceil((o.centre.x() + o.radius) / p.resolution)));
      const int y0 = std::max(0, static_cast<int>(std::floor((o.centre.y() - o.radius) / p.resolution)));
      const int y1 = std::min(H - 1, static_cast<int>(std::ceil((o.centre.y() + o.radius) / p.resolution)));
      for (int cy = y0; cy <= y1; ++cy)
        for (int cx = x0; cx <= x1; ++cx)
          if (pointInPolygon(o.obstacle.vertices, grid.cellCenter(cx, cy))) grid.set(cx, cy, CellState::Occupied);
    }

    // --- verify connectivity; regenerate, and as a last resort fill stray pockets
    const FreeSpaceComponents components(grid);
    if (components.count() > 1 && layout < kMaxLayouts) continue;
    if (components.count() > 1) {
      const int keep = components.largest();
      for (int cy = 0; cy < H; ++cy)
        for (int cx = 0; cx < W; ++cx) {
          const int label = components.label(cx, cy);
          if (label >= 0 && label != keep) {
            grid.set(cx, cy, CellState::Occupied);
            ++world.cells_filled_by_repair;
          }
        }
    }
    grid.source = describe();
    world.grid = std::move(grid);
    world.layouts_tried = layout;
    world.placed = static_cast<int>(placed.size());
    for (Placed& o : placed) world.obstacles.push_back(std::move(o.obstacle));
    return world;
  }
}

}  // namespace kinonav
