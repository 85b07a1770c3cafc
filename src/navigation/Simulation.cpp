#include "kinonav/navigation/Simulation.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/common/ThreadCpuClock.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace kinonav {

namespace {
double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

SeriesSummary SeriesSummary::of(std::vector<double> values) {
  SeriesSummary s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  // Nearest-rank percentile: the smallest value with at least 95 % of the series at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(values.size())));
  s.p95 = values[std::max<std::size_t>(rank, 1) - 1];
  s.max = values.back();
  return s;
}

TrajectorySample toSample(const Odometry& o) {
  TrajectorySample s;
  s.t = o.stamp;
  s.x = o.x;
  s.y = o.y;
  s.yaw = o.yaw;
  s.vx = o.vx_world;
  s.vy = o.vy_world;
  s.wz = o.yaw_rate;
  const Eigen::Vector2d acceleration = PlaneRotation(o.yaw).toWorld(o.ax, o.ay);
  s.ax = acceleration.x();
  s.ay = acceleration.y();
  return s;
}

Simulation::Simulation(const SimWorld& world, const RobotModel& robot, LidarSensor& lidar, CostmapUpdater& updater,
                       Navigator& navigator, RobotBackend& robotBackend, SimulationSettings settings)
    : world_(world),
      robot_(robot),
      lidar_(lidar),
      updater_(updater),
      navigator_(navigator),
      backend_(robotBackend),
      settings_(settings) {
  const char* source = "simulation settings";
  if (!(settings_.time_limit > 0.0) || !std::isfinite(settings_.time_limit))
    throw InputError(source, "time_limit", "must be > 0, got " + std::to_string(settings_.time_limit));
  if (!(settings_.local_rate > 0.0) || !std::isfinite(settings_.local_rate))
    throw InputError(source, "local_rate", "must be > 0, got " + std::to_string(settings_.local_rate));
  const double ratio = settings_.command_rate / settings_.local_rate;
  if (!(ratio >= 1.0) || std::fabs(ratio - std::round(ratio)) > 1e-9)
    throw InputError(source, "command_rate",
                     "must be a whole multiple of local_rate (" + std::to_string(settings_.local_rate) + "), got " +
                         std::to_string(settings_.command_rate));
  if (!(settings_.clearance_cap > 0.0))
    throw InputError(source, "clearance_cap", "must be > 0, got " + std::to_string(settings_.clearance_cap));
}

void Simulation::setProgressCallback(std::function<void(double, const Navigator&)> callback, double progressPeriod) {
  progress_ = std::move(callback);
  progressPeriod_ = progressPeriod > 0.0 ? progressPeriod : 1.0;
}

SimulationReport Simulation::run() {
  SimulationReport report;
  const long ratio = std::lround(settings_.command_rate / settings_.local_rate);
  const double dt = 1.0 / settings_.command_rate;
  report.cycle_period_s = 1.0 / settings_.local_rate;
  std::vector<double> globalS, localS, costmapS, scanS, checkS, cycleS, globalCpu, localCpu;
  bool inCollision = false;
  double minClearance = settings_.clearance_cap;
  double arrivalTime = std::numeric_limits<double>::quiet_NaN();
  double nextFrame = 0.0, nextProgress = 0.0;
  std::shared_ptr<const OccupancyGrid> lastBelief;
  bool havePrevious = false;
  double prevX = 0.0, prevY = 0.0;

  for (long tick = 0;; ++tick) {
    const double t = static_cast<double>(tick) * dt;
    Odometry odometry = backend_.odometry();
    TrajectorySample estimate = toSample(odometry);
    estimate.t = t;

    const bool cycled = tick % ratio == 0 && !navigator_.arrived();
    if (cycled) {
      const auto cycleStart = std::chrono::steady_clock::now();
      const double cycleCpuStart = threadCpuSeconds();
      const LaserScan scan = lidar_.scan(world_, odometry.x, odometry.y, odometry.yaw, t);
      scanS.push_back(secondsSince(cycleStart));
      const auto mapStart = std::chrono::steady_clock::now();
      const double mapCpuStart = threadCpuSeconds();
      updater_.integrate(scan);
      updater_.clearFootprint(robot_.footprintAt(odometry.x, odometry.y, odometry.yaw));
      const std::shared_ptr<const Costmap> costmap = updater_.costmap();
      costmapS.push_back(secondsSince(mapStart));
      report.cycle_costmap_s.push_back(costmapS.back());
      report.cycle_costmap_cpu_s.push_back(threadCpuSeconds() - mapCpuStart);
      navigator_.cycle(estimate, costmap, updater_.predictedObstacles());
      const CycleRecord& record = navigator_.cycles().back();
      if (record.replanned) globalS.push_back(record.global_s), globalCpu.push_back(record.global_cpu_s);
      localS.push_back(record.local_s);
      localCpu.push_back(record.local_cpu_s);
      checkS.push_back(record.check_s);
      cycleS.push_back(secondsSince(cycleStart));
      report.cycle_cpu_s.push_back(threadCpuSeconds() - cycleCpuStart);
      if (!record.commanding && !navigator_.arrived()) ++report.zero_command_cycles;
    }
    if (navigator_.arrived() && std::isnan(arrivalTime)) arrivalTime = t;
    const bool stopRequested = stop_ && *stop_;
    const BodyVelocity command = stopRequested ? BodyVelocity{} : navigator_.command(estimate);
    backend_.setCommand(command);

    // Referee: the footprint against the true world, at this instant.
    const auto footprint = robot_.footprintAt(odometry.x, odometry.y, odometry.yaw);
    const bool collides = world_.footprintCollides(footprint, t);
    if (collides && !inCollision) {
      ++report.collisions;
      report.collision_starts.push_back(estimate);
    }
    if (collides) report.collision_time_s += dt;
    inCollision = collides;
    const double clearance = collides ? 0.0 : world_.clearance(footprint, t, settings_.clearance_cap);
    minClearance = std::min(minClearance, clearance);
    if (cycled) report.cycle_clearance_m.push_back(clearance);
    report.executed.append(estimate);
    if (std::isnan(arrivalTime) || t <= arrivalTime) {
      if (havePrevious) report.length_m += std::hypot(odometry.x - prevX, odometry.y - prevY);
    }
    prevX = odometry.x;
    prevY = odometry.y;
    havePrevious = true;

    if (settings_.frame_period > 0.0 && t + 1e-9 >= nextFrame) {
      SimulationFrame frame;
      frame.t = t;
      frame.robot = estimate;
      for (const auto& m : world_.movingObstacles()) frame.moving.push_back(m.shapeAt(t));
      frame.band = navigator_.band();
      frame.plan = navigator_.planHistory().size();
      if (!lastBelief || lastBelief->cells() != updater_.persistent().cells())
        lastBelief = std::make_shared<const OccupancyGrid>(updater_.persistent());
      frame.belief = lastBelief;
      frame.movingCells = updater_.movingCells();
      frame.status = navigator_.status();
      report.frames.push_back(std::move(frame));
      nextFrame += settings_.frame_period;
    }
    if (progress_ && t + 1e-9 >= nextProgress) {
      progress_(t, navigator_);
      nextProgress += progressPeriod_;
    }

    const bool settled = !std::isnan(arrivalTime) && t >= arrivalTime + settings_.settle_time - 1e-9;
    if (settled || stopRequested) break;
    if (t >= settings_.time_limit - 1e-9) {
      report.timeout = true;
      break;
    }

    // Effort J (eq. 4) over the tick: trapezoid of |a|^2 at the tick's ends under the new command.
    double ax0 = 0.0, ay0 = 0.0, ax1 = 0.0, ay1 = 0.0;
    const bool haveAcc = backend_.acceleration(ax0, ay0);
    backend_.advanceTo(t + dt);
    if (haveAcc && backend_.acceleration(ax1, ay1) && std::isnan(arrivalTime))
      report.effort += 0.5 * (ax0 * ax0 + ay0 * ay0 + ax1 * ax1 + ay1 * ay1) * dt;
  }

  report.arrived = navigator_.arrived();
  report.success = report.arrived && report.collisions == 0;
  report.total_time_s = report.arrived ? arrivalTime : report.executed.back().t;
  report.min_clearance_m = minClearance;
  report.replans = navigator_.replans() > 0 ? navigator_.replans() - 1 : 0;
  report.planner_failures = navigator_.failures();
  report.evasions = navigator_.evasions();
  report.error = navigator_.lastError();
  report.goal_times = navigator_.goalTimes();
  report.global_s = SeriesSummary::of(globalS);
  report.local_s = SeriesSummary::of(localS);
  report.costmap_s = SeriesSummary::of(costmapS);
  report.scan_s = SeriesSummary::of(scanS);
  report.check_s = SeriesSummary::of(checkS);
  report.cycle_s = SeriesSummary::of(cycleS);
  report.global_cpu = SeriesSummary::of(globalCpu);
  report.local_cpu = SeriesSummary::of(localCpu);
  report.costmap_cpu = SeriesSummary::of(report.cycle_costmap_cpu_s);
  report.cycle_cpu = SeriesSummary::of(report.cycle_cpu_s);
  return report;
}

}  // namespace kinonav
