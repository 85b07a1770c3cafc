#pragma once
/// \file
/// The robot's belief of the world, built from the known map and lidar scans, and the Costmap
/// rebuilt from it for the planners.
///
/// Two layers, as Nav2's static + obstacle layers:
/// - persistent: starts as the known map (its Unknown cells stay Unknown until observed); beams
///   clear the cells they cross (free space) and mark the cell of a static return occupied, so
///   unexpected obstacles appear and removed ones disappear;
/// - moving: the cells of the latest scan's returns from moving obstacles, replaced by every scan
///   (so they clear as soon as they are no longer seen) and never written into the persistent layer.
///   Each mover's velocity is estimated from the centroid of its returns in consecutive scans and,
///   once a second of sightings is at hand, from the fitted disc centre over that window; its
///   returns are also marked where they will be over the next prediction_time seconds (swept
///   along the window's velocity, else the two-scan one), so that the planners keep clear of
///   where a mover is going, not only of where it is.
/// Within one scan all clearing happens before all marking (marks win), as in Nav2. Footprint
/// clearing (Nav2's footprint_clearing_enabled): the cells the robot's body covers are cleared in
/// both layers, since nothing but the robot can be there unless it is in collision (which the
/// referee counts); this keeps range noise and passing movers from putting the robot's own centre
/// on an inscribed cell, where no planner could start.

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/LidarSensor.h"
#include "kinonav/navigation/PredictedObstacle.h"
#include "kinonav/robot/RobotModel.h"

#include <functional>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace kinonav {

struct CostmapUpdaterParams {
  CostmapParams costmap;  ///< inflation (l2, lambda_c) and how Unknown cells count (unknown_is_obstacle)
  /// Clearing stops this far before a return [m] so range noise does not erase the obstacle;
  /// negative = half a cell.
  double clear_margin = -1.0;
  /// The marked cell is the one this far beyond the return point [m] (a return lies on the
  /// obstacle cell's boundary); negative = half a cell.
  double mark_depth = -1.0;
  /// Moving obstacles are marked along their estimated velocity this far ahead [s]; 0 = only where
  /// they are now.
  double prediction_time = 1.0;
  /// [m] the costmaps' distance horizon (CostmapParams::distance_horizon; > inflation_radius): each
  /// rebuild recomputes only the cells within it of what the scans changed. Negative = inflation
  /// radius + kHorizonBeyondInflation. The loop's decisions read distances only up to l2 (costs) or
  /// as lower bounds (fast collision paths); TEB's clearance grid keeps its own, longer horizon.
  double distance_horizon = -1.0;
  static constexpr double kHorizonBeyondInflation = 0.7;  ///< [m]
  /// Each mover's observed disc centres are kept this long [s] as its trail
  /// (PredictedObstacle::trail: where it may walk again); 0 = no trails.
  double trail_time = 20.0;
  double trail_tolerance = 0.05;  ///< the trail is simplified to within this distance [m]
};

class CostmapUpdater {
public:
  /// Throws InputError on bad parameters (via Costmap).
  CostmapUpdater(OccupancyGrid known, RobotModel robot, CostmapUpdaterParams params = {});

  /// Folds one scan into the belief (the costmap is stale when a cell changed).
  void integrate(const LaserScan& scan);
  /// Clears every cell whose square overlaps the world-frame \p footprint polygon, in both layers.
  void clearFootprint(const std::vector<Eigen::Vector2d>& footprint);

  /// The persistent layer.
  const OccupancyGrid& persistent() const { return persistent_; }
  /// Cells (cx, cy) currently marked by moving obstacles, predicted motion included (sorted, unique).
  const std::vector<std::pair<int, int>>& movingCells() const { return moving_; }
  /// Estimated velocity of moving obstacle \p id (LaserScan::source) from the last two scans that
  /// saw it; false while unknown.
  bool movingVelocity(int id, Eigen::Vector2d& velocity) const;
  /// The movers seen in the last scan as discs at constant velocity (zero while unknown), for the
  /// evasion planner: a least-squares circle through a round body's returns, else (a flat face)
  /// the returns' centroid with twice their spread as radius (see fitDisc in the source); the
  /// velocity is the least-squares slope of that centre over the last second (the returns'
  /// centroid, which the marks use, wanders as the robot's viewpoint moves). Each carries its
  /// trail over the last trail_time seconds (Douglas-Peucker to trail_tolerance) and the highest
  /// speed seen along it (displacement over at least kTrailSpeedBaseline, which averages the fit's
  /// noise).
  std::vector<PredictedObstacle> predictedObstacles() const;
  /// Persistent layer with the moving cells marked occupied: what the costmap is built from.
  OccupancyGrid belief() const;
  /// The costmap of the current belief; rebuilt only when the belief changed since the last call,
  /// and then from the previous costmap around the cells that changed. Each rebuild is a new object,
  /// so a planner may keep the one it planned on.
  std::shared_ptr<const Costmap> costmap();
  /// Wall time of the last costmap rebuild [s] and the number of rebuilds so far.
  double lastRebuildSeconds() const { return lastRebuildSeconds_; }
  std::size_t rebuilds() const { return rebuilds_; }
  const CostmapUpdaterParams& params() const { return params_; }

  /// Calls \p visit(cx, cy) for every cell (inside or outside the grid) whose square the segment
  /// [a, b] passes through, in order from a (Amanatides-Woo traversal).
  static void forEachCellOnSegment(const OccupancyGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                   const std::function<void(int, int)>& visit);

private:
  OccupancyGrid persistent_;
  RobotModel robot_;
  CostmapUpdaterParams params_;
  std::vector<std::pair<int, int>> moving_;
  /// Per mover seen in the last scan: centroid of its returns, the scan time, the velocity estimate.
  struct Track {
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    double stamp = 0.0;
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
    bool hasVelocity = false;
    double spread = 0.0;  ///< largest distance of a return from the centroid [m]
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< of the disc covering the mover
    double radius = 0.0;
    std::vector<std::pair<double, Eigen::Vector2d>> history;  ///< (stamp, centre) over the velocity window
    Eigen::Vector2d discVelocity = Eigen::Vector2d::Zero();     ///< of the disc centre, over the window
    bool hasDiscVelocity = false;
  };
  std::map<int, Track> tracks_;
  /// Per mover: (stamp, disc centre) of every scan that saw it within trail_time, oldest first;
  /// kept while it is out of sight.
  std::map<int, std::vector<std::pair<double, Eigen::Vector2d>>> trails_;
  static constexpr double kTrailSpeedBaseline = 1.0;  ///< [s]
  void fitDisc(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& origin, Track& track) const;
  static void discVelocity(Track& track);
  static constexpr double kDiscVelocityWindow = 1.0;  ///< [s]
  std::shared_ptr<Costmap> costmap_;
  /// The costmap before costmap_ (costmap_ was computed from it): its storage is reused for the
  /// next one when nobody else holds it any more.
  std::shared_ptr<Costmap> spare_;
  bool stale_ = true;
  double lastRebuildSeconds_ = 0.0;
  std::size_t rebuilds_ = 0;
};

}  // namespace kinonav
