#pragma once
/// \file
/// A planar lidar simulated by exact ray casting on the true world: grid cells (Amanatides-Woo
/// traversal, distance to the first occupied cell's boundary) and the moving obstacles' shapes
/// (analytic ray-disc / ray-polygon intersection), with seeded Gaussian range noise.

#include "kinonav/navigation/SimWorld.h"

#include <Eigen/Core>

#include <cstdint>
#include <random>
#include <vector>

namespace kinonav {

struct LidarParams {
  double range_max = 10.0;      ///< [m]; beams without a return report range_max
  double fov = 2.0 * M_PI;      ///< field of view [rad], centred on the heading; 2 pi = full circle
  int beams = 360;              ///< number of beams (>= 1; >= 2 unless the fov is a full circle)
  double noise_std = 0.0;       ///< standard deviation of Gaussian range noise on returns [m]
};

/// One sweep (all beams at one instant), in the spirit of sensor_msgs/LaserScan.
struct LaserScan {
  static constexpr int kNoReturn = -2;  ///< nothing within range_max
  static constexpr int kStatic = -1;    ///< return from the static world (grid)

  double stamp = 0.0;
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< sensor position (world)
  double yaw = 0.0;                                  ///< sensor heading (world)
  double angle_min = 0.0;                            ///< first beam, relative to yaw
  double angle_increment = 0.0;
  double range_max = 0.0;
  std::vector<double> ranges;  ///< measured ranges (noise included); range_max for no return
  /// What each beam hit: kNoReturn, kStatic, or the index of the moving obstacle. A simulated
  /// perception label: it lets the costmap keep moving obstacles out of the persistent map.
  std::vector<int> source;

  /// World-frame angle of beam \p i.
  double beamAngle(std::size_t i) const { return yaw + angle_min + static_cast<double>(i) * angle_increment; }
  Eigen::Vector2d beamDirection(std::size_t i) const;
  /// World point where beam \p i ended (its return, or range_max along it).
  Eigen::Vector2d endpoint(std::size_t i) const { return origin + ranges[i] * beamDirection(i); }
};

class LidarSensor {
public:
  /// Throws InputError on bad parameters.
  explicit LidarSensor(LidarParams params = {}, std::uint64_t seed = 1);
  const LidarParams& params() const { return params_; }

  /// Sweeps all beams from (x, y, yaw) at time \p t.
  LaserScan scan(const SimWorld& world, double x, double y, double yaw, double t);

  /// Exact, noiseless distance along the unit direction \p dir from \p origin to the first
  /// occupied cell of \p grid (outside counts as occupied), or +inf beyond \p maxRange.
  static double castGrid(const OccupancyGrid& grid, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                         double maxRange);

private:
  LidarParams params_;
  std::mt19937_64 rng_;
};

}  // namespace kinonav
