#include "kinonav/planning/GridAStar.h"

#include "kinonav/collision/ProblemContext.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <new>
#include <stdexcept>

namespace kinonav {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
/// Grids larger than this are refused (the dense arrays would need gigabytes).
constexpr long long kMaxCells = 64LL * 1000 * 1000;
/// ptc is polled every kPollMask + 1 expansions.
constexpr std::uint64_t kPollMask = 255;
/// state_ bytes: the search state in the low 2 bits, the entering move above them.
constexpr std::uint8_t kUnvisited = 0, kOpen = 1, kClosed = 2, kStateMask = 3;
/// The entering move of a start cell.
constexpr std::uint8_t kNoParent = 8;
constexpr std::uint8_t withMove(std::uint8_t state, int move) { return static_cast<std::uint8_t>(state | (move << 2)); }
constexpr int moveOf(std::uint8_t state) { return state >> 2; }
/// The 8 moves: orthogonal first (k < 4), then diagonal.
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

/// Transparent huge pages are PMD-sized: 2 MB on x86-64 (and on arm64 with 4 kB base pages).
constexpr std::size_t kHugePage = std::size_t{2} << 20;

/// n zeroed elements mapped from the system, so only the pages a search touches cost anything.
/// A block of a huge page or more starts on a huge-page boundary, spans whole huge pages and is
/// marked for transparent huge pages: a corner-to-corner search on a 2000 x 2000 map touches most
/// of its 32 MB of g and 4 MB of state bytes, and with 4 kB pages each of those page faults (one
/// per 512 cells of g, per 4096 of state) cost the single query of `kinonav plan` more than its
/// search did.
template <class T>
std::unique_ptr<T[], GridAStar::MappedDeleter> mappedZeroedArray(std::size_t n) {
  static const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::size_t bytes = std::max<std::size_t>(n, 1) * sizeof(T);
  const bool huge = bytes >= kHugePage && kHugePage % page == 0;
  const std::size_t align = huge ? kHugePage : page;
  const std::size_t length = (bytes + align - 1) / align * align;
  // Over-map by the alignment and unmap the unaligned head and the tail.
  const std::size_t mapped = huge ? length + kHugePage : length;
  void* raw = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (raw == MAP_FAILED) throw std::bad_alloc();
  auto* base = static_cast<char*>(raw);
  if (huge) {
    const std::uintptr_t address = reinterpret_cast<std::uintptr_t>(raw);
    const std::size_t head = ((address + kHugePage - 1) & ~(kHugePage - 1)) - address;
    if (head > 0) ::munmap(base, head);
    ::munmap(base + head + length, kHugePage - head);
    base += head;
    // Advice only: without THP support the call fails and the pages stay small.
    (void)::madvise(base, length, MADV_HUGEPAGE);
  }
  return std::unique_ptr<T[], GridAStar::MappedDeleter>(reinterpret_cast<T*>(base), GridAStar::MappedDeleter{length});
}

/// The open list's key of f: its bit pattern without the lowest kTieBits bits, so f in one block of
/// 2^kTieBits units in the last place (2^-36 relatively) pop as ties (newest first).
/// That is below the rounding noise of g itself, a sum of up to one rounded step cost per cell of
/// the path, and it spares the radix heap the levels that only sort that noise: its items pass
/// through fewer buckets.
constexpr int kTieBits = 16;
std::uint64_t openKey(double f) { return RadixHeap<int>::keyOf(f) >> kTieBits; }

const ob::RealVectorBounds& planarBounds(const ob::StateSpacePtr& space) {
  if (auto* se2 = dynamic_cast<ob::SE2StateSpace*>(space.get())) return se2->getBounds();
  return space->as<ob::RealVectorStateSpace>()->getBounds();
}
}  // namespace

GridAStar::GridAStar(const ob::SpaceInformationPtr& si) : ob::Planner(si, "GridAStar") {
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = false;  // optimal on its grid for its own cost, not for the problem's objective
  specs_.directed = false;
  specs_.recognizedGoal = ob::GOAL_ANY;
  declareParam<double>("cost_weight", this, &GridAStar::setCostWeight, &GridAStar::getCostWeight, "0.:1.:100.");
  declareParam<double>("resolution", this, &GridAStar::setResolution, &GridAStar::getResolution, "0.:0.01:1.");
  declareParam<bool>("check_motions", this, &GridAStar::setCheckMotions, &GridAStar::getCheckMotions, "0,1");
}

GridAStar::~GridAStar() {
  clear();
  if (scratch_) si_->freeState(scratch_);
  if (scratch2_) si_->freeState(scratch2_);
}

bool GridAStar::supports(const ob::SpaceInformationPtr& si, std::string* why) {
  const auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  if (!si) return fail("no SpaceInformation");
  const ob::StateSpacePtr& space = si->getStateSpace();
  if (dynamic_cast<ob::SE2StateSpace*>(space.get())) return true;
  if (auto* rv = dynamic_cast<ob::RealVectorStateSpace*>(space.get())) {
    if (rv->getDimension() == 2) return true;
    return fail("GridAStar needs an SE(2) or 2-D RealVectorStateSpace; got a RealVectorStateSpace of dimension " +
                std::to_string(rv->getDimension()));
  }
  return fail("GridAStar needs an SE(2) or 2-D RealVectorStateSpace; got state space '" + space->getName() + "'");
}

void GridAStar::setCostmap(std::shared_ptr<const Costmap> costmap) {
  costmap_ = std::move(costmap);
  costmapChosen_ = true;
  std::fill(flags_.begin(), flags_.end(), kUnknown);
}

std::shared_ptr<const Costmap> GridAStar::contextGrid(double& resolution) const {
  resolution = 0.0;
  const ProblemContext* context = problemContextOf(*si_);
  if (context == nullptr || !context->costmap) return nullptr;
  const bool se2 = dynamic_cast<const ob::SE2StateSpace*>(si_->getStateSpace().get()) != nullptr;
  if (context->centre_on_costmap && !se2 && context->cost_threshold == costs::kInscribed) return context->costmap;
  resolution = context->costmap->resolution();
  return nullptr;
}

std::shared_ptr<const Costmap> GridAStar::getCostmap() const {
  if (costmapChosen_) return costmap_;
  double unused = 0.0;
  return contextGrid(unused);
}

double GridAStar::getResolution() const {
  if (resolution_ > 0.0 || costmapChosen_) return resolution_;
  double resolution = 0.0;
  contextGrid(resolution);
  return resolution;
}

void GridAStar::setCostWeight(double w) {
  if (!std::isfinite(w) || w < 0.0)
    throw std::invalid_argument("cost_weight must be a finite number >= 0, got " + std::to_string(w));
  costWeight_ = w;
}

void GridAStar::setResolution(double r) {
  if (!std::isfinite(r) || r < 0.0)
    throw std::invalid_argument("resolution must be a finite number >= 0, got " + std::to_string(r));
  resolution_ = r;
}

void GridAStar::setup() {
  ob::Planner::setup();
  std::string why;
  if (!supports(si_, &why)) throw ompl::Exception(getName(), why);
  configureGrid();
}

void GridAStar::configureGrid() {
  std::string why;
  if (!supports(si_, &why)) throw ompl::Exception(getName(), why);
  isSE2_ = dynamic_cast<ob::SE2StateSpace*>(si_->getStateSpace().get()) != nullptr;
  // On a kinonav problem its context decides the grid unless setCostmap() chose one: the costmap's
  // own cells for the robot centre in the plane at GridAStar's threshold (253, the fast path), else
  // cells of the costmap's resolution checked by the validity checker.
  double contextResolution = 0.0;
  if (!costmapChosen_) costmap_ = contextGrid(contextResolution);
  int width = 0, height = 0;
  double cell = 0.0, ox = 0.0, oy = 0.0;
  if (costmap_) {
    const OccupancyGrid& grid = costmap_->grid();
    width = grid.width();
    height = grid.height();
    cell = grid.resolution();
    ox = grid.originX();
    oy = grid.originY();
  } else {
    const ob::RealVectorBounds& b = planarBounds(si_->getStateSpace());
    cell = resolution_ > 0.0         ? resolution_
           : contextResolution > 0.0 ? contextResolution
                                     : si_->getStateSpace()->getLongestValidSegmentLength();
    if (!(cell > 0.0) || !std::isfinite(cell)) throw ompl::Exception(getName(), "grid resolution must be > 0");
    const double ex = b.high[0] - b.low[0], ey = b.high[1] - b.low[1];
    const double cellsX = std::ceil(ex / cell - 1e-9), cellsY = std::ceil(ey / cell - 1e-9);
    if (!(cellsX * cellsY <= static_cast<double>(kMaxCells)))
      throw ompl::Exception(getName(), "grid of " + std::to_string(cellsX) + " x " + std::to_string(cellsY) +
                                           " cells is too large; set a coarser 'resolution'");
    width = std::max(1, static_cast<int>(cellsX));
    height = std::max(1, static_cast<int>(cellsY));
    ox = b.low[0];
    oy = b.low[1];
  }
  if (static_cast<long long>(width) * height > kMaxCells)
    throw ompl::Exception(getName(), "costmap of " + std::to_string(width) + " x " + std::to_string(height) +
                                         " cells is too large");
  const bool changed = width != width_ || height != height_ || cell != cellSize_ || ox != originX_ || oy != originY_;
  width_ = width;
  height_ = height;
  cellSize_ = cell;
  originX_ = ox;
  originY_ = oy;
  if (changed) std::fill(flags_.begin(), flags_.end(), kUnknown);
  if (!scratch_) scratch_ = si_->allocState();
  if (!scratch2_) scratch2_ = si_->allocState();
}

void GridAStar::MappedDeleter::operator()(void* p) const {
  if (p) ::munmap(p, bytes);
}

void GridAStar::prepareSearchArrays() {
  const std::size_t n = static_cast<std::size_t>(width_) * height_;
  if (!g_ || cellCount_ != n) {
    g_.reset();
    state_.reset();
    g_ = mappedZeroedArray<double>(n);
    state_ = mappedZeroedArray<std::uint8_t>(n);  // all kUnvisited
    touched_[0] = touched_[1] = 0;
    cellCount_ = n;
  }
  // The whole rows the last search set states in (one row beyond those of its expanded cells), all
  // kUnvisited again in one pass (a list of the cells cost the hot loop more than this pass).
  std::memset(state_.get() + touched_[0], kUnvisited, touched_[1] - touched_[0]);
  touched_[0] = touched_[1] = 0;
  if (!costmap_ && flags_.size() != n) flags_.assign(n, kUnknown);
}

void GridAStar::clear() {
  ob::Planner::clear();
  for (ob::State* s : starts_) si_->freeState(s);
  for (ob::State* s : goals_) si_->freeState(s);
  starts_.clear();
  goals_.clear();
  std::fill(flags_.begin(), flags_.end(), kUnknown);
  lastPath_.reset();
  expansions_ = 0;
}

bool GridAStar::cellOf(const ob::State* s, int& cx, int& cy) const {
  double x, y;
  if (isSE2_) {
    const auto* se = s->as<ob::SE2StateSpace::StateType>();
    x = se->getX();
    y = se->getY();
  } else {
    const auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
    x = rv->values[0];
    y = rv->values[1];
  }
  const double fx = std::floor((x - originX_) / cellSize_), fy = std::floor((y - originY_) / cellSize_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < width_ && fy < height_)) return false;
  cx = static_cast<int>(fx);
  cy = static_cast<int>(fy);
  return true;
}

void GridAStar::setCellCentre(ob::State* s, int cx, int cy) const {
  const double x = originX_ + (cx + 0.5) * cellSize_, y = originY_ + (cy + 0.5) * cellSize_;
  if (isSE2_) {
    auto* se = s->as<ob::SE2StateSpace::StateType>();
    se->setXY(x, y);
    se->setYaw(checkYaw_);
  } else {
    auto* rv = s->as<ob::RealVectorStateSpace::StateType>();
    rv->values[0] = x;
    rv->values[1] = y;
  }
}

ob::State* GridAStar::centreState(int cx, int cy) {
  setCellCentre(scratch_, cx, cy);
  return scratch_;
}

bool GridAStar::cellTraversable(std::int32_t cell) {
  if (costmap_) {
    const std::uint8_t c = costmap_->cells()[cell];
    return c < costs::kInscribed || c == costs::kUnknown;
  }
  std::uint8_t& flag = flags_[static_cast<std::size_t>(cell)];
  if (flag == kUnknown) {
    const ob::State* s = centreState(cell % width_, cell / width_);
    flag = si_->satisfiesBounds(s) && si_->isValid(s) ? kFree : kBlocked;
  }
  return flag == kFree;
}

double GridAStar::cellCostFactor(std::int32_t cell) const {
  if (costWeight_ == 0.0 || !costmap_) return 1.0;
  const std::uint8_t c = costmap_->cellCost(cell % width_, cell / width_);
  const double capped = std::min<double>(c, costs::kMaxInflated);
  return 1.0 + costWeight_ * capped / costs::kMaxInflated;
}

double GridAStar::heuristic(int cx, int cy) const {
  // Octile distance to the nearest goal cell; 0 for goals that are not enumerable (Dijkstra).
  if (goalCells_.size() == 1) {
    const int dx = std::abs(goalCells_.front().first - cx), dy = std::abs(goalCells_.front().second - cy);
    return (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy)) * cellSize_;
  }
  double best = goalCells_.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (const auto& [gx, gy] : goalCells_) {
    const int dx = std::abs(gx - cx), dy = std::abs(gy - cy);
    const int lo = std::min(dx, dy), hi = std::max(dx, dy);
    best = std::min(best, hi + (kSqrt2 - 1.0) * lo);
  }
  return best * cellSize_;
}

ob::PlannerStatus GridAStar::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  configureGrid();
  prepareSearchArrays();
  expansions_ = 0;
  lastPath_.reset();

  while (const ob::State* s = pis_.nextStart()) starts_.push_back(si_->cloneState(s));
  if (starts_.empty()) {
    OMPL_ERROR("%s: there are no valid initial states", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  checkYaw_ = isSE2_ ? starts_.front()->as<ob::SE2StateSpace::StateType>()->getYaw() : 0.0;

  ob::Goal* goal = pdef_->getGoal().get();
  const bool enumerableGoal = goal->getType() == ob::GOAL_STATE || goal->getType() == ob::GOAL_STATES;
  if (enumerableGoal) {
    while (pis_.haveMoreGoalStates())
      if (const ob::State* s = pis_.nextGoal()) goals_.push_back(si_->cloneState(s));
    if (goals_.empty()) {
      OMPL_ERROR("%s: there are no valid goal states", getName().c_str());
      return ob::PlannerStatus::INVALID_GOAL;
    }
  }

  // Snap starts and goals to their cells; their cells count as traversable.
  endpointCells_.clear();
  std::vector<std::pair<std::int32_t, const ob::State*>> startCells, goalCellStates;
  for (const ob::State* s : starts_) {
    int cx, cy;
    if (cellOf(s, cx, cy)) startCells.emplace_back(cy * width_ + cx, s);
  }
  if (startCells.empty()) {
    OMPL_ERROR("%s: every start lies outside the %d x %d grid", getName().c_str(), width_, height_);
    return ob::PlannerStatus::INVALID_START;
  }
  goalCells_.clear();
  for (const ob::State* s : goals_) {
    int cx, cy;
    if (!cellOf(s, cx, cy)) continue;
    goalCells_.emplace_back(cx, cy);
    goalCellStates.emplace_back(cy * width_ + cx, s);
  }
  if (enumerableGoal && goalCells_.empty()) {
    OMPL_ERROR("%s: every goal lies outside the %d x %d grid", getName().c_str(), width_, height_);
    return ob::PlannerStatus::INVALID_GOAL;
  }
  for (const auto& sc : startCells) endpointCells_.push_back(sc.first);
  for (const auto& gc : goalCellStates) endpointCells_.push_back(gc.first);

  const auto isGoalCell = [&](std::int32_t cell, double& distance) {
    if (enumerableGoal) {
      for (const auto& gc : goalCellStates)
        if (gc.first == cell) return true;
      distance = heuristic(cell % width_, cell / width_);
      return false;
    }
    distance = std::numeric_limits<double>::infinity();
    return goal->isSatisfied(centreState(cell % width_, cell / width_), &distance);
  };

  open_.clear();
  std::uint8_t* const state = state_.get();
  double* const g = g_.get();
  // The rows of the cells given a state, for the next search's reset (prepareSearchArrays()); every
  // cell until this search has ended normally.
  touched_[0] = 0;
  touched_[1] = cellCount_;
  int rowLow = height_, rowHigh = -1;
  for (const auto& sc : startCells) {
    const std::int32_t c = sc.first;
    if (state[c] != kUnvisited) continue;
    state[c] = withMove(kOpen, kNoParent);
    g[c] = 0.0;
    rowLow = std::min(rowLow, c / width_);
    rowHigh = std::max(rowHigh, c / width_);
    open_.push(openKey(heuristic(c % width_, c / width_)), {c});
  }

  const int width = width_;
  std::int32_t offset[8];
  for (int k = 0; k < 8; ++k) offset[k] = kDy[k] * width + kDx[k];
  const double stepLength[2] = {cellSize_, kSqrt2 * cellSize_};
  const bool weighted = costWeight_ != 0.0 && costmap_;
  const std::uint8_t* const cellCosts = costmap_ ? costmap_->cells() : nullptr;
  // Traversable: the costmap's cell below inscribed (or unknown), or the validity checker's verdict,
  // or a start/goal cell.
  const auto isEndpoint = [this](std::int32_t n) {
    return std::find(endpointCells_.begin(), endpointCells_.end(), n) != endpointCells_.end();
  };
  const auto passable = [&](std::int32_t n) {
    if (cellCosts) {
      const std::uint8_t v = cellCosts[n];
      return v < costs::kInscribed || v == costs::kUnknown || isEndpoint(n);
    }
    return cellTraversable(n) || isEndpoint(n);
  };
  // Octile distance to the goal cell when there is one (the common case), else heuristic().
  const bool singleGoal = goalCells_.size() == 1;
  const int goalX = singleGoal ? goalCells_.front().first : 0, goalY = singleGoal ? goalCells_.front().second : 0;
  const auto h = [&](int x, int y) {
    if (!singleGoal) return heuristic(x, y);
    const int dx = std::abs(goalX - x), dy = std::abs(goalY - y);
    return (std::max(dx, dy) + (kSqrt2 - 1.0) * std::min(dx, dy)) * cellSize_;
  };

  std::int32_t found = -1, nearest = startCells.front().first;
  double nearestDistance = std::numeric_limits<double>::infinity();
  bool timedOut = false;
  while (!open_.empty()) {
    if ((expansions_ & kPollMask) == 0 && ptc) {
      timedOut = true;
      break;
    }
    const std::int32_t c = open_.pop().value.cell;
    if ((state[c] & kStateMask) == kClosed) continue;  // stale entry (lazy deletion)
    state[c] = static_cast<std::uint8_t>((state[c] & ~kStateMask) | kClosed);
    ++expansions_;

    double distance = 0.0;
    if (isGoalCell(c, distance)) {
      found = c;
      break;
    }
    if (distance < nearestDistance) {
      nearestDistance = distance;
      nearest = c;
    }

    const double gc = g[c];
    const int cx = c % width, cy = c / width;
    rowLow = std::min(rowLow, cy - 1);  // the neighbours' rows
    rowHigh = std::max(rowHigh, cy + 1);
    const bool border = cx == 0 || cy == 0 || cx == width - 1 || cy == height_ - 1;
    for (int k = 0; k < 8; ++k) {
      if (border) {
        const int nx = cx + kDx[k], ny = cy + kDy[k];
        if (nx < 0 || ny < 0 || nx >= width || ny >= height_) continue;
      }
      const std::int32_t n = c + offset[k];
      const std::uint8_t nextState = state[n] & kStateMask;
      if (nextState == kClosed || !passable(n)) continue;
      const bool diagonal = k >= 4;
      // No corner cutting: a diagonal step needs both orthogonal neighbours.
      if (diagonal && (!passable(c + kDx[k]) || !passable(c + kDy[k] * width))) continue;
      const double ng = gc + stepLength[diagonal] * (weighted ? cellCostFactor(n) : 1.0);
      if (nextState == kOpen && ng >= g[n]) continue;
      if (checkMotions_) {
        setCellCentre(scratch_, cx, cy);
        setCellCentre(scratch2_, cx + kDx[k], cy + kDy[k]);
        if (!si_->checkMotion(scratch_, scratch2_)) continue;
      }
      g[n] = ng;
      state[n] = withMove(kOpen, k);
      // Rounding may put f an ulp below its parent's; the heap needs keys >= the last popped one.
      open_.push(std::max(openKey(ng + h(cx + kDx[k], cy + kDy[k])), open_.lastKey()), {n});
    }
  }

  rowLow = std::max(rowLow, 0);
  rowHigh = std::min(rowHigh, height_ - 1);
  touched_[0] = static_cast<std::size_t>(rowLow) * width_;
  touched_[1] = rowHigh >= rowLow ? static_cast<std::size_t>(rowHigh + 1) * width_ : touched_[0];

  const bool exact = found >= 0;
  const std::int32_t last = exact ? found : nearest;
  std::vector<std::int32_t> cells;
  for (std::int32_t c = last;; c -= offset[moveOf(state[c])]) {
    cells.push_back(c);
    if (moveOf(state[c]) == kNoParent) break;
  }
  std::reverse(cells.begin(), cells.end());

  const ob::State* startState = startCells.front().second;
  for (const auto& sc : startCells)
    if (sc.first == cells.front()) startState = sc.second;
  const ob::State* goalState = nullptr;
  if (exact && enumerableGoal)
    for (const auto& gc : goalCellStates)
      if (gc.first == last) goalState = gc.second;

  auto path = std::make_shared<og::PathGeometric>(si_);
  path->append(startState);
  const double same = 1e-9 * cellSize_;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const std::int32_t c = cells[i];
    setCellCentre(scratch_, c % width_, c / width_);
    const bool endpointCell = (i == 0 || i + 1 == cells.size());
    // Keep the segments inside traversable cells: an end cell's centre is skipped when it is not
    // itself traversable (the start/goal state is valid, its cell centre need not be).
    if (endpointCell && !cellTraversable(c)) continue;
    if (si_->distance(path->getState(path->getStateCount() - 1), scratch_) <= same) continue;
    if (goalState && i + 1 == cells.size() && si_->distance(goalState, scratch_) <= same) continue;
    path->append(scratch_);
  }
  if (goalState && si_->distance(path->getState(path->getStateCount() - 1), goalState) > same)
    path->append(goalState);

  double approxDistance = 0.0;
  if (!exact) {
    goal->isSatisfied(path->getState(path->getStateCount() - 1), &approxDistance);
    OMPL_INFORM("%s: %s after %llu expansions; reporting the path to the cell nearest the goal", getName().c_str(),
                timedOut ? "time is up" : "the goal is unreachable on the grid",
                static_cast<unsigned long long>(expansions_));
  } else {
    OMPL_INFORM("%s: found a path of %zu cells after %llu expansions", getName().c_str(), cells.size(),
                static_cast<unsigned long long>(expansions_));
  }
  lastPath_ = path;
  lastExact_ = exact;
  pdef_->addSolutionPath(path, !exact, approxDistance, getName());
  return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void GridAStar::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["expansions INTEGER"] = std::to_string(expansions_);
  if (!lastPath_ || lastPath_->getStateCount() == 0) return;
  const auto& states = lastPath_->getStates();
  data.addStartVertex(ob::PlannerDataVertex(states.front()));
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (i + 1 == states.size() && lastExact_)
      data.addGoalVertex(ob::PlannerDataVertex(states[i]));
    data.addEdge(ob::PlannerDataVertex(states[i - 1]), ob::PlannerDataVertex(states[i]));
  }
}

}  // namespace kinonav
