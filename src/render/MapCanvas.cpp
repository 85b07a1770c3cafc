#include "kinonav/render/MapCanvas.h"

#include "RenderContext.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace kinonav {

using render_detail::drawLabel;
using render_detail::HAlign;
using render_detail::labelWidth;
using render_detail::setColor;
using render_detail::VAlign;

namespace {

constexpr double kTitleSize = 15.0;
constexpr double kTickSize = 10.0;
constexpr double kLegendSize = 11.0;
constexpr int kTitleHeight = 26;
constexpr int kColorBarWidth = 14;
constexpr int kPanelGap = 14;

struct LegendEntry {
  std::string label;
  Color color;
  bool line = false;  // a line sample instead of a swatch
};

struct ColorBar {
  std::string label;
  double lo = 0.0, hi = 1.0;
};

std::shared_ptr<cairo_surface_t> makeCellImage(int w, int h, const std::function<Color(int, int)>& colorOf) {
  std::shared_ptr<cairo_surface_t> img(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h), cairo_surface_destroy);
  if (cairo_surface_status(img.get()) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("MapCanvas: cannot allocate a " + std::to_string(w) + "x" + std::to_string(h) + " image");
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  auto to8 = [](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  for (int row = 0; row < h; ++row) {
    auto* line = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(row) * stride);
    const int cy = h - 1 - row;  // image row 0 is the top of the map
    for (int cx = 0; cx < w; ++cx) {
      const Color c = colorOf(cx, cy);
      const double a = std::clamp(c.a, 0.0, 1.0);  // ARGB32 is premultiplied
      line[cx] = (to8(a) << 24) | (to8(c.r * a) << 16) | (to8(c.g * a) << 8) | to8(c.b * a);
    }
  }
  cairo_surface_mark_dirty(img.get());
  return img;
}

void applyStyle(cairo_t* cr, const LineStyle& style) {
  setColor(cr, style.color);
  cairo_set_line_width(cr, style.width);
  cairo_set_dash(cr, style.dash.empty() ? nullptr : style.dash.data(), static_cast<int>(style.dash.size()), 0.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
}

}  // namespace

struct MapCanvas::Impl {
  using Op = std::function<void(cairo_t*, const Impl&)>;

  double minX = 0.0, minY = 0.0, maxX = 1.0, maxY = 1.0, ppm = 1.0;
  MapCanvasOptions options;
  std::vector<Op> ops;
  std::vector<LegendEntry> legend;
  std::optional<ColorBar> colorBar;

  int mapWidth() const { return static_cast<int>(std::ceil((maxX - minX) * ppm - 1e-9)); }
  int mapHeight() const { return static_cast<int>(std::ceil((maxY - minY) * ppm - 1e-9)); }
  int left() const { return options.margin; }
  int top() const { return options.margin / 3 + (options.title.empty() ? 0 : kTitleHeight); }
  int bottom() const { return options.margin; }
  int panelWidth() const {
    if (legend.empty() && !colorBar) return options.margin / 3;
    double w = 0.0;
    for (const auto& e : legend) w = std::max(w, 22.0 + labelWidth(e.label, kLegendSize));
    if (colorBar) {
      w = std::max(w, kColorBarWidth + 6.0 + labelWidth(render_detail::tickLabel(colorBar->hi, 0.01), kTickSize) + 4.0);
      w = std::max(w, labelWidth(colorBar->label, kLegendSize));
    }
    return kPanelGap + static_cast<int>(std::ceil(w)) + 10;
  }
  // The colour bar fills the height left beside the map, within [80, 260] units.
  double colorBarHeight(double barTop) const { return std::clamp(top() + mapHeight() - barTop - 8.0, 80.0, 260.0); }
  // Where the legend and colour bar panel ends (picture y).
  double panelBottom() const {
    double y = top() + 18.0 * legend.size();
    if (colorBar) {
      y += (legend.empty() ? 0.0 : 12.0) + 18.0;
      y += colorBarHeight(y) + kTickSize;
    }
    return y;
  }
  Eigen::Vector2d toPixel(double x, double y) const { return {left() + (x - minX) * ppm, top() + (maxY - y) * ppm}; }

  void moveTo(cairo_t* cr, const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = toPixel(p.x(), p.y());
    cairo_move_to(cr, q.x(), q.y());
  }
  void lineTo(cairo_t* cr, const Eigen::Vector2d& p) const {
    const Eigen::Vector2d q = toPixel(p.x(), p.y());
    cairo_line_to(cr, q.x(), q.y());
  }
  void polygon(cairo_t* cr, const std::vector<Eigen::Vector2d>& pts) const {
    if (pts.empty()) return;
    moveTo(cr, pts.front());
    for (std::size_t i = 1; i < pts.size(); ++i) lineTo(cr, pts[i]);
    cairo_close_path(cr);
  }

  void addLegend(const std::string& label, const Color& color, bool line) {
    if (label.empty()) return;
    for (const auto& e : legend)
      if (e.label == label) return;
    legend.push_back({label, color, line});
  }

  void drawCellImage(cairo_t* cr, const std::shared_ptr<cairo_surface_t>& img, double originX, double originY,
                     double resolution, int rows) const {
    const Eigen::Vector2d topLeft = toPixel(originX, originY + rows * resolution);
    cairo_save(cr);
    cairo_translate(cr, topLeft.x(), topLeft.y());
    cairo_scale(cr, resolution * ppm, resolution * ppm);
    cairo_set_source_surface(cr, img.get(), 0.0, 0.0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
  }

  void drawAxes(cairo_t* cr) const {
    const double x0 = left(), y0 = top(), w = mapWidth(), h = mapHeight();
    cairo_save(cr);
    cairo_set_line_width(cr, 1.0);
    setColor(cr, colors::kGrey);
    cairo_rectangle(cr, x0 - 0.5, y0 - 0.5, w + 1.0, h + 1.0);
    cairo_stroke(cr);
    if (options.axes) {
      const double step = render_detail::niceStep(std::max(maxX - minX, maxY - minY), 8);
      for (double v = std::ceil(minX / step - 1e-9) * step; v <= maxX + 1e-9 * step; v += step) {
        const double px = toPixel(v, minY).x();
        cairo_move_to(cr, px, y0 + h + 0.5);
        cairo_line_to(cr, px, y0 + h + 5.0);
        drawLabel(cr, px, y0 + h + 7.0, render_detail::tickLabel(v, step), kTickSize, colors::kBlack, HAlign::Center,
                  VAlign::Top);
      }
      for (double v = std::ceil(minY / step - 1e-9) * step; v <= maxY + 1e-9 * step; v += step) {
        const double py = toPixel(minX, v).y();
        cairo_move_to(cr, x0 - 0.5, py);
        cairo_line_to(cr, x0 - 5.0, py);
        drawLabel(cr, x0 - 7.0, py, render_detail::tickLabel(v, step), kTickSize, colors::kBlack, HAlign::Right,
                  VAlign::Middle);
      }
      setColor(cr, colors::kGrey);
      cairo_stroke(cr);
      drawLabel(cr, x0 + w, y0 + h + 7.0 + kTickSize + 4.0, "x [m]", kTickSize, colors::kGrey, HAlign::Right,
                VAlign::Top);
    }
    cairo_restore(cr);
  }

  void drawPanel(cairo_t* cr) const {
    double x = left() + mapWidth() + kPanelGap;
    double y = top();
    for (const auto& e : legend) {
      if (e.line) {
        setColor(cr, e.color);
        cairo_set_line_width(cr, 3.0);
        cairo_move_to(cr, x, y + 6.0);
        cairo_line_to(cr, x + 14.0, y + 6.0);
        cairo_stroke(cr);
      } else {
        cairo_rectangle(cr, x, y, 14.0, 12.0);
        setColor(cr, e.color);
        cairo_fill_preserve(cr);
        setColor(cr, colors::kGrey);
        cairo_set_line_width(cr, 0.8);
        cairo_stroke(cr);
      }
      drawLabel(cr, x + 20.0, y + 6.0, e.label, kLegendSize, colors::kBlack, HAlign::Left, VAlign::Middle);
      y += 18.0;
    }
    if (colorBar) {
      y += legend.empty() ? 0.0 : 12.0;
      drawLabel(cr, x, y, colorBar->label, kLegendSize, colors::kBlack, HAlign::Left, VAlign::Top);
      y += 18.0;
      const double barHeight = colorBarHeight(y);
      const int steps = 64;
      for (int i = 0; i < steps; ++i) {  // top of the bar is the high end
        const double t0 = static_cast<double>(i) / steps;
        setColor(cr, rampColor(1.0 - (i + 0.5) / steps));
        cairo_rectangle(cr, x, y + t0 * barHeight, kColorBarWidth, barHeight / steps + 0.6);
        cairo_fill(cr);
      }
      setColor(cr, colors::kGrey);
      cairo_set_line_width(cr, 0.8);
      cairo_rectangle(cr, x, y, kColorBarWidth, barHeight);
      cairo_stroke(cr);
      const double range = colorBar->hi - colorBar->lo;
      const double step = render_detail::niceStep(range, std::max(2, static_cast<int>(barHeight / 28.0)));
      for (double v = std::ceil(colorBar->lo / step - 1e-9) * step; v <= colorBar->hi + 1e-9 * step; v += step) {
        const double py = y + (1.0 - (v - colorBar->lo) / range) * barHeight;
        drawLabel(cr, x + kColorBarWidth + 4.0, py, render_detail::tickLabel(v, step), kTickSize, colors::kBlack,
                  HAlign::Left, VAlign::Middle);
      }
    }
  }
};

MapCanvas::MapCanvas(const OccupancyGrid& grid, double pixelsPerMeter, MapCanvasOptions options)
    : MapCanvas(grid.originX(), grid.originY(), grid.originX() + grid.widthMeters(), grid.originY() + grid.heightMeters(),
                pixelsPerMeter, std::move(options)) {}

MapCanvas::MapCanvas(double minX, double minY, double maxX, double maxY, double pixelsPerMeter,
                     MapCanvasOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (!(std::isfinite(minX) && std::isfinite(minY) && std::isfinite(maxX) && std::isfinite(maxY)) || !(maxX > minX) ||
      !(maxY > minY))
    throw std::invalid_argument("MapCanvas: the world rectangle must be finite and non-empty");
  if (!(pixelsPerMeter > 0.0) || !std::isfinite(pixelsPerMeter))
    throw std::invalid_argument("MapCanvas: pixelsPerMeter must be a finite number > 0");
  impl_->minX = minX;
  impl_->minY = minY;
  impl_->maxX = maxX;
  impl_->maxY = maxY;
  impl_->ppm = pixelsPerMeter;
  impl_->options = std::move(options);
  if (impl_->mapWidth() > 20000 || impl_->mapHeight() > 20000)
    throw std::invalid_argument("MapCanvas: picture too large (" + std::to_string(impl_->mapWidth()) + "x" +
                                std::to_string(impl_->mapHeight()) + "); lower pixelsPerMeter");
}

MapCanvas::~MapCanvas() = default;
MapCanvas::MapCanvas(MapCanvas&&) noexcept = default;
MapCanvas& MapCanvas::operator=(MapCanvas&&) noexcept = default;

double MapCanvas::fitScale(const OccupancyGrid& grid, int maxSide) {
  const double cells = std::max(grid.width(), grid.height());
  // Whole pixels per cell keep cell edges crisp; at least one pixel per cell.
  const double pixelsPerCell = std::max(1.0, std::floor(maxSide / cells));
  return pixelsPerCell / grid.resolution();
}

void MapCanvas::setTitle(std::string title) { impl_->options.title = std::move(title); }
double MapCanvas::pixelsPerMeter() const { return impl_->ppm; }
Eigen::Vector2d MapCanvas::toPixel(double x, double y) const { return impl_->toPixel(x, y); }

void MapCanvas::drawOccupancy(const OccupancyGrid& grid) {
  auto img = makeCellImage(grid.width(), grid.height(), [&grid](int cx, int cy) {
    switch (grid.at(cx, cy)) {
      case CellState::Free: return colors::kWhite;
      case CellState::Occupied: return colors::kBlack;
      case CellState::Unknown: break;
    }
    return colors::kLightGrey;
  });
  impl_->ops.push_back([img, ox = grid.originX(), oy = grid.originY(), res = grid.resolution(),
                        rows = grid.height()](cairo_t* cr, const Impl& c) { c.drawCellImage(cr, img, ox, oy, res, rows); });
}

void MapCanvas::drawCostmap(const Costmap& costmap, bool legend) {
  const OccupancyGrid& grid = costmap.grid();
  // Unknown cells stay grey even when the costmap makes them lethal: the picture tells them apart.
  auto img = makeCellImage(grid.width(), grid.height(), [&costmap, &grid](int cx, int cy) {
    return grid.at(cx, cy) == CellState::Unknown ? costColor(costs::kUnknown) : costColor(costmap.cellCost(cx, cy));
  });
  impl_->ops.push_back([img, ox = grid.originX(), oy = grid.originY(), res = grid.resolution(),
                        rows = grid.height()](cairo_t* cr, const Impl& c) { c.drawCellImage(cr, img, ox, oy, res, rows); });
  if (legend) {
    impl_->addLegend("lethal (254)", costColor(costs::kLethal), false);
    impl_->addLegend("inscribed (253)", costColor(costs::kInscribed), false);
    impl_->addLegend("inflated (252)", costColor(costs::kMaxInflated), false);
    impl_->addLegend("inflated (64)", costColor(64), false);
    impl_->addLegend("inflated (1)", costColor(1), false);
    if (grid.count(CellState::Unknown) > 0)
      impl_->addLegend(costmap.params().unknown_is_obstacle ? "unknown (lethal)" : "unknown (255)",
                       costColor(costs::kUnknown), false);
  }
}

void MapCanvas::drawPolyline(const std::vector<Eigen::Vector2d>& points, const LineStyle& style,
                             const std::string& legendLabel) {
  if (points.size() < 2) return;
  impl_->ops.push_back([points, style](cairo_t* cr, const Impl& c) {
    c.moveTo(cr, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) c.lineTo(cr, points[i]);
    applyStyle(cr, style);
    cairo_stroke(cr);
  });
  impl_->addLegend(legendLabel, style.color, true);
}

void MapCanvas::drawTrajectory(const Trajectory& trajectory, bool colourBySpeed, double maxSpeed,
                               const LineStyle& style) {
  if (trajectory.size() < 2) return;
  std::vector<Eigen::Vector2d> points;
  std::vector<double> speeds;
  for (const auto& s : trajectory.samples()) {
    points.emplace_back(s.x, s.y);
    speeds.push_back(std::hypot(s.vx, s.vy));
  }
  if (!colourBySpeed) {
    drawPolyline(points, style);
    return;
  }
  if (!(maxSpeed > 0.0)) maxSpeed = *std::max_element(speeds.begin(), speeds.end());
  if (!(maxSpeed > 0.0)) maxSpeed = 1.0;
  impl_->ops.push_back([points, speeds, maxSpeed, width = style.width](cairo_t* cr, const Impl& c) {
    cairo_set_line_width(cr, width);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      c.moveTo(cr, points[i]);
      c.lineTo(cr, points[i + 1]);
      setColor(cr, rampColor(0.5 * (speeds[i] + speeds[i + 1]) / maxSpeed));
      cairo_stroke(cr);
    }
  });
  if (impl_->colorBar)
    impl_->colorBar->hi = std::max(impl_->colorBar->hi, maxSpeed);
  else
    impl_->colorBar = ColorBar{"speed [m/s]", 0.0, maxSpeed};
}

void MapCanvas::drawFootprint(const RobotModel& robot, double x, double y, double yaw, const LineStyle& style,
                              std::optional<Color> fill) {
  if (robot.isPoint()) return;
  std::vector<Eigen::Vector2d> outline = robot.footprintAt(x, y, yaw);
  if (robot.footprint.empty()) {  // a circle: draw it round rather than as 16 vertices
    drawCircle(x, y, robot.footprint_radius, style, fill);
    return;
  }
  impl_->ops.push_back([outline, style, fill](cairo_t* cr, const Impl& c) {
    c.polygon(cr, outline);
    if (fill) {
      setColor(cr, *fill);
      cairo_fill_preserve(cr);
    }
    applyStyle(cr, style);
    cairo_stroke(cr);
  });
}

void MapCanvas::drawFootprints(const RobotModel& robot, const Trajectory& trajectory, int every,
                               const LineStyle& style) {
  if (trajectory.empty()) return;
  every = std::max(1, every);
  const auto& s = trajectory.samples();
  for (std::size_t i = 0; i < s.size(); i += static_cast<std::size_t>(every)) drawFootprint(robot, s[i].x, s[i].y, s[i].yaw, style);
  if ((s.size() - 1) % static_cast<std::size_t>(every) != 0) drawFootprint(robot, s.back().x, s.back().y, s.back().yaw, style);
}

void MapCanvas::drawTree(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& edges, const Color& color) {
  impl_->ops.push_back([edges, color](cairo_t* cr, const Impl& c) {
    for (const auto& [a, b] : edges) {
      c.moveTo(cr, a);
      c.lineTo(cr, b);
    }
    setColor(cr, color);
    cairo_set_line_width(cr, 0.7);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_stroke(cr);
  });
}

void MapCanvas::drawTree(const std::vector<std::vector<Eigen::Vector2d>>& curves, const Color& color) {
  impl_->ops.push_back([curves, color](cairo_t* cr, const Impl& c) {
    for (const auto& curve : curves) {
      if (curve.size() < 2) continue;
      c.moveTo(cr, curve.front());
      for (std::size_t i = 1; i < curve.size(); ++i) c.lineTo(cr, curve[i]);
    }
    setColor(cr, color);
    cairo_set_line_width(cr, 0.7);
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_stroke(cr);
  });
}

void MapCanvas::drawMarker(double x, double y, double yaw, MarkerKind kind, const std::string& label) {
  const Color color = kind == MarkerKind::Start ? colors::kStart : kind == MarkerKind::Goal ? colors::kGoal : colors::kOrange;
  impl_->ops.push_back([x, y, yaw, color, label](cairo_t* cr, const Impl& c) {
    const Eigen::Vector2d p = c.toPixel(x, y);
    constexpr double radius = 6.0, arrow = 22.0, head = 7.0;
    cairo_set_dash(cr, nullptr, 0, 0.0);
    if (std::isfinite(yaw)) {
      const Eigen::Vector2d d(std::cos(yaw), -std::sin(yaw));  // picture y points down
      const Eigen::Vector2d n(-d.y(), d.x());
      const Eigen::Vector2d tip = p + arrow * d;
      cairo_move_to(cr, p.x(), p.y());
      cairo_line_to(cr, tip.x(), tip.y());
      setColor(cr, color);
      cairo_set_line_width(cr, 2.5);
      cairo_stroke(cr);
      const Eigen::Vector2d b1 = tip - head * d + 0.55 * head * n, b2 = tip - head * d - 0.55 * head * n;
      cairo_move_to(cr, tip.x(), tip.y());
      cairo_line_to(cr, b1.x(), b1.y());
      cairo_line_to(cr, b2.x(), b2.y());
      cairo_close_path(cr);
      cairo_fill(cr);
    }
    cairo_arc(cr, p.x(), p.y(), radius, 0.0, 2.0 * M_PI);
    setColor(cr, color);
    cairo_fill_preserve(cr);
    setColor(cr, colors::kWhite);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
    if (!label.empty())
      drawLabel(cr, p.x() + radius + 3.0, p.y() + radius + 3.0, label, 12.0, color, HAlign::Left, VAlign::Top, true);
  });
}

void MapCanvas::drawCircle(double x, double y, double radius, const LineStyle& style, std::optional<Color> fill) {
  impl_->ops.push_back([x, y, radius, style, fill](cairo_t* cr, const Impl& c) {
    const Eigen::Vector2d p = c.toPixel(x, y);
    cairo_new_sub_path(cr);
    cairo_arc(cr, p.x(), p.y(), radius * c.ppm, 0.0, 2.0 * M_PI);
    if (fill) {
      setColor(cr, *fill);
      cairo_fill_preserve(cr);
    }
    applyStyle(cr, style);
    cairo_stroke(cr);
  });
}

void MapCanvas::drawText(double x, double y, const std::string& text, double size, const Color& color) {
  impl_->ops.push_back([x, y, text, size, color](cairo_t* cr, const Impl& c) {
    const Eigen::Vector2d p = c.toPixel(x, y);
    drawLabel(cr, p.x(), p.y(), text, size, color);
  });
}

void MapCanvas::addLegend(const std::string& label, const Color& color) { impl_->addLegend(label, color, false); }

int MapCanvas::width() const { return impl_->left() + impl_->mapWidth() + impl_->panelWidth(); }
int MapCanvas::height() const {
  return std::max(impl_->top() + impl_->mapHeight() + impl_->bottom(), static_cast<int>(std::ceil(impl_->panelBottom())) + 6);
}

void MapCanvas::draw(render_detail::Context& context) const {
  cairo_t* cr = context.cr;
  const Impl& c = *impl_;
  cairo_save(cr);
  if (!c.options.title.empty())
    drawLabel(cr, width() / 2.0, c.options.margin / 3.0 + kTitleHeight / 2.0, c.options.title, kTitleSize,
              colors::kBlack, HAlign::Center, VAlign::Middle, true);
  // Map content is clipped to the map rectangle.
  cairo_save(cr);
  cairo_rectangle(cr, c.left(), c.top(), c.mapWidth(), c.mapHeight());
  cairo_clip(cr);
  for (const auto& op : c.ops) {
    cairo_save(cr);
    cairo_new_path(cr);
    op(cr, c);
    cairo_restore(cr);
  }
  cairo_restore(cr);
  c.drawAxes(cr);
  c.drawPanel(cr);
  cairo_restore(cr);
}

}  // namespace kinonav
