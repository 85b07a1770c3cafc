#include "kinonav/collision/FootprintChecker.h"

#include "kinonav/collision/OccupiedRectangles.h"
#include "kinonav/collision/PolygonDecomposition.h"
#include "kinonav/common/PlaneRotation.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/sphere.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace kinonav {

namespace {

constexpr double kSlabHeight = 1.0;     // z extent of every prism: only the plane z = 0 matters
constexpr double kPointRadius = 1e-9;   // a point robot is a sphere this small [m]

// A convex polygon (counter-clockwise) as an FCL prism from z = -0.5 to z = +0.5.
std::shared_ptr<fcl::Convexd> makePrism(const Polygon2& ccw) {
  const int n = static_cast<int>(ccw.size());
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const auto& v : ccw) vertices->emplace_back(v.x(), v.y(), -0.5 * kSlabHeight);
  for (const auto& v : ccw) vertices->emplace_back(v.x(), v.y(), 0.5 * kSlabHeight);
  auto faces = std::make_shared<std::vector<int>>();
  // Faces list their vertices counter-clockwise seen from outside.
  faces->push_back(n);  // top
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // sides
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

// Is the polygon a rectangle aligned with the body axes? Then lo / hi are its corners.
bool asAxisAlignedRectangle(const Polygon2& p, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  if (p.size() != 4) return false;
  lo = hi = p[0];
  for (const auto& v : p) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  for (const auto& v : p)
    if (!((v.x() == lo.x() || v.x() == hi.x()) && (v.y() == lo.y() || v.y() == hi.y()))) return false;
  // Four distinct corners.
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j)
      if (p[i] == p[j]) return false;
  return hi.x() > lo.x() && hi.y() > lo.y();
}

struct Counter {
  mutable std::atomic<std::uint64_t> n{0};
  void bump() const { n.fetch_add(1, std::memory_order_relaxed); }
  std::uint64_t get() const { return n.load(std::memory_order_relaxed); }
  void reset() { n.store(0, std::memory_order_relaxed); }
};

}  // namespace

struct FootprintChecker::Impl {
  RobotModel robot;
  FootprintCheckerOptions options;
  bool unknownIsObstacle = true;

  // Grid geometry and the distance field of the same obstacle set.
  double resolution = 1.0, minX = 0.0, minY = 0.0, maxX = 0.0, maxY = 0.0;
  int width = 0, height = 0;
  DistanceField field;
  std::vector<std::uint8_t> obstacleCell;  // 1 = obstacle, row-major

  double rIn = 0.0, rOut = 0.0;
  std::vector<Eigen::Vector2d> bodyVertices;  // polygon footprint (empty for circle / point)
  double bodyRadius = 0.0;                    // circle footprint radius (0 for polygon / point)

  // FCL: one query object per convex piece of the footprint (copied per query), the boxes.
  struct Piece {
    fcl::CollisionObjectd prototype;
  };
  std::vector<Piece> pieces;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> boxes;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  Counter queries, outOfMap, fastFree, fastCollision, fclCollide, fclDistance;

  bool isObstacleCell(int cx, int cy) const {
    return obstacleCell[static_cast<std::size_t>(cy) * width + cx] != 0;
  }

  // Does the footprint leave the map rectangle? (Exact: the map is convex.) A non-finite pose
  // is nowhere on the map.
  bool leavesMap(double x, double y, double yaw) const {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(yaw)) return true;
    if (!bodyVertices.empty()) {
      const PlaneRotation frame(yaw);
      for (const auto& v : bodyVertices) {
        const Eigen::Vector2d w = frame.placeAt(x, y, v.x(), v.y());
        if (!(w.x() >= minX && w.x() <= maxX && w.y() >= minY && w.y() <= maxY)) return true;
      }
      return false;
    }
    return !(x - bodyRadius >= minX && x + bodyRadius <= maxX && y - bodyRadius >= minY && y + bodyRadius <= maxY);
  }

  // Distance from the footprint (inside the map) to the outside of the map.
  double borderDistance(double x, double y, double yaw) const {
    auto slack = [&](double wx, double wy) { return std::min({wx - minX, maxX - wx, wy - minY, maxY - wy}); };
    if (!bodyVertices.empty()) {
      const PlaneRotation frame(yaw);
      double d = std::numeric_limits<double>::infinity();
      for (const auto& v : bodyVertices) {
        const Eigen::Vector2d w = frame.placeAt(x, y, v.x(), v.y());
        d = std::min(d, slack(w.x(), w.y()));
      }
      return d;
    }
    return slack(x, y) - bodyRadius;
  }

  // Bounds on the distance D from point (x, y) to the obstacles from the distance field
  // (see the header). Returns false when (x, y) is outside the grid.
  bool centreBounds(double x, double y, double& lower, double& upper, bool& inObstacleCell) const {
    const double fx = std::floor((x - minX) / resolution), fy = std::floor((y - minY) / resolution);
    if (!(fx >= 0.0 && fy >= 0.0 && fx < width && fy < height)) return false;
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    const double ccx = minX + (cx + 0.5) * resolution, ccy = minY + (cy + 0.5) * resolution;
    const double e = std::hypot(x - ccx, y - ccy);
    const double d = field.cellDistance(cx, cy);
    const double eps = 1e-6 * resolution + 1e-6 * d;  // the field is stored as float
    lower = d - e - 0.5 * M_SQRT2 * resolution - eps;
    upper = std::max(0.0, d + e - 0.5 * resolution) + eps;
    inObstacleCell = isObstacleCell(cx, cy);
    return true;
  }

  enum class Fast { Free, Collision, Unknown };

  // The fast path for a footprint that stays inside the map.
  Fast fastDecision(double x, double y, double& lowerClearance) const {
    lowerClearance = 0.0;
    if (!options.use_fast_path) return Fast::Unknown;
    double lower = 0.0, upper = 0.0;
    bool inObstacle = false;
    if (!centreBounds(x, y, lower, upper, inObstacle)) return Fast::Unknown;
    // The centre lies in the footprint (validated), so an obstacle cell under it collides.
    if (inObstacle) return Fast::Collision;
    if (upper < rIn) return Fast::Collision;
    lowerClearance = std::max(0.0, lower - rOut);
    if (lower > rOut) return Fast::Free;
    return Fast::Unknown;
  }

  fcl::Transform3d pose(double x, double y, double yaw) const {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    tf.translation() = Eigen::Vector3d(x, y, 0.0);
    return tf;
  }

  bool fclCollision(double x, double y, double yaw) const {
    fclCollide.bump();
    const fcl::Transform3d tf = pose(x, y, yaw);
    for (const auto& piece : pieces) {
      fcl::CollisionObjectd query = piece.prototype;  // a copy: never touches the shared geometry
      query.setTransform(tf * piece.prototype.getTransform());
      query.computeAABB();
      fcl::DefaultCollisionData<double> data;
      manager.collide(&query, &data, fcl::DefaultCollisionFunction<double>);
      if (data.result.isCollision()) return true;
    }
    return false;
  }

  // Distance to the boxes; <= 0 when touching or overlapping.
  double fclObstacleDistance(double x, double y, double yaw) const {
    fclDistance.bump();
    if (boxes.empty()) return std::numeric_limits<double>::infinity();
    const fcl::Transform3d tf = pose(x, y, yaw);
    double best = std::numeric_limits<double>::infinity();
    for (const auto& piece : pieces) {
      fcl::CollisionObjectd query = piece.prototype;
      query.setTransform(tf * piece.prototype.getTransform());
      query.computeAABB();
      fcl::DefaultDistanceData<double> data;
      data.request.enable_nearest_points = false;
      data.request.gjk_solver_type = fcl::GST_INDEP;
      data.request.distance_tolerance = 1e-7;
      manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
      double d = data.result.min_distance;
      if (robot.isPoint()) d += kPointRadius;  // from the tiny sphere's surface to its centre
      best = std::min(best, d);
      if (best <= 0.0) return 0.0;
    }
    return best;
  }

  // Full distance computation for a footprint inside the map, capped at maxDistance when the
  // fast path proves the clearance is at least that.
  double distance(double x, double y, double yaw, double maxDistance) const {
    queries.bump();
    if (leavesMap(x, y, yaw)) {
      outOfMap.bump();
      return 0.0;
    }
    double lowerClearance = 0.0;
    const Fast fast = fastDecision(x, y, lowerClearance);
    if (fast == Fast::Collision) {
      fastCollision.bump();
      return 0.0;
    }
    const double border = borderDistance(x, y, yaw);
    if (options.use_fast_path && std::min(lowerClearance, border) >= maxDistance) {
      fastFree.bump();
      return maxDistance;
    }
    const double obstacles = fclObstacleDistance(x, y, yaw);
    return std::max(0.0, std::min({obstacles, border, maxDistance}));
  }
};

FootprintChecker::FootprintChecker(const Costmap& costmap, const RobotModel& robot, FootprintCheckerOptions options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  robot.validate();
  m.robot = robot;
  m.options = options;
  const OccupancyGrid& grid = costmap.grid();
  m.unknownIsObstacle = options.unknown_is_obstacle.value_or(costmap.params().unknown_is_obstacle);
  m.resolution = grid.resolution();
  m.minX = grid.originX();
  m.minY = grid.originY();
  m.maxX = grid.originX() + grid.widthMeters();
  m.maxY = grid.originY() + grid.heightMeters();
  m.width = grid.width();
  m.height = grid.height();
  // The fast path needs a field of exactly our obstacle set (border ring included).
  if (m.unknownIsObstacle == costmap.params().unknown_is_obstacle)
    m.field = costmap.distanceField();
  else
    m.field = DistanceField(grid, DistanceFieldOptions{m.unknownIsObstacle, true});
  m.obstacleCell.resize(static_cast<std::size_t>(m.width) * m.height);
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx) {
      const CellState s = grid.at(cx, cy);
      m.obstacleCell[static_cast<std::size_t>(cy) * m.width + cx] =
          s == CellState::Occupied || (m.unknownIsObstacle && s == CellState::Unknown);
    }

  // Footprint pieces.
  auto addPiece = [&m](std::shared_ptr<fcl::CollisionGeometryd> geometry, const fcl::Transform3d& local) {
    m.pieces.push_back({fcl::CollisionObjectd(std::move(geometry), local)});
  };
  if (robot.isPoint()) {
    addPiece(std::make_shared<fcl::Sphered>(kPointRadius), fcl::Transform3d::Identity());
  } else if (robot.footprint.empty()) {
    m.bodyRadius = robot.footprint_radius;
    addPiece(std::make_shared<fcl::Sphered>(robot.footprint_radius), fcl::Transform3d::Identity());
  } else {
    const Polygon2 ccw = counterClockwise(robot.footprint);
    m.bodyVertices = ccw;
    Eigen::Vector2d lo, hi;
    if (asAxisAlignedRectangle(ccw, lo, hi)) {
      fcl::Transform3d local = fcl::Transform3d::Identity();
      local.translation() = Eigen::Vector3d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.0);
      addPiece(std::make_shared<fcl::Boxd>(hi.x() - lo.x(), hi.y() - lo.y(), kSlabHeight), local);
    } else if (isConvex(ccw)) {
      addPiece(makePrism(ccw), fcl::Transform3d::Identity());
    } else {
      for (const auto& t : triangulate(ccw)) addPiece(makePrism({t[0], t[1], t[2]}), fcl::Transform3d::Identity());
    }
  }
  m.rIn = robot.isPoint() ? 0.0 : robot.inscribedRadius();
  m.rOut = robot.circumscribedRadius();

  // Obstacles: merged rectangles as boxes.
  std::vector<fcl::CollisionObjectd*> objects;
  for (const CellRect& r : occupiedRectangles(grid, m.unknownIsObstacle)) {
    auto box = std::make_shared<fcl::Boxd>((r.x1 - r.x0) * m.resolution, (r.y1 - r.y0) * m.resolution, kSlabHeight);
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = Eigen::Vector3d(m.minX + 0.5 * (r.x0 + r.x1) * m.resolution,
                                       m.minY + 0.5 * (r.y0 + r.y1) * m.resolution, 0.0);
    m.boxes.push_back(std::make_unique<fcl::CollisionObjectd>(box, tf));
    objects.push_back(m.boxes.back().get());
  }
  m.manager.registerObjects(objects);
  m.manager.setup();
}

FootprintChecker::~FootprintChecker() = default;

bool FootprintChecker::inCollision(double x, double y, double yaw) const {
  const Impl& m = *impl_;
  m.queries.bump();
  if (m.leavesMap(x, y, yaw)) {
    m.outOfMap.bump();
    return true;
  }
  double lowerClearance = 0.0;
  switch (m.fastDecision(x, y, lowerClearance)) {
    case Impl::Fast::Free: m.fastFree.bump(); return false;
    case Impl::Fast::Collision: m.fastCollision.bump(); return true;
    case Impl::Fast::Unknown: break;
  }
  return m.fclCollision(x, y, yaw);
}

double FootprintChecker::signedDistance(double x, double y, double yaw) const {
  return impl_->distance(x, y, yaw, std::numeric_limits<double>::infinity());
}

double FootprintChecker::clearance(double x, double y, double yaw, double maxDistance) const {
  return impl_->distance(x, y, yaw, std::max(0.0, maxDistance));
}

const RobotModel& FootprintChecker::robot() const { return impl_->robot; }
double FootprintChecker::inscribedRadius() const { return impl_->rIn; }
double FootprintChecker::circumscribedRadius() const { return impl_->rOut; }
std::size_t FootprintChecker::obstacleBoxCount() const { return impl_->boxes.size(); }
std::size_t FootprintChecker::footprintPieceCount() const { return impl_->pieces.size(); }
bool FootprintChecker::unknownIsObstacle() const { return impl_->unknownIsObstacle; }

FootprintCheckerStats FootprintChecker::stats() const {
  const Impl& m = *impl_;
  FootprintCheckerStats s;
  s.queries = m.queries.get();
  s.out_of_map = m.outOfMap.get();
  s.fast_free = m.fastFree.get();
  s.fast_collision = m.fastCollision.get();
  s.fcl_collide = m.fclCollide.get();
  s.fcl_distance = m.fclDistance.get();
  return s;
}

void FootprintChecker::resetStats() {
  Impl& m = *impl_;
  for (Counter* c : {&m.queries, &m.outOfMap, &m.fastFree, &m.fastCollision, &m.fclCollide, &m.fclDistance}) c->reset();
}

}  // namespace kinonav
