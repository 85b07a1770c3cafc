#pragma once
/// \file
/// The Timed Elastic Band post-optimizer with an omnidirectional quadruped model (paper sec. IV):
/// refines a timed path from a front end (kinonav::Trajectory, ompl::control::PathControl or
/// ompl::geometric::PathGeometric) into a kinonav::Trajectory with yaw. The residuals are Ceres
/// cost functions; each round's Levenberg-Marquardt is BandSolver's (banded normal equations) or,
/// with `solver: ceres`, ceres::Solve's.
///
/// B* = argmin_B sum_k gamma_k R_k(B) (eq. 24) over the band B = (poses, dT) (eq. 20) with
/// terms: robot-frame velocity and acceleration limits (eq. 21-23), minimum time, attraction to the
/// initial path, via points (pinned poses, dwells), obstacle clearance of the whole footprint,
/// yaw change (energy), forward/lateral preference, and for the diff-drive comparison model the
/// original non-holonomic constraint. Each round: autoResize, build the problem, a few
/// Levenberg-Marquardt iterations; a hard stop on the time budget.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/BandInitializer.h"
#include "kinonav/optimization/BandProfile.h"
#include "kinonav/optimization/BandTiming.h"
#include "kinonav/optimization/FootprintCircles.h"
#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/optimization/TebTask.h"
#include "kinonav/optimization/TimedElasticBand.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace ompl {
namespace control {
class PathControl;
}
namespace geometric {
class PathGeometric;
}
}  // namespace ompl

namespace kinonav {

struct OmplPathSamples;
class BandProblem;

class TebOptimizer {
public:
  /// Validates \p config (InputError); the model Auto resolves from the robot.
  explicit TebOptimizer(RobotModel robot, TebConfig config = {});

  const RobotModel& robot() const { return robot_; }
  const TebConfig& config() const { return config_; }
  TebModel model() const { return model_; }
  /// The robot's limits shrunk by the penalty margin (0 lateral for the diff model): what the
  /// initial timing uses.
  const BandLimits& limits() const { return limits_; }
  /// The circles that stand for the footprint in the obstacle term (body frame).
  const std::vector<FootprintCircle>& footprintCircles() const { return circles_; }

  /// Obstacles, kept until replaced: the smooth clearance grid of the obstacle term and the exact
  /// FootprintChecker of the heading choice and the final check. Without a costmap the band
  /// ignores obstacles (and the report says the footprint was not checked).
  void setCostmap(const Costmap& costmap);
  void clearObstacles();
  const ObstacleGrid* obstacleGrid() const { return grid_.get(); }
  const FootprintChecker* footprintChecker() const { return checker_.get(); }

  /// One shot: initialises the band from \p initial (its timing is the starting timing; its first
  /// sample's velocity the measured start velocity, its last sample's the goal velocity) and
  /// optimises it. Returns one sample per band pose (see resampled() for a dense one).
  Trajectory optimize(const Trajectory& initial, const TebTask& task = {});
  /// Any OMPL control plan (see samplesFromPath).
  Trajectory optimize(const ompl::control::PathControl& path, const TebTask& task = {});
  /// Any OMPL geometric plan (see samplesFromPath); SE(2) paths keep their goal heading.
  Trajectory optimize(const ompl::geometric::PathGeometric& path, const TebTask& task = {});

  /// Warm start for local planning at a fixed rate: the robot is at \p robotState (world-frame
  /// velocity) following \p globalPlan. When the previous band's goal and via points are still the
  /// same (within force_reinit_new_goal_*), prunes the poses already passed, moves the start to the
  /// robot and re-optimises the kept band; otherwise initialises anew from the plan.
  Trajectory replan(const Trajectory& globalPlan, const TrajectorySample& robotState, const TebTask& task = {});
  /// Whether the last replan() kept the previous band.
  bool lastReplanWasWarm() const { return lastWarm_; }
  /// The last run's start velocity (body frame of the start pose): the given one, or after a
  /// replan() the measured one with the mismatch the tracker absorbs taken out
  /// (absorbStartMismatch, kStartTrackingTolerance).
  const BodyVelocity& startVelocity() const { return startVelocity_; }

  /// Position / heading error [m, rad] the tracker may absorb at a replanned band's start
  /// (absorbStartMismatch): replan() starts from a measured velocity.
  static constexpr double kStartTrackingTolerance = 0.02;

  const TebReport& report() const { return report_; }
  const TimedElasticBand& band() const { return band_; }
  /// The last result as a continuous motion (refers to band(): valid until the next run).
  BandProfile profile() const {
    return BandProfile(band_, startVelocity_, goalVelocityOf(band_), startTime_, goalVelocityFree_);
  }
  /// The last result sampled every \p dt seconds.
  Trajectory resampled(double dt) const { return profile().resampled(dt); }

  /// R(B) = sum of squared residuals of \p band (eq. 24) with the obstacle weight of round
  /// \p round, against the last run's reference path and boundary velocities.
  double objective(const TimedElasticBand& band, int round) const;
  /// Adds every term of eq. 24 for \p band (whose poses and intervals are the parameters) to
  /// \p problem with the obstacle weight of round \p round, against the last run's reference path
  /// and boundary velocities: the problem each round solves.
  void buildProblem(BandProblem& problem, TimedElasticBand& band, int round) const;

private:
  struct Weights {
    double obstacle = 0.0;
  };
  /// Adds every term of eq. 24 for \p band to \p problem. The one place the problem is assembled.
  void buildProblem(BandProblem& problem, TimedElasticBand& band, const Weights& weights) const;
  Trajectory run(BandSeed seed, double inputDuration, double initTime);
  /// Both OMPL entry points after their path conversion (which took \p conversionTime seconds).
  Trajectory optimizeOmplSamples(const OmplPathSamples& samples, const TebTask& task, const char* source,
                                 double conversionTime);
  BandInitializer initializer() const;
  Weights weightsOfRound(int round) const;
  /// BandMerge's length for \p robot starting \p offset [m] beside \p path, within the path.
  double mergeLengthFor(const TrajectorySample& robot, double offset, const std::vector<Eigen::Vector2d>& path) const;
  /// Bounds of the merge length [m]: a robot at rest still joins over a few poses, and a large
  /// offset does not shift the band far ahead (the optimizer pulls it onto the path there).
  static constexpr double kMinMergeLength = 0.3;
  static constexpr double kMaxMergeLength = 2.0;

  RobotModel robot_;
  TebConfig config_;
  TebModel model_;
  BandLimits limits_;      // the robot's limits shrunk by the penalty margin (initial timing)
  BandLimits hardLimits_;  // the robot's limits as they are (final stretch); 0 lateral for diff
  std::vector<FootprintCircle> circles_;
  std::shared_ptr<const ObstacleGrid> grid_;
  std::shared_ptr<const FootprintChecker> checker_;

  TimedElasticBand band_;
  std::vector<Eigen::Vector2d> reference_;
  /// The goal velocity in the body frame of \p band's last pose (its heading may be free).
  BodyVelocity goalVelocityOf(const TimedElasticBand& band) const;

  BodyVelocity startVelocity_;      // body frame of the (fixed) start pose
  BodyVelocity goalVelocityWorld_;  // world frame (vx, vy) and yaw rate
  bool goalVelocityFree_ = false;
  double startTime_ = 0.0;
  TebTask task_;
  bool lastWarm_ = false;
  bool absorbStart_ = false;  // set by replan(): the start velocity is a measurement
  TebReport report_;
};

}  // namespace kinonav
