#include "kinonav/optimization/TimedElasticBand.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

void TimedElasticBand::clear() {
  poses_.clear();
  fix_.clear();
  via_.clear();
  dts_.clear();
  dwell_.clear();
}

void TimedElasticBand::start(const Pose& pose, PoseFix fix) {
  if (!poses_.empty()) throw std::logic_error("TimedElasticBand::start on a non-empty band");
  poses_.push_back(pose);
  fix_.push_back(fix);
  via_.push_back(-1);
}

void TimedElasticBand::append(const Pose& pose, double dt, PoseFix fix, int viaIndex, double dwell) {
  if (poses_.empty()) throw std::logic_error("TimedElasticBand::append before start");
  poses_.push_back(pose);
  fix_.push_back(fix);
  via_.push_back(viaIndex);
  dts_.push_back(dt);
  dwell_.push_back(dwell);
}

double TimedElasticBand::duration() const {
  double t = 0.0;
  for (double d : dts_) t += d;
  return t;
}

std::vector<double> TimedElasticBand::times() const {
  std::vector<double> t(poses_.size(), 0.0);
  for (std::size_t i = 0; i < dts_.size(); ++i) t[i + 1] = t[i] + dts_[i];
  return t;
}

void TimedElasticBand::insertPose(std::size_t at, const Pose& pose, PoseFix fix, int via) {
  poses_.insert(poses_.begin() + static_cast<long>(at), pose);
  fix_.insert(fix_.begin() + static_cast<long>(at), fix);
  via_.insert(via_.begin() + static_cast<long>(at), via);
}

void TimedElasticBand::erasePose(std::size_t at) {
  poses_.erase(poses_.begin() + static_cast<long>(at));
  fix_.erase(fix_.begin() + static_cast<long>(at));
  via_.erase(via_.begin() + static_cast<long>(at));
}

namespace {

double progress(const TimedElasticBand::Pose& a, const TimedElasticBand::Pose& b) {
  return std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                   TimedElasticBand::kRotationScale * TimedElasticBand::kRotationScale * (b[2] - a[2]) * (b[2] - a[2]));
}

// Time at which half the progress is made when the rate ramps linearly from u0 to u1 over T with
// mean rate D / T (both ends rescaled to that mean).
double halfProgressTime(double u0, double u1, double T) {
  const double sum = u0 + u1;
  if (!(sum > 1e-12) || !(T > 0.0)) return 0.5 * T;
  const double mean = 0.5 * sum;  // rescale so the ramp covers the segment exactly: mean rate 1
  u0 /= mean, u1 /= mean;
  // u0 tau + (u1 - u0) tau^2 / (2T) = T / 2
  const double a = (u1 - u0) / (2.0 * T), b = u0, c = -0.5 * T;
  double tau;
  if (std::fabs(a) < 1e-12) tau = -c / b;
  else tau = (-b + std::sqrt(std::max(b * b - 4.0 * a * c, 0.0))) / (2.0 * a);
  return std::clamp(tau, 0.25 * T, 0.75 * T);
}

}  // namespace

bool TimedElasticBand::autoResize(double dtRef, double hysteresis, int minSamples, int maxSamples, double startRate,
                                  double goalRate) {
  bool changedAny = false;
  auto rate = [&](std::size_t seg) { return progress(poses_[seg], poses_[seg + 1]) / dts_[seg]; };
  for (int pass = 0; pass < 100; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < dts_.size(); ++i) {
      if (dwell_[i] > 0.0) continue;
      if (dts_[i] > dtRef + hysteresis && static_cast<int>(poses_.size()) < maxSamples) {
        // Split: a free pose half-way in space (headings are unwrapped, so the mean is the mid
        // rotation), the time shared out as the neighbours' speeds say.
        const double mean = rate(i);
        const double entry = i == 0 ? startRate : (dwell_[i - 1] > 0.0 ? 0.0 : rate(i - 1));
        const double exit = i + 1 == dts_.size() ? goalRate : (dwell_[i + 1] > 0.0 ? 0.0 : rate(i + 1));
        // Neither half may fall below the merge threshold (the two would undo each other).
        const double lower = std::min(dtRef - hysteresis, 0.5 * dts_[i]);
        const double first =
            std::clamp(halfProgressTime(0.5 * (entry + mean), 0.5 * (mean + exit), dts_[i]), lower, dts_[i] - lower);
        const Pose& a = poses_[i];
        const Pose& b = poses_[i + 1];
        const Pose mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
        insertPose(i + 1, mid, PoseFix::Free, -1);
        const double second = dts_[i] - first;
        dts_[i] = first;
        dts_.insert(dts_.begin() + static_cast<long>(i) + 1, second);
        dwell_.insert(dwell_.begin() + static_cast<long>(i) + 1, 0.0);
        changed = true;
      } else if (dts_[i] < dtRef - hysteresis && static_cast<int>(poses_.size()) > minSamples) {
        // Merge with the next interval by dropping pose i+1, else with the previous by dropping pose i.
        if (i + 1 < dts_.size() && fix_[i + 1] == PoseFix::Free && dwell_[i + 1] == 0.0) {
          dts_[i] += dts_[i + 1];
          dts_.erase(dts_.begin() + static_cast<long>(i) + 1);
          dwell_.erase(dwell_.begin() + static_cast<long>(i) + 1);
          erasePose(i + 1);
          changed = true;
        } else if (i > 0 && fix_[i] == PoseFix::Free && dwell_[i - 1] == 0.0) {
          dts_[i - 1] += dts_[i];
          dts_.erase(dts_.begin() + static_cast<long>(i));
          dwell_.erase(dwell_.begin() + static_cast<long>(i));
          erasePose(i);
          changed = true;
        }
      }
    }
    changedAny |= changed;
    if (!changed) break;
  }
  return changedAny;
}

void TimedElasticBand::pruneBefore(std::size_t first) {
  if (first == 0) return;
  if (first >= poses_.size()) throw std::out_of_range("TimedElasticBand::pruneBefore past the last pose");
  const auto n = static_cast<long>(first);
  poses_.erase(poses_.begin(), poses_.begin() + n);
  fix_.erase(fix_.begin(), fix_.begin() + n);
  via_.erase(via_.begin(), via_.begin() + n);
  dts_.erase(dts_.begin(), dts_.begin() + n);
  dwell_.erase(dwell_.begin(), dwell_.begin() + n);
}

}  // namespace kinonav
