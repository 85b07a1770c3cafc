#include "kinonav/render/ViewerData.h"

#include "kinonav/common/PlaneRotation.h"

#include <nlohmann/json.hpp>

#include <cmath>

namespace kinonav {

namespace {

/// Short numbers keep view.html small; NaN/inf become null (JSON has no such numbers).
nlohmann::json rounded(double v) {
  if (!std::isfinite(v)) return nullptr;
  return std::round(v * 1e4) / 1e4;
}

}  // namespace

std::string viewerRobotJson(const RobotModel& robot) {
  nlohmann::json footprint = nlohmann::json::array();
  if (!robot.footprint.empty()) {
    for (const auto& p : robot.footprint) footprint.push_back({p.x(), p.y()});
  } else if (robot.footprint_radius > 0.0) {
    for (int i = 0; i < 16; ++i) {
      const double a = 2.0 * M_PI * i / 16.0;
      footprint.push_back({robot.footprint_radius * std::cos(a), robot.footprint_radius * std::sin(a)});
    }
  }
  nlohmann::json j;
  j["name"] = robot.name;
  j["footprint"] = footprint;
  j["limits"] = {{"max_vel_x", robot.max_vel_x},         {"max_vel_x_backwards", robot.max_vel_x_backwards},
                 {"max_vel_y", robot.max_vel_y},         {"max_vel_theta", robot.max_vel_theta},
                 {"max_vel_trans", robot.max_vel_trans}, {"acc_lim_x", robot.acc_lim_x},
                 {"acc_lim_y", robot.acc_lim_y},         {"acc_lim_theta", robot.acc_lim_theta}};
  return j.dump();
}

std::string viewerTrajectoryJson(const Trajectory& trajectory) {
  const auto& s = trajectory.samples();
  nlohmann::json t = nlohmann::json::array(), x = t, y = t, yaw = t, vx = t, vy = t, wz = t, ax = t, ay = t, speed = t,
                 bvx = t, bvy = t, bax = t, bay = t, dwz = t;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const TrajectorySample& p = s[i];
    const BodyVelocity body = toBodyFrame(p);
    const Eigen::Vector2d bodyAcceleration = PlaneRotation(p.yaw).toBody(p.ax, p.ay);
    const double baxi = bodyAcceleration.x(), bayi = bodyAcceleration.y();
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = i + 1 < s.size() ? i + 1 : i;
    const double span = s[hi].t - s[lo].t;
    t.push_back(rounded(p.t));
    x.push_back(rounded(p.x));
    y.push_back(rounded(p.y));
    yaw.push_back(rounded(p.yaw));
    vx.push_back(rounded(p.vx));
    vy.push_back(rounded(p.vy));
    wz.push_back(rounded(p.wz));
    ax.push_back(rounded(p.ax));
    ay.push_back(rounded(p.ay));
    speed.push_back(rounded(std::hypot(p.vx, p.vy)));
    bvx.push_back(rounded(body.vx));
    bvy.push_back(rounded(body.vy));
    bax.push_back(rounded(baxi));
    bay.push_back(rounded(bayi));
    dwz.push_back(rounded(span > 0.0 ? (s[hi].wz - s[lo].wz) / span : 0.0));
  }
  nlohmann::json j;
  j["t"] = t, j["x"] = x, j["y"] = y, j["yaw"] = yaw, j["vx"] = vx, j["vy"] = vy, j["wz"] = wz, j["ax"] = ax,
  j["ay"] = ay, j["speed"] = speed, j["bvx"] = bvx, j["bvy"] = bvy, j["bax"] = bax, j["bay"] = bay, j["dwz"] = dwz;
  return j.dump();
}

}  // namespace kinonav
