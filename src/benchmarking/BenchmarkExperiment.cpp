#include "kinonav/benchmarking/BenchmarkExperiment.h"

#include "kinonav/benchmarking/ReachablePairSampler.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include <cmath>
#include <sstream>

namespace kinonav {

namespace {
std::string str(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

double BenchmarkProblem::straightDistance() const { return std::hypot(goal.x - start.x, goal.y - start.y); }

BenchmarkExperiment::BenchmarkExperiment(BenchmarkConfig config) : config_(std::move(config)) {
  robot_ = RobotModel::fromYaml(config_.robot_path);
  const BenchmarkProblemSettings& settings = config_.problem;
  const bool needFootprint = settings.geometric_space == GeometricSpaceKind::SE2 ||
                             settings.collision_check == CollisionCheckKind::Footprint;
  for (const BenchmarkMap& m : config_.maps)
    costmaps_.push_back(std::make_shared<Costmap>(loadMap(m.path, m.movingai_resolution), robot_, config_.costmap));
  footprints_.resize(config_.maps.size());

  std::vector<std::unique_ptr<TraversableComponents>> components(config_.maps.size());
  for (std::size_t qi = 0; qi < config_.queries.size(); ++qi) {
    const BenchmarkQuery& q = config_.queries[qi];
    std::size_t mi = 0;
    while (config_.maps[mi].name != q.map) ++mi;
    const Costmap& costmap = *costmaps_[mi];
    if (!components[mi]) components[mi] = std::make_unique<TraversableComponents>(costmap, settings.cost_threshold);
    const FootprintChecker* fp = needFootprint ? footprint(mi).get() : nullptr;

    std::vector<std::pair<PlanarPose, PlanarPose>> pairs;
    if (q.random) {
      pairs = sampleReachablePairs(costmap, *components[mi], *q.random, settings.cost_threshold, fp, config_.source,
                                   q.field);
    } else {
      const auto checkPose = [&](const PlanarPose& p, const std::string& what) {
        const std::string field = q.field + "." + what;
        const std::string at = "(" + str(p.x) + ", " + str(p.y) + ")";
        if (!costmap.grid().containsPoint(p.x, p.y))
          throw InputError(config_.source, field, at + " is outside map '" + q.map + "'");
        const int cost = costmap.cost(p.x, p.y);
        if (cost >= settings.cost_threshold)
          throw InputError(config_.source, field,
                           at + " is in collision on map '" + q.map + "' (cost " + std::to_string(cost) +
                               " >= threshold " + std::to_string(settings.cost_threshold) + ")");
        if (fp != nullptr && fp->inCollision(p.x, p.y, p.yaw))
          throw InputError(config_.source, field, at + " with yaw " + str(p.yaw) + ": the footprint collides");
      };
      checkPose(*q.start, "start");
      checkPose(*q.goal, "goal");
      if (!components[mi]->connected(q.start->x, q.start->y, q.goal->x, q.goal->y))
        throw InputError(config_.source, q.field + ".goal",
                         "(" + str(q.goal->x) + ", " + str(q.goal->y) + ") cannot be reached from the start (" +
                             str(q.start->x) + ", " + str(q.start->y) + ") on map '" + q.map +
                             "' (no path of cells with cost below " + std::to_string(settings.cost_threshold) + ")");
      pairs.emplace_back(*q.start, *q.goal);
    }
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      BenchmarkProblem p;
      p.index = problems_.size();
      p.map_index = mi;
      p.map = q.map;
      p.query = qi;
      p.pair = k;
      p.start = pairs[k].first;
      p.goal = pairs[k].second;
      p.field = q.random ? q.field + ".random #" + std::to_string(k) : q.field;
      problems_.push_back(p);
    }
  }
}

std::shared_ptr<const FootprintChecker> BenchmarkExperiment::footprint(std::size_t mapIndex) const {
  if (!footprints_.at(mapIndex)) footprints_[mapIndex] = std::make_shared<FootprintChecker>(*costmaps_[mapIndex], robot_);
  return footprints_[mapIndex];
}

}  // namespace kinonav
