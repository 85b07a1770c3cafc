#include "kinonav/render/PlotPanel.h"

#include "RenderContext.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace kinonav {

using render_detail::drawLabel;
using render_detail::HAlign;
using render_detail::labelWidth;
using render_detail::setColor;
using render_detail::VAlign;

namespace {
constexpr double kTickSize = 10.0;
constexpr double kLabelSize = 11.0;
constexpr double kTitleSize = 13.0;

struct Series {
  std::string label;
  std::vector<double> x, y;
  Color color;
  double width = 1.6;
};

struct Limit {
  double y = 0.0;
  std::string label;
  Color color;
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};
}  // namespace

struct PlotPanel::Impl {
  int width = 400, height = 200;
  std::string title, xLabel = "t [s]", yLabel;
  std::vector<Series> series;
  std::vector<Limit> limits;
  std::optional<std::pair<double, double>> xRange, yRange;
  int nextColor = 0;

  void ranges(Range& xr, Range& yr) const {
    if (xRange) {
      xr.add(xRange->first);
      xr.add(xRange->second);
    } else {
      for (const auto& s : series)
        for (double v : s.x) xr.add(v);
    }
    if (yRange) {
      yr.add(yRange->first);
      yr.add(yRange->second);
    } else {
      for (const auto& s : series)
        for (std::size_t i = 0; i < s.y.size(); ++i)
          if (std::isfinite(s.x[i])) yr.add(s.y[i]);
      for (const auto& l : limits) yr.add(l.y);
      if (yr.valid()) {  // a little air above and below
        const double pad = 0.06 * std::max(yr.hi - yr.lo, 1e-9);
        yr.lo -= pad;
        yr.hi += pad;
      }
    }
    for (Range* r : {&xr, &yr}) {
      if (!r->valid()) {
        r->lo = 0.0;
        r->hi = 1.0;
      } else if (r->hi - r->lo < 1e-12) {
        r->lo -= 0.5;
        r->hi += 0.5;
      }
    }
  }
};

PlotPanel::PlotPanel(int width, int height, std::string title) : impl_(std::make_unique<Impl>()) {
  if (width < 120 || height < 80 || width > 20000 || height > 20000)
    throw std::invalid_argument("PlotPanel: size must be between 120x80 and 20000x20000, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  impl_->width = width;
  impl_->height = height;
  impl_->title = std::move(title);
}
PlotPanel::~PlotPanel() = default;
PlotPanel::PlotPanel(PlotPanel&&) noexcept = default;
PlotPanel& PlotPanel::operator=(PlotPanel&&) noexcept = default;

void PlotPanel::setTitle(std::string title) { impl_->title = std::move(title); }
void PlotPanel::setLabels(std::string xLabel, std::string yLabel) {
  impl_->xLabel = std::move(xLabel);
  impl_->yLabel = std::move(yLabel);
}

void PlotPanel::addSeries(const std::string& label, std::vector<double> x, std::vector<double> y,
                          std::optional<Color> color, double lineWidth) {
  if (x.size() != y.size())
    throw std::invalid_argument("PlotPanel::addSeries('" + label + "'): " + std::to_string(x.size()) + " x values but " +
                                std::to_string(y.size()) + " y values");
  impl_->series.push_back({label, std::move(x), std::move(y), color ? *color : seriesColor(impl_->nextColor++), lineWidth});
}

void PlotPanel::addLimit(double y, const std::string& label, std::optional<Color> color) {
  impl_->limits.push_back({y, label, color ? *color : colors::kRed});
}

void PlotPanel::setYRange(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("PlotPanel::setYRange: need lo < hi");
  impl_->yRange = {lo, hi};
}
void PlotPanel::setXRange(double lo, double hi) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) throw std::invalid_argument("PlotPanel::setXRange: need lo < hi");
  impl_->xRange = {lo, hi};
}

int PlotPanel::width() const { return impl_->width; }
int PlotPanel::height() const { return impl_->height; }

void PlotPanel::draw(render_detail::Context& context) const {
  cairo_t* cr = context.cr;
  const Impl& p = *impl_;
  Range xr, yr;
  p.ranges(xr, yr);
  const double ystep = render_detail::niceStep(yr.hi - yr.lo, 5);
  const double xstep = render_detail::niceStep(xr.hi - xr.lo, 8);

  // Plot rectangle: room for tick labels left, the title on top, tick and axis labels below.
  double tickW = 0.0;
  for (double v = std::ceil(yr.lo / ystep - 1e-9) * ystep; v <= yr.hi + 1e-9 * ystep; v += ystep)
    tickW = std::max(tickW, labelWidth(render_detail::tickLabel(v, ystep), kTickSize));
  const double left = 12.0 + (p.yLabel.empty() ? 0.0 : kLabelSize + 6.0) + tickW + 6.0;
  const double top = p.title.empty() ? 10.0 : 26.0;
  const double right = p.width - 20.0;
  const double bottom = p.height - (p.xLabel.empty() ? 22.0 : 36.0);
  const double pw = right - left, ph = bottom - top;
  auto px = [&](double x) { return left + (x - xr.lo) / (xr.hi - xr.lo) * pw; };
  auto py = [&](double y) { return bottom - (y - yr.lo) / (yr.hi - yr.lo) * ph; };

  cairo_save(cr);
  if (!p.title.empty())
    drawLabel(cr, left, 13.0, p.title, kTitleSize, colors::kBlack, HAlign::Left, VAlign::Middle, true);

  // Grid and ticks.
  cairo_set_line_width(cr, 1.0);
  for (double v = std::ceil(yr.lo / ystep - 1e-9) * ystep; v <= yr.hi + 1e-9 * ystep; v += ystep) {
    const double y = std::round(py(v)) + 0.5;
    setColor(cr, Color::rgb(230, 230, 230));
    cairo_move_to(cr, left, y);
    cairo_line_to(cr, right, y);
    cairo_stroke(cr);
    drawLabel(cr, left - 6.0, y, render_detail::tickLabel(v, ystep), kTickSize, colors::kBlack, HAlign::Right,
              VAlign::Middle);
  }
  for (double v = std::ceil(xr.lo / xstep - 1e-9) * xstep; v <= xr.hi + 1e-9 * xstep; v += xstep) {
    const double x = std::round(px(v)) + 0.5;
    setColor(cr, Color::rgb(230, 230, 230));
    cairo_move_to(cr, x, top);
    cairo_line_to(cr, x, bottom);
    cairo_stroke(cr);
    drawLabel(cr, x, bottom + 5.0, render_detail::tickLabel(v, xstep), kTickSize, colors::kBlack, HAlign::Center,
              VAlign::Top);
  }
  setColor(cr, colors::kGrey);
  cairo_rectangle(cr, left + 0.5, top + 0.5, pw, ph);
  cairo_stroke(cr);
  if (!p.xLabel.empty())
    drawLabel(cr, left + pw / 2.0, bottom + 8.0 + kTickSize + 2.0, p.xLabel, kLabelSize, colors::kBlack, HAlign::Center,
              VAlign::Top);
  if (!p.yLabel.empty()) {
    cairo_save(cr);
    cairo_translate(cr, 12.0, top + ph / 2.0);
    cairo_rotate(cr, -M_PI / 2.0);
    drawLabel(cr, 0.0, 0.0, p.yLabel, kLabelSize, colors::kBlack, HAlign::Center, VAlign::Top);
    cairo_restore(cr);
  }

  // Data, clipped to the plot rectangle.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, pw, ph);
  cairo_clip(cr);
  for (const auto& l : p.limits) {
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 1.2);
    setColor(cr, l.color);
    cairo_move_to(cr, left, py(l.y));
    cairo_line_to(cr, right, py(l.y));
    cairo_stroke(cr);
  }
  cairo_set_dash(cr, nullptr, 0, 0.0);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const auto& s : p.series) {
    bool pen = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
        pen = false;
        continue;
      }
      if (pen) cairo_line_to(cr, px(s.x[i]), py(s.y[i]));
      else cairo_move_to(cr, px(s.x[i]), py(s.y[i]));
      pen = true;
    }
    setColor(cr, s.color);
    cairo_set_line_width(cr, s.width);
    cairo_stroke(cr);
  }
  cairo_restore(cr);

  // Legend in the top-right corner of the plot, on a translucent white box.
  struct Entry {
    std::string label;
    Color color;
    bool dashed;
  };
  std::vector<Entry> entries;
  for (const auto& s : p.series)
    if (!s.label.empty()) entries.push_back({s.label, s.color, false});
  for (const auto& l : p.limits)
    if (!l.label.empty()) entries.push_back({l.label, l.color, true});
  if (!entries.empty()) {
    double w = 0.0;
    for (const auto& e : entries) w = std::max(w, labelWidth(e.label, kLabelSize));
    const double boxW = w + 34.0, boxH = 16.0 * entries.size() + 6.0;
    const double bx = right - boxW - 6.0, by = top + 6.0;
    cairo_rectangle(cr, bx, by, boxW, boxH);
    setColor(cr, colors::kWhite.withAlpha(0.85));
    cairo_fill_preserve(cr);
    setColor(cr, Color::rgb(200, 200, 200));
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    double y = by + 11.0;
    for (const auto& e : entries) {
      const double dash[] = {4.0, 3.0};
      cairo_set_dash(cr, e.dashed ? dash : nullptr, e.dashed ? 2 : 0, 0.0);
      setColor(cr, e.color);
      cairo_set_line_width(cr, 2.0);
      cairo_move_to(cr, bx + 6.0, y);
      cairo_line_to(cr, bx + 24.0, y);
      cairo_stroke(cr);
      drawLabel(cr, bx + 28.0, y, e.label, kLabelSize, colors::kBlack, HAlign::Left, VAlign::Middle);
      y += 16.0;
    }
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_restore(cr);
}

}  // namespace kinonav
