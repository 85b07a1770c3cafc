#include "TebBackEnd.h"

#include "kinonav/common/InputError.h"
#include "kinonav/render/Figure.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/render/PlotPanel.h"

#include <cmath>
#include <memory>

namespace kinonav::cli {

TebConfig tebConfigFromOptions(const std::string& model, const std::vector<std::string>& params) {
  TebConfig config;
  config.set("model", model, "option '--teb-model'");
  for (const std::string& kv : params) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("option '--teb-param'", "", "expected KEY=VALUE, got '" + kv + "'");
    config.set(kv.substr(0, eq), kv.substr(eq + 1), "option '--teb-param'");
  }
  config.validate("option '--teb-param'");
  return config;
}

void drawTebPlan(const std::string& base, const Costmap& costmap, const RobotModel& robot, const Trajectory& frontEnd,
                 const Trajectory& refined, const std::vector<double>& start, const std::vector<double>& goal,
                 const std::vector<ViaPoint>& via, const std::string& title, double maxSpeed) {
  auto canvas = std::make_shared<MapCanvas>(costmap.grid(), MapCanvas::fitScale(costmap.grid(), 900));
  canvas->setTitle(title);
  canvas->drawCostmap(costmap);
  std::vector<Eigen::Vector2d> frontPath;
  for (const auto& s : frontEnd.samples()) frontPath.emplace_back(s.x, s.y);
  canvas->drawPolyline(frontPath, LineStyle{colors::kGrey, 1.2, {5.0, 4.0}}, "front end");
  // A footprint every second of the refined motion.
  const double step = refined.size() > 1 ? refined.samples()[1].t - refined.samples()[0].t : 1.0;
  canvas->drawFootprints(robot, refined, std::max(1, static_cast<int>(std::lround(1.0 / step))));
  canvas->drawTrajectory(refined, true, maxSpeed);
  const double nan = std::nan("");
  canvas->drawMarker(start[0], start[1], start.size() >= 3 ? start[2] : nan, MarkerKind::Start, "start");
  for (std::size_t k = 0; k < via.size(); ++k)
    canvas->drawMarker(via[k].x, via[k].y, via[k].yaw ? *via[k].yaw : nan, MarkerKind::Waypoint,
                       "via " + std::to_string(k + 1) + (via[k].dwell > 0.0 ? " (" + std::to_string(via[k].dwell).substr(0, 3) + " s)" : ""));
  canvas->drawMarker(goal[0], goal[1], goal.size() >= 3 ? goal[2] : nan, MarkerKind::Goal, "goal");

  // Body-frame velocities against the limits.
  auto plot = std::make_shared<PlotPanel>(canvas->width(), 300, "body-frame velocity (TEB)");
  plot->setLabels("t [s]", "m/s, rad/s");
  std::vector<double> t, vx, vy, wz;
  for (const auto& s : refined.samples()) {
    const BodyVelocity b = toBodyFrame(s);
    t.push_back(s.t), vx.push_back(b.vx), vy.push_back(b.vy), wz.push_back(b.wz);
  }
  plot->addSeries("vx", t, vx, colors::kBlue);
  plot->addSeries("vy", t, vy, colors::kOrange);
  plot->addSeries("yaw rate", t, wz, colors::kGreen);
  plot->addLimit(robot.max_vel_x, "max_vel_x", colors::kBlue);
  if (robot.max_vel_x_backwards > 0.0) plot->addLimit(-robot.max_vel_x_backwards, "-max_vel_x_backwards", colors::kBlue);
  if (robot.max_vel_y > 0.0) {
    plot->addLimit(robot.max_vel_y, "max_vel_y", colors::kOrange);
    plot->addLimit(-robot.max_vel_y, "-max_vel_y", colors::kOrange);
  }
  plot->addLimit(robot.max_vel_theta, "max_vel_theta", colors::kGreen);
  plot->addLimit(-robot.max_vel_theta, "-max_vel_theta", colors::kGreen);

  Figure figure;
  figure.addRow({canvas});
  figure.addRow({plot});
  figure.save(base + ".png");
  figure.save(base + ".svg");
}

}  // namespace kinonav::cli
