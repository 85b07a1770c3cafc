#pragma once
/// \file
/// The band B = (Q, tau) of eq. 20: poses s_i = (x_i, y_i, theta_i) and time intervals dT_i, with
/// the bookkeeping the optimizer needs (fixed poses, via-point pins, dwell intervals) and
/// autoResize around dt_ref.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace kinonav {

/// How a pose is held during optimisation.
enum class PoseFix : std::uint8_t {
  Free,      ///< optimised
  Position,  ///< x, y held (a via point or goal without heading); theta optimised
  Pose,      ///< x, y, theta held (start, goal or via point with heading)
};

class TimedElasticBand {
public:
  /// Headings are unwrapped along the band (theta_{i+1} - theta_i is the rotation, any size).
  using Pose = std::array<double, 3>;

  void clear();
  /// Sets the first pose (the band must be empty).
  void start(const Pose& pose, PoseFix fix = PoseFix::Pose);
  /// Appends a pose reached after \p dt; \p dwell > 0 makes that segment a dwell: both end poses are
  /// fixed and equal, and dT >= dwell.
  void append(const Pose& pose, double dt, PoseFix fix = PoseFix::Free, int viaIndex = -1, double dwell = 0.0);

  bool empty() const { return poses_.empty(); }
  std::size_t poseCount() const { return poses_.size(); }
  std::size_t segmentCount() const { return dts_.size(); }

  Pose& pose(std::size_t i) { return poses_[i]; }
  const Pose& pose(std::size_t i) const { return poses_[i]; }
  double& dt(std::size_t i) { return dts_[i]; }
  double dt(std::size_t i) const { return dts_[i]; }
  PoseFix fix(std::size_t i) const { return fix_[i]; }
  void setFix(std::size_t i, PoseFix f) { fix_[i] = f; }
  /// Index of the via point pinned at pose i, or -1.
  int viaIndex(std::size_t i) const { return via_[i]; }
  /// Required duration of segment i when it is a dwell, else 0.
  double dwell(std::size_t i) const { return dwell_[i]; }
  bool isDwell(std::size_t i) const { return dwell_[i] > 0.0; }

  double duration() const;
  /// Time of each pose from the band's start (first entry 0).
  std::vector<double> times() const;

  /// teb_local_planner's autoResize: splits intervals above dtRef + hysteresis, merges those below
  /// dtRef - hysteresis into a neighbour by dropping a free pose; never touches fixed poses or dwells.
  /// A split puts the new pose half-way in space but not in time: the time follows the speed
  /// ramping from the neighbours' speeds (\p startRate / \p goalRate at the band's ends, 0 at a
  /// dwell), so splitting an accelerating segment does not create a velocity step. Rates are
  /// |(dx, dy, kRotationScale * dtheta)| / dT. Returns whether anything changed.
  bool autoResize(double dtRef, double hysteresis, int minSamples, int maxSamples, double startRate = 0.0,
                  double goalRate = 0.0);
  /// Length scale [m] that makes rotation comparable with translation in split rates.
  static constexpr double kRotationScale = 0.5;
  /// Drops poses [0, first) and their intervals (warm start: the part the robot has passed).
  void pruneBefore(std::size_t first);

private:
  void insertPose(std::size_t at, const Pose& pose, PoseFix fix, int via);
  void erasePose(std::size_t at);

  std::vector<Pose> poses_;
  std::vector<PoseFix> fix_;
  std::vector<int> via_;
  std::vector<double> dts_;    // dts_[i]: from pose i to pose i+1
  std::vector<double> dwell_;  // per segment
};

}  // namespace kinonav
