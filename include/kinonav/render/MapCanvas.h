#pragma once
/// \file
/// A picture of a piece of the world seen from above: occupancy grids, costmaps, paths, trees,
/// footprints and markers, with metre axes, a title, a legend and a speed colour bar.
///
/// World coordinates follow REP-103 (x right, y UP in the picture); the canvas maps them to
/// picture units with pixelsPerMeter(). Drawing calls are recorded and replayed when the
/// picture is saved, so one canvas can be written as PNG, SVG and PDF, or stacked in a Figure.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/render/Color.h"
#include "kinonav/render/Drawable.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace kinonav {

/// How a line is stroked. Widths are in picture units (pixels), not metres.
struct LineStyle {
  Color color = colors::kBlue;
  double width = 2.0;
  std::vector<double> dash;  ///< on/off lengths in picture units; empty = solid
};

struct MapCanvasOptions {
  std::string title;
  int margin = 44;         ///< room for the axes' tick labels [picture units]
  bool axes = true;        ///< metre ticks along the bottom and left edges
};

enum class MarkerKind { Start, Goal, Waypoint };

class MapCanvas : public Drawable {
public:
  /// A canvas covering the extent of \p grid (nothing drawn yet) at \p pixelsPerMeter.
  MapCanvas(const OccupancyGrid& grid, double pixelsPerMeter, MapCanvasOptions options = {});
  /// A canvas covering the world rectangle [minX, maxX] x [minY, maxY].
  MapCanvas(double minX, double minY, double maxX, double maxY, double pixelsPerMeter, MapCanvasOptions options = {});
  ~MapCanvas() override;
  MapCanvas(MapCanvas&&) noexcept;
  MapCanvas& operator=(MapCanvas&&) noexcept;

  /// Scale that makes the longer side of \p grid about \p maxSide picture units (at least 1 unit per cell
  /// when that is smaller than \p maxSide would allow).
  static double fitScale(const OccupancyGrid& grid, int maxSide = 1000);

  void setTitle(std::string title);
  double pixelsPerMeter() const;
  /// Picture position (x right, y DOWN, origin at the canvas' top-left) of world point (x, y).
  Eigen::Vector2d toPixel(double x, double y) const;

  /// Cells: free white, occupied black, unknown light grey.
  void drawOccupancy(const OccupancyGrid& grid);
  /// Nav2 values (see costColor()): lethal black, inscribed dark violet, inflation a yellow-to-red
  /// ramp, free white, unknown grey (also when the costmap makes unknown lethal). Adds legend
  /// entries unless \p legend is false.
  void drawCostmap(const Costmap& costmap, bool legend = true);
  /// An open polyline through world points; a non-empty \p legendLabel adds a legend entry.
  void drawPolyline(const std::vector<Eigen::Vector2d>& points, const LineStyle& style,
                    const std::string& legendLabel = "");
  /// The trajectory's path. With \p colourBySpeed each segment takes rampColor(speed / maxSpeed)
  /// and a colour bar "speed [m/s]" is shown (\p maxSpeed <= 0: the trajectory's top speed);
  /// otherwise it is stroked with \p style.
  void drawTrajectory(const Trajectory& trajectory, bool colourBySpeed = true, double maxSpeed = 0.0,
                      const LineStyle& style = {});
  /// The robot's footprint outline at every \p every-th sample and at the last one.
  void drawFootprints(const RobotModel& robot, const Trajectory& trajectory, int every,
                      const LineStyle& style = {colors::kBlue.withAlpha(0.55), 1.0, {}});
  /// One footprint outline at pose (x, y, yaw), optionally filled.
  void drawFootprint(const RobotModel& robot, double x, double y, double yaw, const LineStyle& style,
                     std::optional<Color> fill = std::nullopt);
  /// Search-tree edges (straight segments), thin and faint.
  void drawTree(const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& edges,
                const Color& color = colors::kGrey.withAlpha(0.35));
  /// Search-tree edges given as curves (e.g. propagated motions).
  void drawTree(const std::vector<std::vector<Eigen::Vector2d>>& curves,
                const Color& color = colors::kGrey.withAlpha(0.35));
  /// A start (green) / goal (red) / waypoint (orange) disc with a heading arrow (no arrow when
  /// \p yaw is NaN) and an optional label beside it. The disc's centre pixel has the marker colour.
  void drawMarker(double x, double y, double yaw, MarkerKind kind, const std::string& label = "");
  /// Circle of \p radius metres around (x, y), optionally filled.
  void drawCircle(double x, double y, double radius, const LineStyle& style, std::optional<Color> fill = std::nullopt);
  /// Text whose left end of the baseline is at world point (x, y); \p size in picture units.
  void drawText(double x, double y, const std::string& text, double size = 12.0, const Color& color = colors::kBlack);
  /// A legend entry (a colour swatch and a label) in the panel right of the map.
  void addLegend(const std::string& label, const Color& color);

  int width() const override;
  int height() const override;
  void draw(render_detail::Context& context) const override;

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinonav
