#include "kinonav/robot/RobotModel.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/common/YamlFields.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

bool segmentsIntersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

// Crossing-number test; points on the boundary count as outside.
bool containsStrictly(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if (((a.y() > p.y()) != (b.y() > p.y())) &&
        (p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()))
      inside = !inside;
  }
  return inside;
}

}  // namespace

RobotModel RobotModel::fromYaml(const std::string& path) {
  const YamlFields f(loadYamlFile(path), path);
  f.rejectUnknownKeys({"name", "max_vel_x", "max_vel_x_backwards", "max_vel_y", "max_vel_theta", "max_vel_trans",
                       "acc_lim_x", "acc_lim_y", "acc_lim_theta", "footprint", "footprint_radius", "driver",
                       "notes", "source_of_values"});
  RobotModel r;
  r.source = path;
  r.name = f.requireString("name");
  r.max_vel_x = f.requireNonNegative("max_vel_x");
  r.max_vel_x_backwards = f.requireNonNegative("max_vel_x_backwards");
  r.max_vel_y = f.requireNonNegative("max_vel_y");
  r.max_vel_theta = f.requireNonNegative("max_vel_theta");
  r.max_vel_trans = f.has("max_vel_trans") ? f.requireNonNegative("max_vel_trans") : 0.0;
  r.acc_lim_x = f.requireNonNegative("acc_lim_x");
  r.acc_lim_y = f.requireNonNegative("acc_lim_y");
  r.acc_lim_theta = f.requireNonNegative("acc_lim_theta");
  if (f.has("footprint_radius")) r.footprint_radius = f.requireNonNegative("footprint_radius");
  if (f.has("footprint")) {
    const YAML::Node poly = f.node()["footprint"];
    if (!poly.IsSequence()) f.fail("footprint", "expected a list of [x, y] vertices");
    for (std::size_t i = 0; i < poly.size(); ++i) {
      if (!poly[i].IsSequence() || poly[i].size() != 2)
        f.fail("footprint", "vertex " + std::to_string(i) + ": expected [x, y]");
      double xy[2];
      for (int k = 0; k < 2; ++k)
        if (!poly[i][k].IsScalar() || !parseFiniteDouble(poly[i][k].Scalar(), xy[k]))
          f.fail("footprint", "vertex " + std::to_string(i) + ": expected finite numbers");
      r.footprint.emplace_back(xy[0], xy[1]);
    }
  }
  if (f.has("driver")) {
    const YamlFields driver = f.child("driver");
    driver.rejectUnknownKeys({"sign"});
    if (driver.has("sign")) {
      const YamlFields sign = driver.child("sign");
      sign.rejectUnknownKeys({"vx", "vy", "wz"});
      auto readSign = [&](const char* key) {
        const int s = sign.optionalInt(key, 1);
        if (s != 1 && s != -1) sign.fail(key, "must be 1 or -1, got " + std::to_string(s));
        return s;
      };
      r.driver_signs = {readSign("vx"), readSign("vy"), readSign("wz")};
    }
  }
  r.validate();
  return r;
}

void RobotModel::validate() const {
  auto fail = [&](const std::string& field, const std::string& problem) { throw InputError(source, field, problem); };
  const std::pair<const char*, double> limits[] = {
      {"max_vel_x", max_vel_x},         {"max_vel_x_backwards", max_vel_x_backwards},
      {"max_vel_y", max_vel_y},         {"max_vel_theta", max_vel_theta},
      {"max_vel_trans", max_vel_trans}, {"acc_lim_x", acc_lim_x},
      {"acc_lim_y", acc_lim_y},         {"acc_lim_theta", acc_lim_theta},
      {"footprint_radius", footprint_radius}};
  for (const auto& [field, value] : limits)
    if (!std::isfinite(value) || value < 0.0) fail(field, "must be a finite number >= 0, got " + std::to_string(value));
  if (!(max_vel_x > 0.0)) fail("max_vel_x", "must be > 0 (the robot must be able to move forward)");
  if (!(acc_lim_x > 0.0)) fail("acc_lim_x", "must be > 0");
  if (max_vel_y > 0.0 && !(acc_lim_y > 0.0)) fail("acc_lim_y", "must be > 0 when max_vel_y > 0");
  if (max_vel_theta > 0.0 && !(acc_lim_theta > 0.0)) fail("acc_lim_theta", "must be > 0 when max_vel_theta > 0");
  if (!footprint.empty()) {
    if (footprint_radius > 0.0) fail("footprint_radius", "give either a footprint polygon or a radius, not both");
    if (footprint.size() < 3) fail("footprint", "a polygon needs at least 3 vertices");
    double area2 = 0.0;
    for (std::size_t i = 0; i < footprint.size(); ++i) area2 += cross(footprint[i], footprint[(i + 1) % footprint.size()]);
    if (std::fabs(area2) < 1e-12) fail("footprint", "polygon has zero area");
    const std::size_t n = footprint.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (i == 0 && j == n - 1) continue;
        if (segmentsIntersect(footprint[i], footprint[(i + 1) % n], footprint[j], footprint[(j + 1) % n]))
          fail("footprint", "polygon edges cross each other");
      }
    if (!containsStrictly(footprint, Eigen::Vector2d::Zero()))
      fail("footprint", "the body origin (0, 0) must lie strictly inside the polygon");
  }
}

double RobotModel::maxSpeed() const {
  const double perAxis = std::hypot(std::max(max_vel_x, max_vel_x_backwards), max_vel_y);
  return max_vel_trans > 0.0 ? std::min(perAxis, max_vel_trans) : perAxis;
}

double RobotModel::inscribedRadius() const {
  if (footprint.empty()) return footprint_radius;
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < footprint.size(); ++i)
    r = std::min(r, pointSegmentDistance(Eigen::Vector2d::Zero(), footprint[i], footprint[(i + 1) % footprint.size()]));
  return r;
}

double RobotModel::circumscribedRadius() const {
  if (footprint.empty()) return footprint_radius;
  double r = 0.0;
  for (const auto& v : footprint) r = std::max(r, v.norm());
  return r;
}

std::vector<Eigen::Vector2d> RobotModel::footprintAt(double x, double y, double yaw) const {
  std::vector<Eigen::Vector2d> body = footprint;
  if (body.empty() && footprint_radius > 0.0)
    for (int k = 0; k < 16; ++k)
      body.emplace_back(footprint_radius * std::cos(k * M_PI / 8), footprint_radius * std::sin(k * M_PI / 8));
  const PlaneRotation frame(yaw);
  std::vector<Eigen::Vector2d> world;
  world.reserve(body.size());
  for (const auto& p : body) world.push_back(frame.placeAt(x, y, p.x(), p.y()));
  return world;
}

}  // namespace kinonav
