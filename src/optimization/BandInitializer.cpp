#include "kinonav/optimization/BandInitializer.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace kinonav {

namespace {

using Pose = TimedElasticBand::Pose;

struct PathPoint {
  Eigen::Vector2d p;
  double t = 0.0;
  double yaw = 0.0;
};

struct Anchor {
  std::size_t index = 0;  // into the path points
  int via = -1;           // via point index, -1 for start / goal
};

constexpr double kSamePosition = 1e-9;
constexpr double kSameAngle = 1e-6;
constexpr double kCollisionPenalty = 100.0;  // [s] per pose in collision: any free candidate wins

// Candidates are timed and seeded at a fine resolution: one long segment beside short ones lets the
// discrete acceleration of eq. 23 (velocities at mid-times) jump, and would make a turn look cheap.
constexpr double kMaxStepTranslation = 0.05;  // [m]
constexpr double kMaxStepRotation = 0.05;     // [rad]
// [m] of path either side for the smoothed directions of travel: a front end's curvature jumps
// (its primitives change acceleration every few tenths of a second) would make a body facing the
// exact tangent stop at every jump (an instant change of yaw rate).
constexpr double kTangentWindows[] = {0.5};
// [m] of path over which the omni model's "face-blend" candidates turn into (and out of) the
// direction of travel while walking.
constexpr double kTurnBlends[] = {0.5, 1.5};

double unwrapNear(double angle, double reference) { return reference + normalizeAngle(angle - reference); }

BodyVelocity worldToBody(double vx, double vy, double wz, double yaw) {
  const Eigen::Vector2d v = PlaneRotation(yaw).toBody(vx, vy);
  return {v.x(), v.y(), wz};
}

std::string describe(const std::string& source, std::size_t index) {
  return source + ": sample " + std::to_string(index);
}

}  // namespace

struct BandInitializer::Candidate {
  std::string name;
  std::vector<Pose> poses;            // poses[0] is the leg's start
  std::vector<double> inputInterval;  // per segment; 0 for segments the candidate inserted (turns)
  double estimate = 0.0;
};

BandInitializer::BandInitializer(TebModel model, const TebConfig& config, const BandLimits& limits,
                                 const FootprintChecker* checker)
    : model_(model), config_(config), limits_(limits), checker_(checker) {}

double BandInitializer::collisionPenalty(const std::vector<Pose>& poses) const {
  if (!checker_) return 0.0;
  double penalty = 0.0;
  for (const Pose& q : poses)
    if (checker_->inCollision(q[0], q[1], q[2])) penalty += kCollisionPenalty;
  return penalty;
}

BandSeed BandInitializer::initialize(const Trajectory& input, const TebTask& task, bool timed,
                                     const std::string& source) const {
  if (input.empty()) throw InputError(source, "", "the initial path has no samples");
  // 1. Validated path points, consecutive duplicates merged.
  std::vector<PathPoint> points;
  const auto& samples = input.samples();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    for (double v : {s.t, s.x, s.y, s.yaw, s.vx, s.vy, s.wz})
      if (!std::isfinite(v)) throw InputError(describe(source, i), "", "non-finite value");
    if (timed && i > 0 && !(s.t > samples[i - 1].t))
      throw InputError(describe(source, i), "t", "times must strictly increase, got " + std::to_string(s.t) +
                                                     " after " + std::to_string(samples[i - 1].t));
    const PathPoint point{Eigen::Vector2d(s.x, s.y), s.t, s.yaw};
    if (!points.empty() && (point.p - points.back().p).norm() < kSamePosition &&
        std::fabs(angleDifference(point.yaw, points.back().yaw)) < kSameAngle)
      continue;
    points.push_back(point);
  }
  if (points.size() == 1) points.push_back({points[0].p, points[0].t + config_.dt_ref, points[0].yaw});
  for (std::size_t k = 0; k < task.via_points.size(); ++k) {
    const ViaPoint& v = task.via_points[k];
    const std::string field = "via point " + std::to_string(k + 1);
    if (!std::isfinite(v.x) || !std::isfinite(v.y) || (v.yaw && !std::isfinite(*v.yaw)))
      throw InputError(source, field, "non-finite coordinate");
    if (!(v.dwell >= 0.0) || !std::isfinite(v.dwell)) throw InputError(source, field, "dwell must be a time >= 0 s");
  }

  // 2. Via points: each at the nearest path point after the previous one (inserted on a segment
  //    where needed), then moved exactly onto the via point.
  std::vector<Anchor> anchors{{0, -1}};
  for (std::size_t k = 0; k < task.via_points.size(); ++k) {
    const Eigen::Vector2d target(task.via_points[k].x, task.via_points[k].y);
    const std::size_t from = anchors.back().index;
    double bestDist = std::numeric_limits<double>::infinity(), bestU = 0.0;
    std::size_t bestSeg = from;
    for (std::size_t j = from; j + 1 < points.size(); ++j) {
      const Eigen::Vector2d ab = points[j + 1].p - points[j].p;
      const double len2 = ab.squaredNorm();
      const double u = len2 > 0.0 ? std::clamp((target - points[j].p).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d = (points[j].p + u * ab - target).norm();
      if (d < bestDist - 1e-12) bestDist = d, bestSeg = j, bestU = u;
    }
    std::size_t at;
    const double segLen = (points[bestSeg + 1].p - points[bestSeg].p).norm();
    if (bestU * segLen < 1e-6) {
      at = bestSeg;
    } else if ((1.0 - bestU) * segLen < 1e-6) {
      at = bestSeg + 1;
    } else {
      const PathPoint& a = points[bestSeg];
      const PathPoint& b = points[bestSeg + 1];
      PathPoint mid{a.p + bestU * (b.p - a.p), a.t + bestU * (b.t - a.t), a.yaw + bestU * angleDifference(b.yaw, a.yaw)};
      points.insert(points.begin() + static_cast<long>(bestSeg) + 1, mid);
      at = bestSeg + 1;
    }
    if (at <= anchors.back().index) {
      // On the previous anchor (the start or another via point): give it a point of its own.
      const PathPoint copy = points[anchors.back().index];
      points.insert(points.begin() + static_cast<long>(anchors.back().index) + 1, copy);
      at = anchors.back().index + 1;
    }
    points[at].p = target;
    anchors.push_back({at, static_cast<int>(k)});
  }
  if (anchors.back().index + 1 >= points.size() && anchors.back().via >= 0)
    points.push_back(points.back());  // a via point at the goal: the goal stays a pose of its own
  anchors.push_back({points.size() - 1, -1});

  BandSeed seed;
  seed.start_time = points.front().t;
  for (const PathPoint& p : points) seed.reference.push_back(p.p);
  TrajectorySample first = samples.front();
  TrajectorySample last = samples.back();
  if (task.start_velocity) first.vx = task.start_velocity->vx, first.vy = task.start_velocity->vy, first.wz = task.start_velocity->wz;
  if (task.goal_velocity) last.vx = task.goal_velocity->vx, last.vy = task.goal_velocity->vy, last.wz = task.goal_velocity->wz;
  for (double v : {first.vx, first.vy, first.wz, last.vx, last.vy, last.wz})
    if (!std::isfinite(v)) throw InputError(source, "start/goal velocity", "non-finite value");
  const double startYaw = normalizeAngle(points.front().yaw);
  seed.start_velocity = timed ? worldToBody(first.vx, first.vy, first.wz, startYaw) : BodyVelocity{};

  // 3. Headings leg by leg.
  const bool omni = model_ == TebModel::Omni;
  const bool useInput = config_.heading_init == TebHeadingInit::Input;
  std::vector<Pose> poses;
  std::vector<double> inputInterval;  // per band segment
  std::vector<bool> retime;           // per band segment: time it afresh (not from the input)
  std::vector<double> dwellOf;        // per band segment
  std::vector<std::pair<std::size_t, int>> pins;  // band pose index, via index
  double heading = startYaw;
  poses.push_back({points[0].p.x(), points[0].p.y(), heading});
  for (std::size_t leg = 0; leg + 1 < anchors.size(); ++leg) {
    const Anchor& A = anchors[leg];
    const Anchor& B = anchors[leg + 1];
    std::optional<double> endYaw;
    if (B.via >= 0) {
      endYaw = task.via_points[static_cast<std::size_t>(B.via)].yaw;
    } else if (task.goal_yaw) {
      endYaw = task.goal_yaw;
    } else if (task.goal_yaw_from_input) {
      endYaw = last.yaw;
    }
    const std::size_t m = B.index - A.index;
    std::vector<double> arc(m + 1, 0.0);
    for (std::size_t j = 1; j <= m; ++j) arc[j] = arc[j - 1] + (points[A.index + j].p - points[A.index + j - 1].p).norm();
    const double length = arc[m];
    auto fraction = [&](std::size_t j) { return length > 1e-9 ? arc[j] / length : (m > 0 ? double(j) / m : 1.0); };
    auto interval = [&](std::size_t j) { return points[A.index + j].t - points[A.index + j - 1].t; };
    auto pose = [&](std::size_t j, double theta) {
      return Pose{points[A.index + j].p.x(), points[A.index + j].p.y(), theta};
    };

    const bool dwellAtEnds = (A.via >= 0 && task.via_points[static_cast<std::size_t>(A.via)].dwell > 0.0) ||
                             (B.via >= 0 && task.via_points[static_cast<std::size_t>(B.via)].dwell > 0.0);
    std::vector<Candidate> candidates;
    // Input headings.
    if (useInput || omni) {
      Candidate c{"input", {}, {}, 0.0};
      double theta = heading;
      c.poses.push_back(pose(0, heading));
      for (std::size_t j = 1; j <= m; ++j) {
        theta = unwrapNear(points[A.index + j].yaw, theta);
        if (j == m && endYaw) theta = unwrapNear(*endYaw, theta);
        c.poses.push_back(pose(j, theta));
        c.inputInterval.push_back(interval(j));
      }
      candidates.push_back(std::move(c));
    }
    if (!useInput) {
      // Hold the heading, blending into the required end heading.
      if (omni || length <= 1e-6) {
        Candidate c{"hold", {}, {}, 0.0};
        const double target = endYaw ? unwrapNear(*endYaw, heading) : heading;
        c.poses.push_back(pose(0, heading));
        for (std::size_t j = 1; j <= m; ++j) {
          c.poses.push_back(pose(j, heading + (target - heading) * fraction(j)));
          c.inputInterval.push_back(interval(j));
        }
        candidates.push_back(std::move(c));
      }
      // Face the direction of travel (forward, or backward when allowed), turning in place at the
      // ends; for the omni model also along the direction over +-kTangentWindows of path ("smooth"),
      // walking with a little side-slip where the exact tangent turns too abruptly. The diff-drive
      // model must head exactly along its path.
      if (length > 1e-6) {
        std::vector<double> windows{0.0};
        if (omni) windows.insert(windows.end(), std::begin(kTangentWindows), std::end(kTangentWindows));
        for (const double window : windows) {
          std::vector<double> tangent(m + 1, heading);
          double previous = heading;
          bool found = false;
          std::size_t lo = 0, hi = 0;
          for (std::size_t j = 0; j <= m; ++j) {
            while (lo < j && arc[j] - arc[lo] > window) ++lo;
            while (hi < m && arc[hi] - arc[j] < window) ++hi;
            const Eigen::Vector2d dir = points[A.index + std::max(hi, std::min(j + 1, m))].p -
                                        points[A.index + std::min(lo, j == 0 ? 0 : j - 1)].p;
            if (dir.norm() > 1e-9) {
              previous = unwrapNear(std::atan2(dir.y(), dir.x()), previous);
              if (!found)  // headings before the first motion take its direction
                for (std::size_t q = 0; q < j; ++q) tangent[q] = previous;
              found = true;
            }
            tangent[j] = previous;
          }
          for (const bool backwards : {false, true}) {
            if (backwards && (window > 0.0 || !(limits_.max_vel_x_backwards > 0.0))) continue;
            Candidate c{backwards ? "back" : (window > 0.0 ? "face-smooth-" + std::to_string(static_cast<int>(window * 100)) + "cm" : "face"), {}, {}, 0.0};
            const double flip = backwards ? M_PI : 0.0;
            c.poses.push_back(pose(0, heading));
            double theta = unwrapNear(tangent[0] + flip, heading);
            if (std::fabs(theta - heading) > 1e-3) {
              c.poses.push_back(pose(0, theta));
              c.inputInterval.push_back(0.0);
            }
            for (std::size_t j = 1; j <= m; ++j) {
              theta = unwrapNear(tangent[j] + flip, theta);
              c.poses.push_back(pose(j, theta));
              c.inputInterval.push_back(interval(j));
            }
            if (endYaw) {
              const double target = unwrapNear(*endYaw, theta);
              if (std::fabs(target - theta) > 1e-3) {
                c.poses.push_back(pose(m, target));
                c.inputInterval.push_back(0.0);
              }
            }
            candidates.push_back(std::move(c));
            // Omni: turn while walking instead of on the spot - the heading blends from the start
            // heading into the (smoothed) direction of travel over the first kTurnBlends metres of
            // the leg, and out of it into the required end heading over the last ones (the robot
            // side-steps while it turns). A 90-degree turn on the spot costs ~3.6 s at the Jueying's
            // 0.7 rad/s and 0.52 rad/s^2, time in which it can already walk. Legs from or into a
            // dwell (a pose to hold, as at the via points of paper Table III, where the omni model
            // side-steps facing the object) keep the candidates above only.
            if (!omni || backwards || window <= 0.0 || dwellAtEnds) continue;
            const double startOffset = angleDifference(heading, tangent[0]);
            const double endOffset = endYaw ? angleDifference(*endYaw, tangent[m]) : 0.0;
            for (const double blend : kTurnBlends) {
              Candidate b{"face-blend-" + std::to_string(static_cast<int>(blend * 100)) + "cm", {}, {}, 0.0};
              b.poses.push_back(pose(0, heading));
              const double base = heading - startOffset;  // tangent[0] unwrapped near the heading
              for (std::size_t j = 1; j <= m; ++j) {
                const double fromStart = std::max(0.0, 1.0 - arc[j] / blend);
                const double toEnd = std::max(0.0, 1.0 - (length - arc[j]) / blend);
                b.poses.push_back(pose(j, base + (tangent[j] - tangent[0]) + startOffset * fromStart + endOffset * toEnd));
                b.inputInterval.push_back(interval(j));
              }
              candidates.push_back(std::move(b));
            }
          }
        }
      }
    }

    // Time each candidate with the limits; boundaries: the start velocity, a dwell's stop, the goal.
    std::optional<BodyVelocity> fromV, toV;
    if (leg == 0) fromV = seed.start_velocity;
    else if (task.via_points[static_cast<std::size_t>(A.via)].dwell > 0.0) fromV = BodyVelocity{};
    const bool toGoal = B.via < 0;
    if (toGoal) {
      if (!task.free_goal_velocity) toV = BodyVelocity{};  // in each candidate's own final frame below
    } else if (task.via_points[static_cast<std::size_t>(B.via)].dwell > 0.0) toV = BodyVelocity{};
    Candidate* best = nullptr;
    for (Candidate& c : candidates) {
      // Subdivide: each piece at most kMaxStep* long, the input interval shared out.
      std::vector<Pose> fine{c.poses.front()};
      std::vector<double> fineInterval;
      for (std::size_t j = 0; j + 1 < c.poses.size(); ++j) {
        const Pose& a = c.poses[j];
        const Pose& b = c.poses[j + 1];
        const double pieces = std::max(std::hypot(b[0] - a[0], b[1] - a[1]) / kMaxStepTranslation,
                                       std::fabs(b[2] - a[2]) / kMaxStepRotation);
        const int k = std::max(1, static_cast<int>(std::ceil(pieces - 1e-9)));
        for (int q = 1; q <= k; ++q) {
          const double u = double(q) / k;
          fine.push_back({a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])});
          fineInterval.push_back(c.inputInterval[j] / k);
        }
      }
      c.poses = std::move(fine);
      c.inputInterval = std::move(fineInterval);
      if (toGoal && timed && !task.free_goal_velocity) toV = worldToBody(last.vx, last.vy, last.wz, c.poses.back()[2]);
      const std::vector<double> dt = fastestIntervals(c.poses, limits_, fromV, toV, config_.dt_min);
      for (double d : dt) c.estimate += d;
      if (timed && c.name == "input") {
        // The input keeps its own timing (see 4. below): its time is that timing, stretched where it
        // breaks a limit - TOPP on a front end's wiggly path can be far slower than a timing that
        // already (nearly) meets the limits.
        TimedElasticBand own;
        own.start(c.poses.front());
        for (std::size_t j = 1; j < c.poses.size(); ++j)
          own.append(c.poses[j], std::max({c.inputInterval[j - 1], config_.dt_min,
                                           velocityLimitedInterval(c.poses[j - 1], c.poses[j], limits_, config_.dt_min)}));
        slowDownToLimits(own, limits_, fromV.value_or(BodyVelocity{}), toV.value_or(BodyVelocity{}), !toV.has_value());
        c.estimate = std::min(c.estimate, own.duration());
      }
    }
    // The fastest candidate whose footprint stays clear (collision checks are the expensive part:
    // only as many as it takes, fastest first; all colliding: the least colliding).
    std::vector<Candidate*> order;
    for (Candidate& c : candidates) order.push_back(&c);
    std::stable_sort(order.begin(), order.end(), [](const Candidate* a, const Candidate* b) { return a->estimate < b->estimate - 1e-9; });
    for (Candidate* c : order) {
      const double penalty = collisionPenalty(c->poses);
      if (!best || c->estimate + penalty < best->estimate - 1e-9) {
        c->estimate += penalty;
        best = c;
      }
      if (penalty == 0.0) break;  // nothing slower can beat it
    }
    seed.leg_headings.push_back(best->name);

    for (std::size_t j = 1; j < best->poses.size(); ++j) {
      poses.push_back(best->poses[j]);
      inputInterval.push_back(best->inputInterval[j - 1]);
      // The input's timing only fits the input's headings; inserted turns have none.
      retime.push_back(best->name != "input" || best->inputInterval[j - 1] == 0.0);
      dwellOf.push_back(0.0);
    }
    heading = poses.back()[2];
    if (B.via >= 0) {
      pins.emplace_back(poses.size() - 1, B.via);
      const double dwell = task.via_points[static_cast<std::size_t>(B.via)].dwell;
      if (dwell > 0.0) {
        poses.push_back(poses.back());
        inputInterval.push_back(dwell);
        retime.push_back(false);
        dwellOf.push_back(dwell);
      }
    }
  }
  const std::optional<double> goalYaw =
      task.goal_yaw ? task.goal_yaw : (task.goal_yaw_from_input ? std::optional<double>(last.yaw) : std::nullopt);
  seed.goal_velocity = timed ? worldToBody(last.vx, last.vy, last.wz, poses.back()[2]) : BodyVelocity{};
  seed.goal_velocity_world = timed ? BodyVelocity{last.vx, last.vy, last.wz} : BodyVelocity{};
  seed.goal_velocity_free = task.free_goal_velocity;

  // 4. Timing: where the input's own headings were kept, the input's intervals (stretched where a
  //    velocity limit needs it); elsewhere (other headings, inserted turns, untimed paths) the
  //    fastest feasible intervals for the chosen poses.
  const std::vector<double> fastest =
      fastestIntervals(poses, limits_, seed.start_velocity,
                       task.free_goal_velocity ? std::nullopt : std::optional<BodyVelocity>(seed.goal_velocity),
                       config_.dt_min, dwellOf);
  TimedElasticBand& band = seed.band;
  band.start(poses[0], PoseFix::Pose);
  std::size_t pin = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const std::size_t seg = i - 1;
    double dt;
    if (dwellOf[seg] > 0.0) dt = dwellOf[seg];
    else if (!timed || retime[seg]) dt = fastest[seg];
    else dt = std::max({inputInterval[seg], velocityLimitedInterval(poses[i - 1], poses[i], limits_, config_.dt_min),
                        config_.dt_min});
    int via = -1;
    PoseFix fix = PoseFix::Free;
    if (pin < pins.size() && pins[pin].first == i) {
      via = pins[pin].second;
      fix = task.via_points[static_cast<std::size_t>(via)].yaw ? PoseFix::Pose : PoseFix::Position;
      ++pin;
    }
    if (dwellOf[seg] > 0.0) {
      // Both ends of a dwell hold the same pose (the heading reached there when none was asked).
      band.setFix(i - 1, PoseFix::Pose);
      fix = PoseFix::Pose;
      via = band.viaIndex(i - 1);
    }
    if (i + 1 == poses.size()) fix = goalYaw ? PoseFix::Pose : (dwellOf[seg] > 0.0 ? PoseFix::Pose : PoseFix::Position);
    band.append(poses[i], dt, fix, via, dwellOf[seg]);
  }
  return seed;
}

}  // namespace kinonav
