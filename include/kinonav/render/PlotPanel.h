#pragma once
/// \file
/// A time-series panel: lines over time with horizontal limit lines (e.g. max_vel_x), axes with
/// tick labels, axis labels and a legend. Meant for speed / acceleration / yaw-rate profiles.

#include "kinonav/render/Color.h"
#include "kinonav/render/Drawable.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kinonav {

class PlotPanel : public Drawable {
public:
  /// A panel of \p width x \p height picture units (axes and labels included).
  PlotPanel(int width, int height, std::string title = "");
  ~PlotPanel() override;
  PlotPanel(PlotPanel&&) noexcept;
  PlotPanel& operator=(PlotPanel&&) noexcept;

  void setTitle(std::string title);
  void setLabels(std::string xLabel, std::string yLabel);
  /// A line through (x[i], y[i]); the colour defaults to the next palette colour (seriesColor()).
  /// Throws std::invalid_argument when x and y differ in length. Non-finite points break the line.
  void addSeries(const std::string& label, std::vector<double> x, std::vector<double> y,
                 std::optional<Color> color = std::nullopt, double lineWidth = 1.6);
  /// A dashed horizontal line at \p y (a limit such as max_vel_x), labelled in the legend.
  void addLimit(double y, const std::string& label, std::optional<Color> color = std::nullopt);
  /// Fixes the y range instead of fitting the data and limits.
  void setYRange(double lo, double hi);
  /// Fixes the x range instead of fitting the data.
  void setXRange(double lo, double hi);

  int width() const override;
  int height() const override;
  void draw(render_detail::Context& context) const override;

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinonav
