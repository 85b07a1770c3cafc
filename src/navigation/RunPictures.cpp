#include "kinonav/navigation/RunPictures.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/navigation/AnimatedGif.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace kinonav {

namespace {

const Color kAddedFill = Color::rgb(230, 80, 60, 0.55);
const Color kAddedLine = Color::rgb(190, 40, 30);
const Color kRemovedFill = Color::rgb(80, 200, 120, 0.35);
const Color kMovingFill = Color::rgb(240, 140, 20, 0.75);
const Color kMovingLine = Color::rgb(180, 90, 0);
const Color kPlan = Color::rgb(148, 103, 189, 0.55);
const Color kBand = Color::rgb(0, 150, 136);
const Color kExecuted = Color::rgb(31, 119, 180);

void drawShape(MapCanvas& canvas, const Shape& shape, const LineStyle& style, std::optional<Color> fill) {
  if (shape.kind() == Shape::Kind::Disc) {
    canvas.drawCircle(shape.centre().x(), shape.centre().y(), shape.radius(), style, fill);
    return;
  }
  RobotModel outline;
  outline.footprint = shape.vertices();
  canvas.drawFootprint(outline, 0.0, 0.0, 0.0, style, fill);
}

std::vector<Eigen::Vector2d> pointsOf(const Trajectory& t) {
  std::vector<Eigen::Vector2d> p;
  p.reserve(t.size());
  for (const auto& s : t.samples()) p.emplace_back(s.x, s.y);
  return p;
}

void drawGoals(MapCanvas& canvas, const RunPictureInput& in) {
  canvas.drawMarker(in.start.x, in.start.y, in.start.yaw, MarkerKind::Start, "start");
  for (std::size_t i = 0; i < in.goals.size(); ++i) {
    const bool last = i + 1 == in.goals.size();
    const std::string label = in.goals.size() == 1 ? "goal" : (last ? "goal " : "via ") + std::to_string(i + 1);
    canvas.drawMarker(in.goals[i].x, in.goals[i].y, in.goals[i].yaw, last ? MarkerKind::Goal : MarkerKind::Waypoint,
                      label);
  }
}

/// The true world's differences from the known map.
void drawDifferences(MapCanvas& canvas, const SimWorld& world, bool legend) {
  for (const auto& s : world.removedShapes()) drawShape(canvas, s, {kRemovedFill.withAlpha(0.9), 1.0, {4, 3}}, kRemovedFill);
  for (const auto& s : world.addedShapes()) drawShape(canvas, s, {kAddedLine, 1.2, {}}, kAddedFill);
  if (legend && !world.addedShapes().empty()) canvas.addLegend("obstacle not in the map", kAddedFill.withAlpha(1.0));
  if (legend && !world.removedShapes().empty()) canvas.addLegend("region gone from the map", kRemovedFill.withAlpha(1.0));
}

std::string fmt(double v, int digits = 1) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string xmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

}  // namespace

std::string base64Encode(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += table[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += table[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

MapCanvas runPicture(const RunPictureInput& in, int maxSide) {
  const SimWorld& world = *in.world;
  const SimulationReport& r = *in.report;
  MapCanvasOptions options;
  options.title = in.title;
  MapCanvas canvas(world.knownMap(), MapCanvas::fitScale(world.knownMap(), maxSide), options);
  canvas.drawOccupancy(world.knownMap());
  drawDifferences(canvas, world, true);
  const double tEnd = r.executed.empty() ? 0.0 : r.executed.back().t;
  for (std::size_t k = 0; k < world.movingObstacles().size(); ++k) {
    const MovingObstacle& m = world.movingObstacles()[k];
    std::vector<Eigen::Vector2d> track;
    for (double t = 0.0; t <= tEnd + 1e-9; t += 0.25) track.push_back(m.positionAt(t));
    canvas.drawPolyline(track, {kMovingLine.withAlpha(0.6), 1.0, {3, 3}}, k == 0 ? "moving obstacle track" : "");
    drawShape(canvas, m.shapeAt(0.0), {kMovingLine, 1.0, {2, 2}}, std::nullopt);
    drawShape(canvas, m.shapeAt(tEnd), {kMovingLine, 1.0, {}}, kMovingFill);
  }
  if (in.plans) {
    for (std::size_t i = 0; i < in.plans->size(); ++i)
      canvas.drawPolyline(pointsOf((*in.plans)[i]), {kPlan, i == 0 ? 1.6 : 1.0, i == 0 ? std::vector<double>{6, 3} : std::vector<double>{}},
                          i == 0 ? "global plans (" + std::to_string(in.plans->size()) + ", first dashed)" : "");
  }
  // Footprints every 2 s of the executed run.
  const double tick = r.executed.size() > 1 ? r.executed.samples()[1].t - r.executed.samples()[0].t : 1.0;
  const int every = std::max(1, static_cast<int>(std::lround(2.0 / std::max(1e-3, tick))));
  canvas.drawFootprints(*in.robot, r.executed, every, {kExecuted.withAlpha(0.5), 1.0, {}});
  canvas.drawTrajectory(r.executed, true, in.robot->maxSpeed(), {kExecuted, 2.6, {}});
  // Where the robot touched the true world.
  for (const auto& s : r.executed.samples())
    if (world.footprintCollides(in.robot->footprintAt(s.x, s.y, s.yaw), s.t))
      canvas.drawCircle(s.x, s.y, 0.25, {colors::kRed, 2.0, {}}, std::nullopt);
  if (r.collisions > 0) canvas.addLegend("collision (" + std::to_string(r.collisions) + ")", colors::kRed);
  drawGoals(canvas, in);
  return canvas;
}

MapCanvas framePicture(const RunPictureInput& in, std::size_t index, int maxSide) {
  const SimWorld& world = *in.world;
  const SimulationFrame& f = in.report->frames.at(index);
  MapCanvasOptions options;
  options.title = "t = " + fmt(f.t) + " s   " + toString(f.status);
  MapCanvas canvas(world.knownMap(), MapCanvas::fitScale(world.knownMap(), maxSide), options);
  // What the robot believes (persistent layer + cells marked by moving obstacles).
  OccupancyGrid belief = f.belief ? *f.belief : world.knownMap();
  for (const auto& [cx, cy] : f.movingCells)
    if (belief.inside(cx, cy)) belief.set(cx, cy, CellState::Occupied);
  canvas.drawOccupancy(belief);
  // The hidden truth, outlined: obstacles not in the map, and the moving obstacles now.
  for (const auto& s : world.addedShapes()) drawShape(canvas, s, {kAddedLine, 1.0, {3, 2}}, std::nullopt);
  for (const auto& s : f.moving) drawShape(canvas, s, {kMovingLine, 1.0, {}}, kMovingFill);
  if (in.plans && f.plan > 0) canvas.drawPolyline(pointsOf((*in.plans)[f.plan - 1]), {kPlan, 1.5, {}});
  // Executed so far.
  Trajectory sofar;
  for (const auto& s : in.report->executed.samples()) {
    if (s.t > f.t + 1e-9) break;
    sofar.append(s);
  }
  canvas.drawPolyline(pointsOf(sofar), {kExecuted, 2.0, {}});
  canvas.drawPolyline(pointsOf(f.band), {kBand, 2.5, {}});
  canvas.drawFootprint(*in.robot, f.robot.x, f.robot.y, f.robot.yaw, {kExecuted, 1.5, {}}, kExecuted.withAlpha(0.35));
  drawGoals(canvas, in);
  // The same legend in every frame, so that all frames have one size (an animation needs it).
  canvas.addLegend("global plan", kPlan.withAlpha(1.0));
  canvas.addLegend("local band", kBand);
  canvas.addLegend("executed", kExecuted);
  canvas.addLegend("belief: occupied", colors::kBlack);
  if (!world.movingObstacles().empty()) canvas.addLegend("moving obstacle", kMovingFill.withAlpha(1.0));
  if (!world.addedShapes().empty()) canvas.addLegend("obstacle not in the map", kAddedLine);
  return canvas;
}

std::string animatedSvg(const RunPictureInput& in, const MapCanvas& background, const std::string& backgroundPng) {
  const SimulationReport& r = *in.report;
  const auto& frames = r.frames;
  std::ostringstream os;
  os << std::fixed << std::setprecision(2);
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
     << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" width=\""
     << background.width() << "\" height=\"" << background.height() << "\" viewBox=\"0 0 " << background.width() << " "
     << background.height() << "\">\n"
     << "<title>" << xmlEscape(in.title) << " (animation)</title>\n"
     << "<image x=\"0\" y=\"0\" width=\"" << background.width() << "\" height=\"" << background.height()
     << "\" xlink:href=\"data:image/png;base64," << base64Encode(backgroundPng) << "\"/>\n";
  if (frames.empty()) {
    os << "</svg>\n";
    return os.str();
  }
  const double period = frames.size() > 1 ? frames[1].t - frames[0].t : 1.0;
  const double total = frames.back().t + period;  // loop length [s]
  auto px = [&](double x, double y) {
    const Eigen::Vector2d p = background.toPixel(x, y);
    std::ostringstream s;
    s << std::fixed << std::setprecision(1) << p.x() << "," << p.y();
    return s.str();
  };
  auto points = [&](const std::vector<Eigen::Vector2d>& pts) {
    std::string out;
    for (const auto& p : pts) out += px(p.x(), p.y()) + " ";
    return out;
  };
  const double ppm = background.pixelsPerMeter();
  auto shapeSvg = [&](const Shape& s, const std::string& style) {
    std::ostringstream e;
    e << std::fixed << std::setprecision(1);
    if (s.kind() == Shape::Kind::Disc) {
      const Eigen::Vector2d c = background.toPixel(s.centre().x(), s.centre().y());
      e << "<circle cx=\"" << c.x() << "\" cy=\"" << c.y() << "\" r=\"" << s.radius() * ppm << "\" " << style << "/>";
    } else {
      e << "<polygon points=\"" << points(s.vertices()) << "\" " << style << "/>";
    }
    return e.str();
  };
  // The executed path, revealed as the robot goes (dash offset keyed to the frames).
  std::vector<Eigen::Vector2d> path;
  std::vector<double> along;
  double length = 0.0;
  for (const auto& s : r.executed.samples()) {
    const Eigen::Vector2d p = background.toPixel(s.x, s.y);
    if (!path.empty()) length += (p - path.back()).norm();
    path.push_back(p);
    along.push_back(length);
  }
  if (length > 0.0) {
    std::ostringstream values, keys;
    std::size_t j = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      while (j + 1 < r.executed.size() && r.executed.samples()[j + 1].t <= frames[i].t + 1e-9) ++j;
      values << (i ? ";" : "") << length - along[j];
      keys << (i ? ";" : "") << frames[i].t / total;
    }
    values << ";" << 0.0;
    keys << ";" << 1.0;
    os << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" stroke-dasharray=\"" << length << " "
       << length << "\" points=\"";
    for (const auto& p : path) os << p.x() << "," << p.y() << " ";
    os << "\">\n  <animate attributeName=\"stroke-dashoffset\" dur=\"" << total << "s\" repeatCount=\"indefinite\" values=\""
       << values.str() << "\" keyTimes=\"" << keys.str() << "\"/>\n</polyline>\n";
  }
  // One group per frame, visible during its own slot of the loop.
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const SimulationFrame& f = frames[i];
    const double a = f.t / total, b = std::min(1.0, (f.t + period) / total);
    os << "<g visibility=\"hidden\">\n  <animate attributeName=\"visibility\" calcMode=\"discrete\" dur=\"" << total
       << "s\" repeatCount=\"indefinite\" values=\"hidden;visible;hidden\" keyTimes=\"0;" << std::setprecision(5) << a
       << ";" << b << "\"/>\n" << std::setprecision(2);
    if (in.plans && f.plan > 0)
      os << "  <polyline fill=\"none\" stroke=\"#946bbd\" stroke-opacity=\"0.6\" stroke-width=\"1.5\" points=\""
         << points(pointsOf((*in.plans)[f.plan - 1])) << "\"/>\n";
    for (const auto& s : f.moving) os << "  " << shapeSvg(s, "fill=\"#f08c14\" fill-opacity=\"0.75\" stroke=\"#b45a00\"") << "\n";
    if (f.band.size() > 1)
      os << "  <polyline fill=\"none\" stroke=\"#009688\" stroke-width=\"2.5\" points=\"" << points(pointsOf(f.band))
         << "\"/>\n";
    os << "  <polygon fill=\"#1f77b4\" fill-opacity=\"0.4\" stroke=\"#1f77b4\" stroke-width=\"1.5\" points=\""
       << points(in.robot->footprintAt(f.robot.x, f.robot.y, f.robot.yaw)) << "\"/>\n";
    const Eigen::Vector2d label = background.toPixel(in.world->knownMap().originX(),
                                                     in.world->knownMap().originY() + in.world->knownMap().heightMeters());
    os << "  <text x=\"" << label.x() + 6 << "\" y=\"" << label.y() + 16
       << "\" font-family=\"sans-serif\" font-size=\"13\" fill=\"#000\">t = " << std::setprecision(1) << f.t << " s "
       << toString(f.status) << "</text>\n" << std::setprecision(2);
    os << "</g>\n";
  }
  os << "</svg>\n";
  return os.str();
}

namespace {
/// \p image cropped or padded (white) to width x height.
RgbImage fitTo(const RgbImage& image, int width, int height) {
  if (image.width == width && image.height == height) return image;
  RgbImage out;
  out.width = width;
  out.height = height;
  out.rgb.assign(static_cast<std::size_t>(width) * height * 3, 255);
  for (int y = 0; y < std::min(height, image.height); ++y)
    for (int x = 0; x < std::min(width, image.width); ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[(static_cast<std::size_t>(y) * width + x) * 3 + c] = image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3 + c];
  return out;
}
}  // namespace

std::size_t writeRunPictures(const RunPictureInput& in, const std::string& dir) {
  int firstWidth = 0, firstHeight = 0;
  ensureDirectory(dir);
  const MapCanvas run = runPicture(in);
  run.save(dir + "/run.png");
  run.save(dir + "/run.svg");
  const std::string framesDir = dir + "/frames";
  ensureDirectory(framesDir);
  // Frames of an earlier run in the same folder would mix with these: remove them first.
  for (const auto& entry : std::filesystem::directory_iterator(framesDir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".png") std::filesystem::remove(entry.path());
  }
  const std::size_t n = in.report->frames.size();
  AnimatedGif gif;
  const double delay = n > 1 ? in.report->frames[1].t - in.report->frames[0].t : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%04zu.png", i);
    const MapCanvas frame = framePicture(in, i);
    frame.save(framesDir + name);
    RgbImage image = renderRgb(frame);
    if (gif.frames() > 0) image = fitTo(image, firstWidth, firstHeight);
    firstWidth = image.width;
    firstHeight = image.height;
    gif.addFrame(image, delay);
  }
  if (gif.frames() > 0) gif.save(dir + "/run.gif");
  // The animation's background: the known map with the true world's differences and the goals.
  MapCanvasOptions options;
  options.title = in.title;
  MapCanvas background(in.world->knownMap(), MapCanvas::fitScale(in.world->knownMap(), 640), options);
  background.drawOccupancy(in.world->knownMap());
  drawDifferences(background, *in.world, true);
  drawGoals(background, in);
  const std::string backgroundPath = framesDir + "/background.png";
  background.save(backgroundPath);
  writeFileAtomically(dir + "/run_animation.svg", animatedSvg(in, background, readFile(backgroundPath)));
  return n;
}

}  // namespace kinonav
