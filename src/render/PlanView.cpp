#include "kinonav/render/PlanView.h"

#include "kinonav/render/ViewerData.h"
#include "kinonav/render/ViewerMap.h"

#include <nlohmann/json.hpp>

#include <stdexcept>

namespace kinonav {

std::string planViewJson(const PlanViewInput& input) {
  if (input.costmap == nullptr || input.robot == nullptr)
    throw std::invalid_argument("planViewJson: needs a costmap and a robot");
  nlohmann::json j;
  j["kind"] = "plan";
  j["title"] = input.title;
  j["status"] = input.status;
  j["reason"] = input.reason;
  j["map"] = nlohmann::json::parse(viewerMapJson(*input.costmap));
  j["robot"] = nlohmann::json::parse(viewerRobotJson(*input.robot));
  j["trajectory"] = input.trajectory.empty() ? nlohmann::json(nullptr)
                                             : nlohmann::json::parse(viewerTrajectoryJson(input.trajectory));
  j["front_end"] = input.front_end.empty() ? nlohmann::json(nullptr)
                                           : nlohmann::json::parse(viewerTrajectoryJson(input.front_end));
  j["start"] = input.start;
  j["goal"] = input.goal;
  j["via"] = input.via;
  j["summary"] = input.summary_json.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(input.summary_json);
  return j.dump();
}

}  // namespace kinonav
