#include "kinonav/trajectory/Trajectory.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/common/YamlFields.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace kinonav {

BodyVelocity toBodyFrame(const TrajectorySample& s) {
  const Eigen::Vector2d v = PlaneRotation(s.yaw).toBody(s.vx, s.vy);  // eq. 22
  return {v.x(), v.y(), s.wz};
}

Trajectory::Trajectory(std::vector<TrajectorySample> samples) : samples_(std::move(samples)) {}

double Trajectory::startTime() const { return samples_.empty() ? 0.0 : samples_.front().t; }
double Trajectory::endTime() const { return samples_.empty() ? 0.0 : samples_.back().t; }
double Trajectory::duration() const { return endTime() - startTime(); }

double Trajectory::length() const {
  double len = 0.0;
  for (std::size_t i = 1; i < samples_.size(); ++i)
    len += std::hypot(samples_[i].x - samples_[i - 1].x, samples_[i].y - samples_[i - 1].y);
  return len;
}

double Trajectory::effort() const {
  double j = 0.0;
  for (std::size_t i = 1; i < samples_.size(); ++i) {
    const auto& a = samples_[i - 1];
    const auto& b = samples_[i];
    j += 0.5 * (a.ax * a.ax + a.ay * a.ay + b.ax * b.ax + b.ay * b.ay) * (b.t - a.t);
  }
  return j;
}

TrajectorySample Trajectory::sampleAt(double t) const {
  if (samples_.empty()) return {};
  if (t <= samples_.front().t) return samples_.front();
  if (t >= samples_.back().t) return samples_.back();
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double value, const TrajectorySample& s) { return value < s.t; });
  const TrajectorySample& b = *it;
  const TrajectorySample& a = *(it - 1);
  const double span = b.t - a.t;
  const double w = span > 0.0 ? (t - a.t) / span : 0.0;
  auto lerp = [w](double p, double q) { return p + w * (q - p); };
  TrajectorySample s;
  s.t = t;
  s.x = lerp(a.x, b.x);
  s.y = lerp(a.y, b.y);
  s.yaw = normalizeAngle(a.yaw + w * angleDifference(b.yaw, a.yaw));
  s.vx = lerp(a.vx, b.vx);
  s.vy = lerp(a.vy, b.vy);
  s.wz = lerp(a.wz, b.wz);
  s.ax = lerp(a.ax, b.ax);
  s.ay = lerp(a.ay, b.ay);
  return s;
}

Trajectory Trajectory::resampled(double dt) const {
  Trajectory out;
  if (samples_.empty() || !(dt > 0.0)) return *this;
  const double t0 = startTime(), t1 = endTime();
  const auto steps = static_cast<long>(std::floor((t1 - t0) / dt + 1e-9));
  for (long k = 0; k <= steps; ++k) out.append(sampleAt(t0 + k * dt));
  if (out.back().t < t1 - 1e-9) out.append(samples_.back());
  return out;
}

void Trajectory::setYawFromVelocity(double initialYaw, double minSpeed) {
  double yaw = initialYaw;
  for (auto& s : samples_) {
    if (std::hypot(s.vx, s.vy) > minSpeed) yaw = std::atan2(s.vy, s.vx);
    s.yaw = yaw;
  }
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1;
    const std::size_t b = std::min(i + 1, samples_.size() - 1);
    const double span = samples_[b].t - samples_[a].t;
    samples_[i].wz = span > 0.0 ? angleDifference(samples_[b].yaw, samples_[a].yaw) / span : 0.0;
  }
}

void Trajectory::writeCsv(const std::string& path) const {
  std::ostringstream os;
  os << "t,x,y,yaw,vx,vy,wz,ax,ay\n" << std::setprecision(10);
  for (const auto& s : samples_)
    os << s.t << ',' << s.x << ',' << s.y << ',' << s.yaw << ',' << s.vx << ',' << s.vy << ',' << s.wz << ','
       << s.ax << ',' << s.ay << '\n';
  writeFileAtomically(path, os.str());
}

Trajectory Trajectory::readCsv(const std::string& path) {
  requireFileSizeWithin(path, InputLimits::current().max_file_bytes, "KINONAV_MAX_FILE_BYTES");
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open trajectory file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path, "", "file is empty");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,x,y,yaw,vx,vy,wz,ax,ay")
    throw InputError(path, "", "line 1: expected header 't,x,y,yaw,vx,vy,wz,ax,ay', got '" + line + "'");
  Trajectory traj;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::stringstream ss(line);
    std::string cell;
    double v[9];
    int n = 0;
    while (std::getline(ss, cell, ',')) {
      if (n >= 9 || !parseFiniteDouble(cell, v[n]))
        throw InputError(path, "", "line " + std::to_string(lineNo) + ": expected 9 finite numbers, got '" + line + "'");
      ++n;
    }
    if (n != 9)
      throw InputError(path, "", "line " + std::to_string(lineNo) + ": expected 9 values, got " + std::to_string(n));
    if (!traj.empty() && !(v[0] > traj.back().t))
      throw InputError(path, "t", "line " + std::to_string(lineNo) + ": times must strictly increase");
    traj.append({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
  }
  if (traj.empty()) throw InputError(path, "", "no samples");
  return traj;
}

}  // namespace kinonav
