#include "kinonav/navigation/LidarSensor.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/GridRay.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinonav {

Eigen::Vector2d LaserScan::beamDirection(std::size_t i) const {
  const double a = beamAngle(i);
  return {std::cos(a), std::sin(a)};
}

LidarSensor::LidarSensor(LidarParams params, std::uint64_t seed) : params_(params), rng_(seed) {
  const char* source = "lidar parameters";
  if (!std::isfinite(params_.range_max) || !(params_.range_max > 0.0))
    throw InputError(source, "range_max", "must be > 0, got " + std::to_string(params_.range_max));
  if (!std::isfinite(params_.fov) || !(params_.fov > 0.0) || params_.fov > 2.0 * M_PI + 1e-9)
    throw InputError(source, "fov", "must be in (0, 2 pi], got " + std::to_string(params_.fov));
  const bool fullCircle = params_.fov >= 2.0 * M_PI - 1e-9;
  if (params_.beams < (fullCircle ? 1 : 2))
    throw InputError(source, "beams", "must be >= " + std::string(fullCircle ? "1" : "2") + ", got " +
                                          std::to_string(params_.beams));
  if (!std::isfinite(params_.noise_std) || params_.noise_std < 0.0)
    throw InputError(source, "noise_std", "must be >= 0, got " + std::to_string(params_.noise_std));
}

double LidarSensor::castGrid(const OccupancyGrid& grid, const Eigen::Vector2d& origin, const Eigen::Vector2d& dir,
                             double maxRange) {
  GridRay ray(grid.geometry(), origin, dir);
  if (grid.at(ray.cx(), ray.cy()) == CellState::Occupied) return 0.0;
  while (true) {
    const double t = ray.step();
    if (t > maxRange) return std::numeric_limits<double>::infinity();
    if (grid.at(ray.cx(), ray.cy()) == CellState::Occupied) return t;
  }
}

LaserScan LidarSensor::scan(const SimWorld& world, double x, double y, double yaw, double t) {
  LaserScan s;
  s.stamp = t;
  s.origin = {x, y};
  s.yaw = yaw;
  s.range_max = params_.range_max;
  const bool fullCircle = params_.fov >= 2.0 * M_PI - 1e-9;
  s.angle_increment = fullCircle ? 2.0 * M_PI / params_.beams : params_.fov / (params_.beams - 1);
  s.angle_min = fullCircle ? -M_PI : -0.5 * params_.fov;
  s.ranges.resize(params_.beams);
  s.source.resize(params_.beams);
  std::vector<Shape> moving;
  for (const auto& m : world.movingObstacles()) moving.push_back(m.shapeAt(t));
  std::normal_distribution<double> noise(0.0, params_.noise_std);
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const Eigen::Vector2d dir = s.beamDirection(i);
    double best = castGrid(world.trueGrid(), s.origin, dir, params_.range_max);
    int source = std::isfinite(best) ? LaserScan::kStatic : LaserScan::kNoReturn;
    for (std::size_t k = 0; k < moving.size(); ++k) {
      double tk = 0.0;
      if (moving[k].raycast(s.origin, dir, tk) && tk <= params_.range_max && tk < best) {
        best = tk;
        source = static_cast<int>(k);
      }
    }
    if (source == LaserScan::kNoReturn) {
      s.ranges[i] = params_.range_max;
    } else {
      const double r = params_.noise_std > 0.0 ? best + noise(rng_) : best;
      s.ranges[i] = std::clamp(r, 0.0, params_.range_max);
    }
    s.source[i] = source;
  }
  return s;
}

}  // namespace kinonav
