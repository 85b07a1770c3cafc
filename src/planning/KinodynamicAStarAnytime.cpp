// The anytime (ARA*-style) iterations of Kinodynamic A*: after the first solution, lower lambda
// and go on with the same nodes, g-values and cells (see the class comment in KinodynamicAStar.h).

#include "kinonav/planning/KinodynamicAStar.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <limits>

namespace ob = ompl::base;

namespace kinonav {

namespace {
constexpr std::uint32_t kNoNode = CellIndex::kNone;
}  // namespace

void KinodynamicAStar::noteInconsistent(std::uint32_t node) {
  // Closed for the rest of this iteration (a cheaper arrival in its cell joins INCONS too), and
  // expanded in the next one.
  nodes_[node].closed = true;
  incons_.push_back(node);
}

void KinodynamicAStar::reportImprovement(std::uint32_t node, const char* how) {
  reportSolution(node);
  OMPL_INFORM("%s: lambda %g%s: cost %g%s after %zu expansions", getName().c_str(), weight_,
              corridorActive_ ? " (corridor)" : "", stats_.solutionCost, how, stats_.expansions);
}

void KinodynamicAStar::reportSolution(std::uint32_t node) {
  solution_ = node;
  bool satisfied = false;
  stats_.bestGoalDistance = goalDistance(stateOf(node), satisfied);
  stats_.solutionCost = nodes_[node].g;
  if (!solutions_.empty()) ++stats_.improvements;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart_).count();
  solutions_.push_back({nodes_[node].g, weight_, stats_.expansions, seconds, corridorActive_});
  // With a KinodynamicObjective each solution carries its cost and the problem definition keeps
  // the cheapest first; without one OMPL would order them by length, so the last (cheapest in g)
  // replaces the earlier ones.
  if (objective_ == nullptr && solutions_.size() > 1) pdef_->clearSolutionPaths();
  buildSolution(node, false, 0.0);
  if (const auto& callback = pdef_->getIntermediateSolutionCallback(); callback) {
    std::vector<const ob::State*> states;
    for (std::uint32_t i = node; i != kNoNode; i = nodes_[i].parent) {
      auto* s = si_->allocState();
      writeState(stateOf(i), s);
      states.push_back(s);
    }
    std::reverse(states.begin(), states.end());
    callback(this, states, ob::Cost(nodes_[node].g));
    for (const ob::State* s : states) si_->freeState(const_cast<ob::State*>(s));
  }
  publishedBestCost_.store(nodes_[node].g, std::memory_order_relaxed);
}

bool KinodynamicAStar::refineHeuristic() {
  // Default (-1): 0.1 m for the isotropic model, none for the omni model (kinodynamic_astar.md).
  const double cell = anytimeHeuristicResolution_ >= 0.0 ? anytimeHeuristicResolution_ : (omni_ != nullptr ? 0.0 : 0.1);
  bool rebuilt = false;
  if (cell > 0.0 && cell != obstacleHeuristicResolution_ && heuristic_.hasGeodesic()) {
    buildHeuristic(cell);
    rebuilt = true;
  }
  // The omni model's soft-cost-alone bound (omniHeuristic): after the first solution, whose time
  // its grid search (nearly a Dijkstra over the map: F is 0 in the open) would double.
  if (omni_ != nullptr && heuristic_.buildSoftAlone()) rebuilt = true;
  return rebuilt;
}

void KinodynamicAStar::rebuildOpen(bool newHeuristic) {
  // A node is current while it is still its cell's node (cell-less kinds always are).
  const auto current = [this](std::uint32_t i) {
    const Node& nd = nodes_[i];
    return nd.kind == NodeKind::ShotEnd || nd.kind == NodeKind::InCellTurn || cells_.find(nd.cell) == i;
  };
  std::vector<std::uint32_t> next;
  next.reserve(open_.size() + incons_.size() + parked_.size());
  for (const OpenEntry& e : open_)
    if (!nodes_[e.node].closed && current(e.node)) next.push_back(e.node);
  // INCONS, and the nodes an earlier corridor round left outside its corridor.
  for (const std::vector<std::uint32_t>* list : {&incons_, &parked_})
    for (std::uint32_t i : *list)
      if (current(i)) next.push_back(i);
  std::sort(next.begin(), next.end());
  next.erase(std::unique(next.begin(), next.end()), next.end());
  // A new iteration: no cell is closed in it yet (ARA*'s CLOSED = {}).
  for (Node& nd : nodes_) nd.closed = false;
  open_.clear();
  incons_.clear();
  parked_.clear();
  // Keys g + lambda h with the new lambda, heapified at once (linear, not n log n pushes).
  for (std::uint32_t i : next) {
    Node& nd = nodes_[i];
    if (newHeuristic && nd.kind != NodeKind::ShotEnd) {
      // Nodes created from now on get the new h in admitPrimitive; the closed ones keep theirs
      // (an improved arrival is a new node).
      nd.h = heuristic(stateOf(i));
      if (nd.h == std::numeric_limits<double>::infinity()) continue;  // no way to the goal on the new grid
    }
    if (corridorActive_ && !inCorridor(i))
      parked_.push_back(i);  // waits for the next global round
    else
      open_.push_back(openEntry(i));
  }
  std::make_heap(open_.begin(), open_.end(), openAfter);
}

void KinodynamicAStar::buildCorridor() {
  std::vector<double> xy;
  for (std::uint32_t i = solution_; i != kNoNode; i = nodes_[i].parent) {
    xy.push_back(stateOf(i)[0]);
    xy.push_back(stateOf(i)[1]);
  }
  // Cells of the search's position resolution over the position bounds.
  corridor_.build(xy, anytimeCorridorRadius_, effResolution_, posLow_[0], posLow_[1], posHigh_[0], posHigh_[1]);
}

bool KinodynamicAStar::inCorridor(std::uint32_t node) const {
  const double* x = stateOf(node);
  if (!corridor_.contains(x[0], x[1])) return false;
  // A shot's end or a jump's end: the pieces before it too (they are never open themselves).
  for (std::uint32_t i = nodes_[node].parent; i != kNoNode && nodes_[i].kind == NodeKind::ShotPiece;
       i = nodes_[i].parent)
    if (!corridor_.contains(stateOf(i)[0], stateOf(i)[1])) return false;
  return true;
}

KinodynamicAStar::RoundEnd KinodynamicAStar::runRound(const ob::PlannerTerminationCondition& ptc, bool newHeuristic,
                                                      std::size_t cap) {
  const auto now = [this] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - solveStart_).count(); };
  AnytimeRound round;
  round.lambda = weight_;
  round.corridor = corridorActive_;
  round.startCost = nodes_[solution_].g;
  const double t0 = now();
  const std::size_t e0 = stats_.expansions, r0 = stats_.reexpansions;
  rebuildOpen(newHeuristic);
  round.open = open_.size();
  const auto close = [&](RoundEnd end) {
    round.expansions = stats_.expansions - e0;
    round.reexpansions = stats_.reexpansions - r0;
    round.endCost = nodes_[solution_].g;
    round.seconds = now() - t0;
    round.finished = end == RoundEnd::Finished;
    rounds_.push_back(round);
    return end;
  };
  std::uint32_t node = kNoNode;
  while (true) {
    if (stopRequested(ptc) || stats_.expansions >= maxExpansions_) return close(RoundEnd::Stopped);
    if (stats_.expansions - e0 >= cap) return close(RoundEnd::Capped);
    if (!popOpen(node)) break;  // nothing left below the solution's cost at this lambda
    const Node& nd = nodes_[node];
    // The iteration is over when no open node can lead to a cheaper solution at this lambda.
    if (nd.g + weight_ * nd.h >= nodes_[solution_].g) {
      pushOpen(node);
      break;
    }
    if (visit(node) && nodes_[node].g < nodes_[solution_].g) {
      reportImprovement(node, "");
    }
  }
  return close(RoundEnd::Finished);
}

std::size_t KinodynamicAStar::corridorExpansionCap(std::size_t expansions) const {
  if (!(anytimeCorridorExpansionFactor_ > 0.0)) return std::numeric_limits<std::size_t>::max();
  const double cap = anytimeCorridorExpansionFactor_ * static_cast<double>(expansions);
  if (cap >= static_cast<double>(std::numeric_limits<std::size_t>::max())) return std::numeric_limits<std::size_t>::max();
  return std::max<std::size_t>(anytimeCorridorMinExpansions_, static_cast<std::size_t>(cap));
}

void KinodynamicAStar::improveSolution(const ob::PlannerTerminationCondition& ptc) {
  // Corridor rounds (anytime_corridor_radius > 0, 2-D positions): after the first solution and
  // after every round that lowered the cost, one round at anytime_corridor_lambda around the new
  // incumbent; nodes outside the corridor wait (parked_) for the next global round.
  const bool corridors = anytimeCorridorRadius_ > 0.0 && n_ >= 2;
  double corridorCost = std::numeric_limits<double>::infinity();  // the incumbent of the last corridor round
  double global = weight_;  // lambda of the global rounds
  bool firstRound = true, firstGlobal = true;
  while (true) {
    if (stopRequested(ptc) || stats_.expansions >= maxExpansions_) return;
    const double incumbent = nodes_[solution_].g;
    corridorActive_ = corridors && incumbent < corridorCost && anytimeCorridorLambda_ < global;
    if (corridorActive_) {
      corridorCost = incumbent;
      buildCorridor();
      weight_ = anytimeCorridorLambda_;
    } else {
      if (global <= 1.0) return;
      // From the first iteration straight down to anytime_second_lambda, then in steps: the rounds
      // in between cost expansions (many of them re-expansions) for solutions that the lower lambda's
      // round beats soon after (kinodynamic_astar.md, "Cost over time").
      const double second = getAnytimeSecondLambda() > 0.0 ? getAnytimeSecondLambda() : effLambda_;
      global = std::max(1.0, std::min(global - getAnytimeLambdaStep(), firstGlobal ? second : global));
      weight_ = global;
      firstGlobal = false;
    }
    stats_.finalLambda = weight_;
    // The second iteration may switch to finer heuristic grids (anytime_heuristic_resolution).
    // A corridor round's expansion cap (anytime_corridor_expansion_factor): one that reaches it
    // leaves its open nodes to the next global round, like the nodes outside its corridor.
    const std::size_t cap =
        corridorActive_ ? corridorExpansionCap(stats_.expansions) : std::numeric_limits<std::size_t>::max();
    const RoundEnd end = runRound(ptc, firstRound && refineHeuristic(), cap);
    firstRound = false;
    if (end == RoundEnd::Stopped) return;
    // No second corridor round around a capped round's incumbent: the global schedule goes on.
    if (end == RoundEnd::Capped) corridorCost = nodes_[solution_].g;
  }
}

}  // namespace kinonav
