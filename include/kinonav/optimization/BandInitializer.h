#pragma once
/// \file
/// Builds the initial band from a timed (or untimed) path: pins via points and dwells, chooses the
/// headings, and times the poses.
///
/// Headings, per leg between the start, via points and goal (omnidirectional model, heading_init
/// auto): the fastest of
///   - the input's own headings,
///   - holding the heading (blending to the leg's required final heading): side-stepping,
///   - facing the direction of travel, turning in place at the leg's ends where needed (as the
///     path's tangent, and smoothed over +-0.5 m of path: a front end's curvature jumps would
///     otherwise force a stop for the yaw rate to change),
///   - facing backwards (when the robot may walk backwards),
/// each timed with the limits (fastestIntervals); a candidate whose footprint (exact polygon) hits
/// an obstacle is penalised, so a wide robot turns to pass a gap it cannot pass sideways. The diff-drive model
/// chooses between facing forward and backward only.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/optimization/BandTiming.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebTask.h"
#include "kinonav/optimization/TimedElasticBand.h"
#include "kinonav/trajectory/Trajectory.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav {

/// The optimizer's starting point.
struct BandSeed {
  TimedElasticBand band;
  std::vector<Eigen::Vector2d> reference;  ///< the initial path, for the attraction term
  BodyVelocity start_velocity;             ///< body frame of the first pose
  BodyVelocity goal_velocity;              ///< body frame of the last pose (as initialised)
  /// The goal velocity in the world frame (vx, vy) with its yaw rate: the body-frame value follows
  /// the goal heading when that heading is free.
  BodyVelocity goal_velocity_world;
  bool goal_velocity_free = false;  ///< TebTask::free_goal_velocity
  double start_time = 0.0;
  /// Heading strategy chosen per leg ("input", "hold", "face", "face-smooth-50cm", "back").
  std::vector<std::string> leg_headings;
};

class BandInitializer {
public:
  /// \p model must be Omni or Diff; \p checker may be null (no obstacles); \p limits already
  /// shrunk by the penalty margin.
  BandInitializer(TebModel model, const TebConfig& config, const BandLimits& limits, const FootprintChecker* checker);

  /// \p timed: the input's times are a timing to start from (else only its geometry counts).
  /// Bad input (non-finite values, times not increasing, empty) is an InputError naming \p source.
  BandSeed initialize(const Trajectory& input, const TebTask& task, bool timed, const std::string& source) const;

private:
  struct Candidate;
  double collisionPenalty(const std::vector<TimedElasticBand::Pose>& poses) const;

  TebModel model_;
  TebConfig config_;
  BandLimits limits_;
  const FootprintChecker* checker_;
};

}  // namespace kinonav
