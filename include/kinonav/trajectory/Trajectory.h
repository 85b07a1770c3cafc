#pragma once
/// \file
/// Timed trajectories: samples t, x, y, yaw, vx, vy, wz, ax, ay in the world frame (REP-103).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav {

/// One timed state. Velocities and accelerations are in the world frame; wz is the yaw rate.
struct TrajectorySample {
  double t = 0.0;
  double x = 0.0, y = 0.0, yaw = 0.0;
  double vx = 0.0, vy = 0.0, wz = 0.0;
  double ax = 0.0, ay = 0.0;
};

/// Velocity in the robot's body frame (x forward, y left) of a world-frame sample (eq. 22).
struct BodyVelocity {
  double vx = 0.0, vy = 0.0, wz = 0.0;
};
BodyVelocity toBodyFrame(const TrajectorySample& s);

/// A time-ordered sequence of samples. Times start anywhere and strictly increase.
class Trajectory {
public:
  Trajectory() = default;
  explicit Trajectory(std::vector<TrajectorySample> samples);

  const std::vector<TrajectorySample>& samples() const { return samples_; }
  std::vector<TrajectorySample>& samples() { return samples_; }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const TrajectorySample& front() const { return samples_.front(); }
  const TrajectorySample& back() const { return samples_.back(); }
  void append(const TrajectorySample& s) { samples_.push_back(s); }

  double startTime() const;
  double endTime() const;
  double duration() const;
  /// Planar path length sum |p_{k+1} - p_k|.
  double length() const;
  /// Effort J = integral of |a|^2 dt (eq. 4), trapezoidal over the samples' ax, ay.
  double effort() const;

  /// State at time \p t (clamped to the time range): linear interpolation of every field, yaw
  /// along the shorter arc.
  TrajectorySample sampleAt(double t) const;
  /// Samples every \p dt from startTime() to endTime() (the end sample always included).
  Trajectory resampled(double dt) const;
  /// Fills yaw from the direction of travel where the speed exceeds \p minSpeed (held otherwise),
  /// and wz by finite differences. Used for front ends that plan position only.
  void setYawFromVelocity(double initialYaw, double minSpeed = 1e-3);

  /// Writes "t,x,y,yaw,vx,vy,wz,ax,ay" CSV atomically.
  void writeCsv(const std::string& path) const;
  /// Reads the CSV written by writeCsv(); bad content is an InputError naming file and line.
  static Trajectory readCsv(const std::string& path);

private:
  std::vector<TrajectorySample> samples_;
};

}  // namespace kinonav
