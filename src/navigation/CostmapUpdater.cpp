#include "kinonav/navigation/CostmapUpdater.h"

#include "kinonav/common/InputError.h"
#include "kinonav/navigation/Shape.h"
#include "kinonav/map/GridRay.h"

#include <Eigen/QR>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace kinonav {

CostmapUpdater::CostmapUpdater(OccupancyGrid known, RobotModel robot, CostmapUpdaterParams params)
    : persistent_(std::move(known)), robot_(std::move(robot)), params_(params) {
  const double half = 0.5 * persistent_.resolution();
  if (!(params_.clear_margin >= 0.0)) params_.clear_margin = half;
  if (!(params_.mark_depth >= 0.0)) params_.mark_depth = half;
  if (params_.distance_horizon < 0.0)
    params_.distance_horizon = params_.costmap.inflation_radius + CostmapUpdaterParams::kHorizonBeyondInflation;
  params_.costmap.distance_horizon = params_.distance_horizon;
  for (const auto& [field, value] : {std::pair<const char*, double>{"trail_time", params_.trail_time},
                                     std::pair<const char*, double>{"trail_tolerance", params_.trail_tolerance}})
    if (!(value >= 0.0) || !std::isfinite(value))
      throw InputError("costmap_updater", field, "must be >= 0, got " + std::to_string(value));
  costmap();  // validates the costmap parameters now, not at the first scan
}

namespace {
/// forEachCellOnSegment with the visitor inlined (the scan's beams cross tens of thousands of cells).
template <typename Visit>
void cellsOnSegment(const OccupancyGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b, Visit&& visit) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  GridRay ray(grid.geometry(), a, length > 0.0 ? Eigen::Vector2d(d / length) : Eigen::Vector2d::Zero());
  visit(ray.cx(), ray.cy());
  if (!(length > 0.0)) return;
  while (ray.nextBoundary() < length) {
    ray.step();
    visit(ray.cx(), ray.cy());
  }
}
}  // namespace

void CostmapUpdater::forEachCellOnSegment(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                                          const Eigen::Vector2d& b, const std::function<void(int, int)>& visit) {
  cellsOnSegment(grid, a, b, visit);
}

namespace {
/// Least-squares circle through \p points (Kasa: x^2 + y^2 + D x + E y + F = 0, linear in D, E, F).
bool fitCircle(const std::vector<Eigen::Vector2d>& points, Eigen::Vector2d& centre, double& radius) {
  if (points.size() < 5) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();  // fitted around the mean, for conditioning
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& point : points) {
    const Eigen::Vector2d p = point - mean;
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    A += row * row.transpose();
    b -= row * p.squaredNorm();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  if (!x.allFinite()) return false;
  centre = Eigen::Vector2d(-0.5 * x(0), -0.5 * x(1));
  const double r2 = centre.squaredNorm() - x(2);
  if (!(r2 > 0.0)) return false;
  radius = std::sqrt(r2);
  centre += mean;
  return centre.allFinite() && std::isfinite(radius);
}
}  // namespace

void CostmapUpdater::fitDisc(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& origin, Track& track) const {
  // The returns lie on the near side. A round body: the fitted circle (its centre beyond the
  // returns as seen from the sensor, a radius of the returns' size). Otherwise (a flat face: a
  // huge or misplaced circle) the centroid with twice the spread, which covers a round body seen
  // over at least 120 degrees of its outline (a semicircle's centroid lies 2r/pi from its centre,
  // its far side 1.64 r away; the returns reach 1.19 r).
  const double cell = persistent_.resolution();
  Eigen::Vector2d centre;
  double radius = 0.0;
  if (fitCircle(points, centre, radius) && radius <= 2.0 * track.spread + cell &&
      (centre - track.centroid).dot(track.centroid - origin) > 0.0) {
    double reach = radius;
    for (const auto& p : points) reach = std::max(reach, (p - centre).norm());
    track.centre = centre;
    track.radius = reach + params_.mark_depth + 0.5 * cell;  // the points lie mark_depth inside the body
  } else {
    track.centre = track.centroid;
    track.radius = 2.0 * track.spread + params_.mark_depth + 0.5 * cell;
  }
}

void CostmapUpdater::discVelocity(Track& track) {
  // Least-squares slope of the disc centre over the window: the fitted centre does not wander with
  // the viewpoint as the returns' centroid does, and the window averages the fit's noise.
  const auto& h = track.history;
  track.hasDiscVelocity = false;
  if (h.size() < 3 || h.back().first - h.front().first < 0.5 * kDiscVelocityWindow) return;
  double tm = 0.0;
  Eigen::Vector2d pm = Eigen::Vector2d::Zero();
  for (const auto& [t, p] : h) {
    tm += t;
    pm += p;
  }
  tm /= static_cast<double>(h.size());
  pm /= static_cast<double>(h.size());
  double stt = 0.0;
  Eigen::Vector2d stp = Eigen::Vector2d::Zero();
  for (const auto& [t, p] : h) {
    stt += (t - tm) * (t - tm);
    stp += (t - tm) * (p - pm);
  }
  if (!(stt > 0.0)) return;
  track.discVelocity = stp / stt;
  track.hasDiscVelocity = track.discVelocity.allFinite();
}

void CostmapUpdater::integrate(const LaserScan& scan) {
  OccupancyGrid& g = persistent_;
  // Every write that changes a cell, with the state it had: a cell cleared by one beam may be marked
  // again by another, so the layer changed where a cell's last state differs from its first.
  std::vector<std::pair<std::size_t, CellState>> written;
  const auto write = [&g, &written](int cx, int cy, CellState s) {
    const std::size_t index = g.geometry().index(cx, cy);
    const CellState old = g.cells()[index];
    if (old == s) return;
    written.emplace_back(index, old);
    g.set(cx, cy, s);
  };
  const auto clear = [&g, &write](int cx, int cy) {
    if (g.inside(cx, cy)) write(cx, cy, CellState::Free);
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double reach = scan.source[i] == LaserScan::kNoReturn ? scan.ranges[i] : scan.ranges[i] - params_.clear_margin;
    if (reach > 0.0) cellsOnSegment(g, scan.origin, scan.origin + reach * scan.beamDirection(i), clear);
  }
  std::vector<std::pair<int, int>> moving;
  std::map<int, std::vector<Eigen::Vector2d>> returns;  // per mover, its return points
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (scan.source[i] == LaserScan::kNoReturn) continue;
    const Eigen::Vector2d p = scan.origin + (scan.ranges[i] + params_.mark_depth) * scan.beamDirection(i);
    int cx = 0, cy = 0;
    if (!g.worldToCell(p.x(), p.y(), cx, cy)) continue;
    if (scan.source[i] == LaserScan::kStatic) {
      write(cx, cy, CellState::Occupied);
    } else {
      moving.emplace_back(cx, cy);
      returns[scan.source[i]].push_back(p);
    }
  }
  // Velocity per mover from its centroid in consecutive scans; its returns swept ahead.
  std::map<int, Track> tracks;
  for (const auto& [id, points] : returns) {
    Track track;
    for (const auto& p : points) track.centroid += p;
    track.centroid /= static_cast<double>(points.size());
    for (const auto& p : points) track.spread = std::max(track.spread, (p - track.centroid).norm());
    fitDisc(points, scan.origin, track);
    track.stamp = scan.stamp;
    const auto previous = tracks_.find(id);
    if (previous != tracks_.end() && scan.stamp > previous->second.stamp) {
      const Eigen::Vector2d v = (track.centroid - previous->second.centroid) / (scan.stamp - previous->second.stamp);
      // A light low-pass: the centroid of the visible side wanders as the viewpoint moves.
      track.velocity = previous->second.hasVelocity ? 0.5 * (v + previous->second.velocity) : v;
      track.hasVelocity = true;
      track.history = previous->second.history;
    }
    track.history.emplace_back(scan.stamp, track.centre);
    while (track.history.size() > 1 && scan.stamp - track.history.front().first > kDiscVelocityWindow + 1e-9)
      track.history.erase(track.history.begin());
    discVelocity(track);
    tracks.emplace(id, track);
    if (!track.hasVelocity || !(params_.prediction_time > 0.0)) continue;
    // Swept along the disc centre's velocity over the window once it has one: the centroid of the
    // two to four returns of a mover 9-10 m away jitters by centimetres from scan to scan, so
    // the two-scan estimate points up to 60 degrees off (measured: 0.23, -0.39 m/s for a walker
    // at 0.4, 0 m/s), and its sweep closed a 2.1 m corridor to the planner (willow_corridor_walker).
    const Eigen::Vector2d v = track.hasDiscVelocity ? track.discVelocity : track.velocity;
    const double sweep = v.norm() * params_.prediction_time;
    const int steps = static_cast<int>(std::ceil(sweep / (0.5 * g.resolution())));
    for (int k = 1; k <= steps; ++k) {
      const Eigen::Vector2d shift = v * (params_.prediction_time * k / steps);
      for (const auto& p : points) {
        int cx = 0, cy = 0;
        if (g.worldToCell(p.x() + shift.x(), p.y() + shift.y(), cx, cy)) moving.emplace_back(cx, cy);
      }
    }
  }
  tracks_ = std::move(tracks);
  // Trails: every centre seen within trail_time, kept while the mover is out of sight.
  for (const auto& [id, track] : tracks_)
    if (params_.trail_time > 0.0) trails_[id].emplace_back(track.stamp, track.centre);
  for (auto it = trails_.begin(); it != trails_.end();) {
    auto& points = it->second;
    points.erase(points.begin(), std::find_if(points.begin(), points.end(), [&](const auto& p) {
                   return scan.stamp - p.first <= params_.trail_time + 1e-9;
                 }));
    it = points.empty() ? trails_.erase(it) : std::next(it);
  }
  std::sort(moving.begin(), moving.end());
  moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
  std::stable_sort(written.begin(), written.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  bool layerChanged = false;
  for (std::size_t i = 0; i < written.size() && !layerChanged; ++i)
    layerChanged = (i == 0 || written[i].first != written[i - 1].first) && g.cells()[written[i].first] != written[i].second;
  const bool changed = moving != moving_ || layerChanged;
  moving_ = std::move(moving);
  // The costmap is rebuilt only when the belief changed (a static, fully seen world costs nothing).
  if (changed) stale_ = true;
}

void CostmapUpdater::clearFootprint(const std::vector<Eigen::Vector2d>& footprint) {
  if (footprint.empty()) return;
  Eigen::Vector2d lo = footprint.front(), hi = footprint.front();
  for (const auto& v : footprint) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  OccupancyGrid& g = persistent_;
  const double res = g.resolution();
  int x0, y0, x1, y1;
  g.worldToCell(lo.x(), lo.y(), x0, y0);
  g.worldToCell(hi.x(), hi.y(), x1, y1);
  auto overlaps = [&](int cx, int cy) {
    const Eigen::Vector2d cLo(g.originX() + cx * res, g.originY() + cy * res);
    return geometry::polygonBoxDistance(footprint, cLo, cLo + Eigen::Vector2d::Constant(res)) <= 0.0;
  };
  for (int cy = std::max(0, y0); cy <= std::min(g.height() - 1, y1); ++cy)
    for (int cx = std::max(0, x0); cx <= std::min(g.width() - 1, x1); ++cx)
      if (g.at(cx, cy) != CellState::Free && overlaps(cx, cy)) {
        g.set(cx, cy, CellState::Free);
        stale_ = true;
      }
  const std::size_t before = moving_.size();
  moving_.erase(std::remove_if(moving_.begin(), moving_.end(), [&](const auto& c) { return overlaps(c.first, c.second); }),
                moving_.end());
  if (moving_.size() != before) stale_ = true;
}

bool CostmapUpdater::movingVelocity(int id, Eigen::Vector2d& velocity) const {
  const auto it = tracks_.find(id);
  if (it == tracks_.end() || !it->second.hasVelocity) return false;
  velocity = it->second.velocity;
  return true;
}

namespace {
/// Douglas-Peucker: the points of \p in (indices first..last) that keep the polyline within
/// \p tolerance of every point dropped.
void simplify(const std::vector<std::pair<double, Eigen::Vector2d>>& in, std::size_t first, std::size_t last,
              double tolerance, std::vector<Eigen::Vector2d>& out) {
  double worst = -1.0;
  std::size_t worstIndex = first;
  for (std::size_t i = first + 1; i < last; ++i) {
    const double d = geometry::pointSegmentDistance(in[i].second, in[first].second, in[last].second);
    if (d > worst) {
      worst = d;
      worstIndex = i;
    }
  }
  if (worst > tolerance) {
    simplify(in, first, worstIndex, tolerance, out);
    simplify(in, worstIndex, last, tolerance, out);
  } else {
    out.push_back(in[last].second);
  }
}

/// Highest speed along \p points: displacement over at least \p baseline seconds (shorter
/// spans would be the disc fit's noise), or over the whole trail when it is shorter.
double peakSpeed(const std::vector<std::pair<double, Eigen::Vector2d>>& points, double baseline) {
  if (points.size() < 2) return 0.0;
  const double span = points.back().first - points.front().first;
  if (span < baseline) return span > 0.0 ? (points.back().second - points.front().second).norm() / span : 0.0;
  double best = 0.0;
  std::size_t j = 0;  // the latest point at least baseline before point i
  for (std::size_t i = 1; i < points.size(); ++i) {
    while (j + 1 < i && points[i].first - points[j + 1].first >= baseline) ++j;
    const double dt = points[i].first - points[j].first;
    if (dt >= baseline) best = std::max(best, (points[i].second - points[j].second).norm() / dt);
  }
  return best;
}
}  // namespace

std::vector<PredictedObstacle> CostmapUpdater::predictedObstacles() const {
  std::vector<PredictedObstacle> out;
  for (const auto& [id, track] : tracks_) {
    PredictedObstacle o;
    o.id = id;
    o.position = track.centre;
    o.velocity = track.hasDiscVelocity ? track.discVelocity
                                       : (track.hasVelocity ? track.velocity : Eigen::Vector2d::Zero());
    o.radius = track.radius;
    o.stamp = track.stamp;
    const auto trail = trails_.find(id);
    if (trail != trails_.end() && trail->second.size() >= 2) {
      const auto& points = trail->second;
      o.trail.push_back(points.front().second);
      simplify(points, 0, points.size() - 1, params_.trail_tolerance, o.trail);
      o.trail_tolerance = params_.trail_tolerance;
      o.trail_speed = std::max(peakSpeed(points, kTrailSpeedBaseline), o.velocity.norm());
    }
    out.push_back(o);
  }
  return out;
}

OccupancyGrid CostmapUpdater::belief() const {
  OccupancyGrid b = persistent_;
  for (const auto& [cx, cy] : moving_) b.set(cx, cy, CellState::Occupied);
  return b;
}

std::shared_ptr<const Costmap> CostmapUpdater::costmap() {
  if (stale_) {
    const auto t0 = std::chrono::steady_clock::now();
    OccupancyGrid next = belief();
    if (costmap_ && std::isfinite(params_.costmap.distance_horizon)) {
      // Boxes closer than the two recompute margins are cheaper as one.
      const int reach = costmap_->distanceField().reachCells();
      std::vector<CellBox> changed = changedCellBoxes(costmap_->grid(), next, 2 * reach);
      std::shared_ptr<Costmap> computed;
      if (spare_ && spare_.use_count() == 1 && costmap_->baseId() == spare_->id())
        computed = std::make_shared<Costmap>(std::move(*spare_), *costmap_, std::move(next), std::move(changed));
      else
        computed = std::make_shared<Costmap>(*costmap_, std::move(next), std::move(changed));
      spare_ = std::move(costmap_);
      costmap_ = std::move(computed);
    } else {
      costmap_ = std::make_shared<Costmap>(next, robot_, params_.costmap);
    }
    lastRebuildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++rebuilds_;
    stale_ = false;
  }
  return costmap_;
}

}  // namespace kinonav
