#pragma once
/// \file
/// The TEB post-optimizer (TebOptimizer, omnidirectional or diff-drive model) as the navigator's
/// local planner: at every cycle it re-optimises the band over the horizon of the global trajectory
/// from the estimated state, warm-starting from the previous band (TebOptimizer::replan) while the
/// band's end stays put (a moved end starts a fresh band from the reference) and the warm band is
/// not much slower than the plan, against the latest costmap. The band is handed on resampled every sample_period as a continuous motion.
///
/// Local window: the optimizer's obstacle grid (a distance field with bicubic interpolation) is
/// built on the part of the costmap around the band only: the start and the reference plus
/// window_margin, rebuilt when the costmap changes or the band leaves it (its edge counts as an
/// obstacle for the optimizer, so the margin keeps it beyond the obstacle terms' reach).
///
/// Timing (retime, default on): the band handed on keeps the optimizer's geometry (poses and
/// headings) but is timed afresh by the time-optimal parameterisation under the robot's limits
/// (fastestIntervals, the measured start velocity, at rest at the goal, free at a horizon's end)
/// whenever that is faster. The optimizer's own timing is a compromise of a few iterations
/// warm-started from the previous band and the global plan's (slower) timing, so its first second
/// is slower than the limits allow and the robot would creep in open space. Timing does not move a
/// pose, so the clearance the optimizer found is kept.
///
/// Safety check: a band whose footprint (FootprintChecker, exact) collides with the costmap's
/// obstacles within `safety_horizon` seconds is a failure (the navigator then stops the robot and
/// the blocked plan is replanned); poses are only checked while the robot itself is clear, so a
/// robot already touching an inflated obstacle may still move away.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/robot/RobotModel.h"

#include <memory>

namespace kinonav {

class TebLocalPlanner : public LocalPlanner {
public:
  TebLocalPlanner(RobotModel robot, TebConfig config, double samplePeriod = 0.05, double safetyHorizon = 1.5,
                  double windowMargin = 2.0, bool retime = true);

  std::string name() const override;
  LocalPlanResult optimize(const LocalPlanRequest& request) override;
  void reset() override;
  const TebOptimizer& optimizer() const { return *teb_; }
  /// How often a warm band was replaced by a fresh one: the band handed on (drivenBand()) slower
  /// than kSlowBandFactor x the plan (+ kSlowBandSlack), or hesitating (see hesitates()).
  std::size_t coldRestarts() const { return coldRestarts_; }
  /// Whether \p band, starting at \p start with the robot at rest (below kAtRestSpeed), gets less
  /// than a quarter of the way (distance and turn) that the acceleration limits allow from rest
  /// within kHesitationWindow, while it does not end within twice that.
  bool hesitates(const Trajectory& band, const TrajectorySample& start) const;

  static constexpr double kSlowBandFactor = 1.5;
  static constexpr double kSlowBandSlack = 2.0;     ///< [s]
  static constexpr double kHesitationWindow = 0.5;  ///< [s]
  static constexpr double kAtRestSpeed = 0.05;      ///< [m/s], [rad/s]

  /// The optimizer's last band timed at the limits (see the file comment), sampled every sample
  /// period from \p start; empty when the optimizer's own timing is as fast.
  Trajectory retimedBand(const TrajectorySample& start, bool endsAtRest) const;

  /// The band handed on: retimedBand() when retiming is on and faster, else the optimizer's own
  /// band, sampled every sample period.
  Trajectory drivenBand(const TrajectorySample& start, bool endsAtRest) const;

private:
  /// A new optimizer (no warm start) on the current obstacle grid.
  void freshOptimizer();

  RobotModel robot_;
  TebConfig config_;
  double samplePeriod_;
  double safetyHorizon_;
  double windowMargin_;
  bool retime_;
  std::unique_ptr<TebOptimizer> teb_;
  std::uint64_t sourceId_ = 0;                      ///< Costmap::id() of the costmap the window was cut from
  std::shared_ptr<const Costmap> window_;           ///< the local window the optimizer sees
  CellBox windowCells_;                             ///< the window's cells in the source costmap's grid
  Eigen::Vector2d windowLo_ = Eigen::Vector2d::Zero(), windowHi_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d lastEnd_ = Eigen::Vector2d::Zero();
  bool haveEnd_ = false;
  std::size_t coldRestarts_ = 0;
};

}  // namespace kinonav
