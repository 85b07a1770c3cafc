// Kinodynamic A*'s omni planning model: how the search uses OmniMotion (primitives and their
// exact limit check), OmniHeuristic and the guidance jump; its shots are AnalyticExpansion's. The
// search itself is KinodynamicAStar.cpp.

#include "kinonav/planning/KinodynamicAStar.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/planning/KinodynamicObjective.h"
#include "kinonav/planning/OmniArcShot.h"
#include "kinonav/planning/OmniGoal.h"
#include "kinonav/planning/OmniLineShot.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniPropagator.h"
#include "kinonav/planning/PrimitiveLattice.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinonav {

namespace {
constexpr double kEps = 1e-9;
constexpr std::uint32_t kNone_ = CellIndex::kNone;
/// Turns on the spot that may end in their parent's cell, in a row: from rest at acc_lim_theta 0.52
/// rad/s^2 three primitives of 0.5 s turn 0.59 rad, out of a yaw cell of pi/8.
constexpr int kMaxInCellTurns = 3;
/// Body forward velocity cell of the retry with velocity cells [m/s].
constexpr double kRetryVelocityCell = 0.4;

double planarSpeed(const double* x) { return std::sqrt(x[3] * x[3] + x[4] * x[4]); }
}  // namespace

void KinodynamicAStar::prepareOmni() {
  omni_ = nullptr;
  omniHeuristic_.reset();
  omniTargets_.clear();
  omniJumpsTried_.clear();
  // The costmap may have changed since the last solve: F and clear radii are looked up anew.
  omniStartSoftCost_.clear();
  omniClearRadius_.clear();
  const OmniPropagator* propagator = omniPropagatorOf(*siC_);
  if (model_ == "omni" && propagator == nullptr)
    throw ompl::Exception("KinodynamicAStar: model 'omni' needs the omni problem (an OmniPropagator over x, y, yaw, "
                          "vx, vy, wz); this problem is a double integrator");
  if (model_ == "isotropic" && propagator != nullptr)
    throw ompl::Exception("KinodynamicAStar: model 'isotropic' needs a double-integrator problem; this problem is "
                          "the omni one (OmniPropagator)");
  if (propagator == nullptr) return;
  omni_ = &propagator->motion();
  const OmniLimits& l = omni_->limits();

  // Body-frame lattice: mu steps of acc_lim_x, one step of acc_lim_y and of acc_lim_theta per side.
  std::vector<std::vector<double>> axes(3);
  latticeStep_.assign(3, 0.0);
  axes[0] = latticeAxis(-l.acc_lim_x, l.acc_lim_x, mu_, latticeStep_[0]);
  axes[1] = latticeAxis(-l.acc_lim_y, l.acc_lim_y, 1, latticeStep_[1]);
  axes[2] = latticeAxis(-l.acc_lim_theta, l.acc_lim_theta, 1, latticeStep_[2]);
  primitives_ = latticeProduct(axes);
  for (int i = 0; i < 3; ++i) {
    uLow_[i] = std::max(uLow_[i], -axes[i].back());
    uHigh_[i] = std::min(uHigh_[i], axes[i].back());
  }

  // Cells: x, y, yaw and the yaw rate in yaw_rate_cells cells (default 3: turning right, not,
  // left), or also the body forward velocity at velocity_resolution > 0 (on the real maps of
  // bench_micro fine velocity cells multiply the expansions by about 2.4). Without yaw-rate cells
  // (yaw_rate_cells 1) a primitive that starts a turn (alpha tau = 0.26 rad/s, 0.07 rad of yaw)
  // ends in the cell of its twin that does not turn, which costs less effort and takes the cell:
  // the search cannot start a turn where it moves less than a cell per primitive (the demo's plan
  // crawled through a gap at 0.26 m/s with its heading 0.6 rad off the way, capped by max_vel_y).
  effVelocityResolution_ = velocityResolution_ > 0.0 ? velocityResolution_ : (omniVelocityCells_ ? kRetryVelocityCell : 0.0);
  const unsigned int yawRateCells = effVelocityResolution_ > 0.0 ? std::max(3u, yawRateCells_) : yawRateCells_;
  omniCell_[0] = effVelocityResolution_;
  omniCell_[1] = yawRateCells > 1 ? 2.0 * l.max_vel_theta / yawRateCells : 0.0;
  omniCell_[2] = yawResolution_;
  radix_.assign(6, 1);
  long double total = 1.0L;
  for (int i = 0; i < 2; ++i) {
    radix_[i] = static_cast<std::uint64_t>(std::floor((posHigh_[i] - posLow_[i]) / effResolution_)) + 1;
    total *= radix_[i];
  }
  radix_[2] = static_cast<std::uint64_t>(std::ceil(2.0 * M_PI / yawResolution_));
  total *= radix_[2];
  if (omniCell_[0] > 0.0) {
    radix_[3] = static_cast<std::uint64_t>(std::floor((l.max_vel_x + l.max_vel_x_backwards) / omniCell_[0])) + 1;
    total *= radix_[3];
  }
  if (omniCell_[1] > 0.0) {
    radix_[4] = yawRateCells;
    total *= radix_[4];
  }
  if (total > 9.0e18L)
    throw ompl::Exception("KinodynamicAStar: resolution too fine for the state bounds (more than 2^63 cells)");
  keySpace_ = static_cast<std::uint64_t>(total);

  // The planar speed bound of the heuristic and the geodesic bound is the limit box's own.
  effMaxSpeed_ = l.maxPlanarSpeed();
  omniHeuristic_ = std::make_unique<OmniHeuristic>(effRho_, l);
  const auto* goal = dynamic_cast<const OmniGoal*>(pdef_->getGoal().get());
  for (GoalTarget& t : targets_) {
    OmniTarget o;
    o.x = t.state[0];
    o.y = t.state[1];
    o.yaw = t.state[2];
    o.yaw_free = goal != nullptr && goal->spec().yaw_free;
    o.vx = t.state[3];
    o.vy = t.state[4];
    o.wz = t.state[5];
    t.freeVelocity = t.freeVelocity || (goal != nullptr && goal->velocityFree());
    o.velocity_free = t.freeVelocity;
    omniTargets_.push_back(o);
  }
}

bool KinodynamicAStar::omniRetryWithVelocityCells(std::uint32_t solution) {
  if (omni_ == nullptr || omniVelocityCells_ || omniCell_[0] > 0.0 || solution != kNone_ ||
      bestShotEnd_ != kNone_ || termination_ != SearchTermination::OpenListExhausted)
    return false;
  OMPL_INFORM("%s: the search ran dry; repeating it with velocity cells", getName().c_str());
  omniVelocityCells_ = true;
  return true;
}

bool KinodynamicAStar::omniCellKey(const double* x, std::uint64_t& key) const {
  key = 0;
  std::uint64_t mult = 1;
  const auto cellOf = [](double offset, double size, std::uint64_t cells) {
    const double c = offset / size;
    return c <= 0.0 ? std::uint64_t{0} : std::min(static_cast<std::uint64_t>(c), cells - 1);
  };
  const OmniLimits& l = omni_->limits();
  if (omniCell_[0] > 0.0) {
    double vbx = 0.0, vby = 0.0;
    OmniMotion::bodyVelocity(x, vbx, vby);
    key += cellOf(vbx + l.max_vel_x_backwards, omniCell_[0], radix_[3]) * mult;
    mult *= radix_[3];
  }
  if (omniCell_[1] > 0.0) {
    key += cellOf(x[5] + l.max_vel_theta, omniCell_[1], radix_[4]) * mult;
    mult *= radix_[4];
  }
  key += cellOf(x[2] + M_PI, omniCell_[2], radix_[2]) * mult;
  mult *= radix_[2];
  const double inv = 1.0 / effResolution_;
  for (unsigned int i = 0; i < 2; ++i) {
    const double c = (x[i] - posLow_[i]) * inv;
    if (!(c >= 0.0) || c >= static_cast<double>(radix_[i])) return false;
    key += static_cast<std::uint64_t>(c) * mult;
    mult *= radix_[i];
  }
  return true;
}

double KinodynamicAStar::omniHeuristic(const double* x, double tGeo, double timeAndSoft, double softAlone) {
  double best = std::numeric_limits<double>::infinity();
  for (const OmniTarget& t : omniTargets_) best = std::min(best, omniHeuristic_->lowerBound(x, t, tGeo));
  // effort + rho T >= best and rho_c integral F ds >= softAlone: separate terms of the cost (eq. 19).
  return std::max(best + softAlone, timeAndSoft);
}

const OmniFrame& KinodynamicAStar::omniFrameOf(const double* x) {
  // Every primitive of one expansion starts from the same state: one sincos for all of them.
  if (!std::equal(x, x + 6, omniFrameState_)) {
    std::copy(x, x + 6, omniFrameState_);
    omniFrame_ = OmniFrame::of(x);
  }
  return omniFrame_;
}

const OmniTurn& KinodynamicAStar::omniTurnOf(const double* x, const OmniFrame& f, double alpha, double t) {
  const double key[8] = {x[0], x[1], x[2], x[3], x[4], x[5], alpha, t};
  if (!std::equal(key, key + 8, omniTurnKey_)) {
    std::copy(key, key + 8, omniTurnKey_);
    omniTurn_ = OmniTurn::of(x, f, alpha, t);
  }
  return omniTurn_;
}

double KinodynamicAStar::omniStartSoftCost(const double* x) {
  return omniStartSoftCost_.at(x, [&] { return objective_->costmap()->softCost(x[0], x[1]); });
}

double KinodynamicAStar::omniClearRadius(const double* x) {
  return omniClearRadius_.at(x, [&] { return clearanceChecker_->clearRadius(x[0], x[1]); });
}

bool KinodynamicAStar::omniCheckMotion(const double* from, const double* u, double duration, double* end,
                                       double& cost) {
  const OmniFrame& f = omniFrameOf(from);
  if (!omni_->controlAllowed(u) || !omni_->velocityAllowed(from, f, u, duration)) return false;
  OmniMotion::integrate(from, f, u, duration, end);
  const double effortTime = OmniMotion::effort(from, f, u, duration) + effRho_ * duration;
  return omniCheckIntegrated(from, f, u, duration, end, effortTime, cost);
}

bool KinodynamicAStar::omniCheckIntegrated(const double* from, const OmniFrame& f, const double* u, double duration,
                                           const double* end, double effortTime, double& cost, double startSoftCost) {
  if (!positionInBounds(end)) return false;
  cost = effortTime;  // eq. 8 with the world-frame effort
  // |p(t) - p0| <= (largest planar speed) t, largest at an end (|v| = |v_b|, affine): the disc test
  // of the isotropic model holds as it is.
  const double vmax = std::max(planarSpeed(from), planarSpeed(end));
  const double r = vmax * duration;
  const bool inBounds = from[0] - r >= posLow_[0] && from[0] + r <= posHigh_[0] && from[1] - r >= posLow_[1] &&
                        from[1] + r <= posHigh_[1];
  const bool clear = clearanceChecker_ != nullptr && inBounds && omniClearRadius(from) > r;
  if (!clear) {
    // The samples come from sampleBetween's interpolation of integrate()'s end, or, for a motion
    // whose interpolation error bound exceeds a quarter millimetre (long turning shot pieces: it
    // grows as t^4), from integrate() itself; their error (with the quadrature's, below 1e-5 m) is
    // the bend's offset.
    ChordBend bend;
    bend.accel = OmniMotion::maxWorldAcceleration(from, end, u);
    const double interpolation = OmniMotion::sampleBetweenError(from, end, u, duration);
    const bool integrated = interpolation > 2.5e-4;
    bend.offset = (integrated ? 0.0 : interpolation) + 1e-5;
    const double fromRadius = clearanceChecker_ != nullptr ? omniClearRadius(from) : 0.0;
    if (!motionSamplesValid(from, duration, vmax, bend, fromRadius, [&](double s, double* x) {
          if (s >= duration)
            std::copy(end, end + 6, x);
          else if (integrated)
            OmniMotion::integrate(from, f, u, s, x);
          else
            OmniMotion::sampleBetween(from, end, duration, s, x);
        }))
      return false;
  }
  // The soft cost only for motions that survive (eq. 19: effort and time + rho_c soft cost, as
  // omniPrimitiveCost adds them, with the end and effort already known).
  if (objective_ != nullptr && objective_->hasSoftCost())
    cost = effortTime + objective_->rhoC() * objective_->omniSoftCost(from, f, u, duration, end, startSoftCost);
  return true;
}

void KinodynamicAStar::omniTryPrimitive(std::uint32_t parent, const double* u, double duration) {
  double from[6], end[6];
  std::copy(stateOf(parent), stateOf(parent) + 6, from);  // values_ may grow below
  const double g0 = nodes_[parent].g;
  const OmniFrame& f = omniFrameOf(from);
  // Cheap rejections before any validity check: limits, closed or cheaper cell.
  if (!omni_->controlAllowed(u) || !omni_->velocityAllowed(from, f, u, duration)) return;
  OmniMotion::integrate(from, f, omniTurnOf(from, f, u[2], duration), u, duration, end);
  std::uint64_t key = 0;
  if (!cellKey(end, key)) return;
  // A turn on the spot (pure yaw acceleration) from rest stays in its cell for several
  // primitives: without these nodes the robot could not turn where it cannot walk.
  // Only in the retry of a search that ran dry: where the robot can walk, the first search finds
  // better plans without them (the greedy search would otherwise spin at its start).
  if (omniVelocityCells_ && key == nodes_[parent].cell && u[0] == 0.0 && u[1] == 0.0 && u[2] != 0.0) {
    int depth = 0;
    for (std::uint32_t i = parent; nodes_[i].kind == NodeKind::InCellTurn; i = nodes_[i].parent) ++depth;
    if (depth >= kMaxInCellTurns) return;
    double cost = 0.0;
    const double effortTime = OmniMotion::effort(from, f, u, duration) + effRho_ * duration;
    if (!omniCheckIntegrated(from, f, u, duration, end, effortTime, cost)) return;
    const double h = heuristic(end);
    if (h == std::numeric_limits<double>::infinity()) return;
    const std::uint32_t child = addNode(end, u, duration, parent, g0 + cost, NodeKind::InCellTurn);
    nodes_[child].cell = key;
    nodes_[child].h = h;
    pushOpen(child);
    noteGenerated(child);
    return;
  }
  const std::uint32_t existing = cells_.find(key);
  const double effortTime = OmniMotion::effort(from, f, u, duration) + effRho_ * duration;
  if (existing != kNone_ && ((nodes_[existing].closed && !anytime_) || g0 + effortTime >= nodes_[existing].g))
    return;
  double cost = 0.0;
  const bool soft = objective_ != nullptr && objective_->hasSoftCost();
  if (!omniCheckIntegrated(from, f, u, duration, end, effortTime, cost, soft ? omniStartSoftCost(from) : NAN)) return;
  admitPrimitive(parent, u, duration, end, g0 + cost, key, existing);
}

bool KinodynamicAStar::omniLineOfSight(const double* from, double gx, double gy) {
  // March along the segment: by the clear radius where the distance field vouches for a disc
  // (sphere tracing), else by the collision resolution with a validity check at each point.
  // Sampled, not continuous: a filter for the jumps' waypoints and the line shots, whose pieces
  // then pass checkMotion (the continuous centre test). Walking the segment's cells here too made
  // the jumps stop at nearer waypoints (omni warehouse pair 8 of bench_micro: 47 -> 2 239
  // expansions to the first solution) without being needed for the pieces' validity.
  const double dx = gx - from[0], dy = gy - from[1];
  const double length = std::hypot(dx, dy);
  double x[6] = {from[0], from[1], from[2], 0.0, 0.0, 0.0};
  for (double s = 0.0;;) {
    x[0] = from[0] + dx * (s / std::max(length, kEps));
    x[1] = from[1] + dy * (s / std::max(length, kEps));
    double advance = 0.0;
    if (clearanceChecker_ != nullptr && discInPositionBounds(x, 0.0)) advance = clearanceChecker_->clearRadius(x[0], x[1]);
    if (!(advance > effCollisionResolution_)) {
      if (!positionInBounds(x) || !isValidState(x)) return false;
      advance = effCollisionResolution_;
    }
    if (s >= length) return true;
    s = std::min(length, s + advance);
  }
}

bool KinodynamicAStar::omniTryJump(std::uint32_t node) {
  GeodesicDistance* const geodesic = heuristic_.geodesic();
  if (geodesic == nullptr || omniTargets_.size() != 1) return false;
  double from[6];
  std::copy(stateOf(node), stateOf(node) + 6, from);
  // One jump per coarse cell and yaw octant: its neighbours would jump to about the same place.
  const double cell = geodesic->cellSize();
  const auto cx = static_cast<std::int64_t>(std::floor(from[0] / cell)) & 0xFFFFFF;
  const auto cy = static_cast<std::int64_t>(std::floor(from[1] / cell)) & 0xFFFFFF;
  const auto octant = static_cast<std::int64_t>(std::floor((from[2] + M_PI) / (M_PI / 4))) & 0x7;
  if (!omniJumpsTried_.insert(static_cast<std::uint64_t>((cx << 27) | (cy << 3) | octant)).second) return false;
  // Down the geodesic's distance field, one coarse cell at a time (the 8-neighbour nearest to the
  // goal), while the cell centre stays in sight; the last one in sight is the waypoint.
  const int most = static_cast<int>(std::ceil(jumpDistance_ / cell));
  double px = from[0], py = from[1], wx = 0.0, wy = 0.0;
  double here = geodesic->distance(px, py);
  bool found = false;
  for (int k = 0; k < most; ++k) {
    double bx = 0.0, by = 0.0, best = here;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        if (dx == 0 && dy == 0) continue;
        const double d = geodesic->distance(px + dx * cell, py + dy * cell);
        if (d < best) best = d, bx = px + dx * cell, by = py + dy * cell;
      }
    if (!(best < here)) break;  // the goal's cell
    px = bx, py = by, here = best;
    if (k % 4 != 3 && k + 1 < most) continue;  // sight checked every fourth cell
    if (!omniLineOfSight(from, px, py)) break;
    wx = px, wy = py;
    found = true;
  }
  if (!found || std::hypot(wx - from[0], wy - from[1]) < 4.0 * cell) return false;
  OmniTarget waypoint;
  waypoint.x = wx, waypoint.y = wy, waypoint.yaw_free = true;
  const OmniLineShot shot(*omni_, analytic_.lineShotStep());
  const OmniArcShot arc(*omni_, analytic_.lineShotStep());
  std::vector<OmniPiece> plan;
  const bool moving = planarSpeed(from) > kEps;
  // Each jump adds two ends: walking towards the waypoint (the jump without its final braking,
  // which ends the braking distance short of the waypoint, for the next jump or shot to go on
  // from at speed) and at rest at the waypoint. With ends at rest only, a plan stops at every
  // waypoint: a stop costs v / acc_lim_x plus the turn on the spot (the demo's plan stopped six
  // times, its closed loop took 79.4 s; with both ends 68.9 s). The rest end stays for the waypoints
  // from which walking on at speed is no way on (a turn the arc at speed cannot make).
  const OmniLimits& limits = omni_->limits();
  const double cruise = limits.max_vel_trans > 0.0 ? std::min(limits.max_vel_x, limits.max_vel_trans) : limits.max_vel_x;
  enum class Jump { Added, Taken, Failed };  // Taken: its cell already has a cheaper or closed arrival
  // A jump's plan: turn-walk-turn (keeping the speed or not), or turning while walking at a
  // fraction of the walking speed (arcFraction > 0: OmniArcShot).
  const auto tryJump = [&](bool keepSpeed, bool endMoving, double arcFraction = 0.0) {
    const bool planned = arcFraction > 0.0 ? arc.plan(from, waypoint, arcFraction * arc.walkingSpeed(), plan)
                                           : shot.plan(from, waypoint, keepSpeed, plan);
    if (!planned) return Jump::Failed;
    if (endMoving) {
      // The walk stage's braking pieces are its trailing pieces of pure forward deceleration.
      std::size_t keep = plan.size();
      while (keep > 0 && plan[keep - 1].u[0] < 0.0 && plan[keep - 1].u[1] == 0.0 && plan[keep - 1].u[2] == 0.0) --keep;
      if (keep == 0 || keep == plan.size()) return Jump::Failed;
      plan.resize(keep);
      double end[6];
      OmniLineShot::endOf(from, plan, end);
      if (planarSpeed(end) < 0.5 * cruise) return Jump::Failed;  // a short jump: little speed to keep
    }
    // Check every piece first, then add them: the end must be a new or cheaper arrival in its cell.
    std::vector<double> ends, costs;
    if (!analytic_.checkPieces(from, plan, ends, costs)) return Jump::Failed;
    const double* cur = &ends[ends.size() - 6];
    std::uint64_t key = 0;
    if (!cellKey(cur, key)) return Jump::Failed;
    double g = nodes_[node].g;
    for (double c : costs) g += c;
    const std::uint32_t existing = cells_.find(key);
    if (existing != kNone_ && (nodes_[existing].closed || g >= nodes_[existing].g)) return Jump::Taken;
    std::uint32_t parent = node;
    double gAcc = nodes_[node].g;
    for (std::size_t k = 0; k + 1 < plan.size(); ++k) {
      gAcc += costs[k];
      parent = addNode(&ends[6 * k], plan[k].u, plan[k].duration, parent, gAcc, NodeKind::ShotPiece);
    }
    admitPrimitive(parent, plan.back().u, plan.back().duration, cur, g, key, existing);
    return Jump::Added;
  };
  bool added = false;
  // Turning while walking first (an end walking on only): the corner walked at speed.
  if (arcShots_)
    for (double f : OmniArcShot::kSpeedFractions) {
      const Jump j = tryJump(true, true, f);
      if (j != Jump::Failed) {
        added = j == Jump::Added;
        break;
      }
    }
  for (const bool keepSpeed : {true, false}) {
    if (!keepSpeed && !moving) break;
    added = tryJump(keepSpeed, true) == Jump::Added || added;
    const Jump atRest = tryJump(keepSpeed, false);
    if (atRest == Jump::Taken) return added;
    added = atRest == Jump::Added || added;
    if (added) return true;
  }
  return false;
}

}  // namespace kinonav
