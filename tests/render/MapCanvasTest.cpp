// Renders a small synthetic map, costmap and trajectory and checks the files and their pixels:
// the pixel colours at known world points prove the axes are neither flipped nor shifted.

#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include "BoxRobot.h"
#include "TestSupport.h"
#include "SmallGrids.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace kinonav {
namespace {

struct Rgb {
  int r = 0, g = 0, b = 0;
};

// Reads a PNG with Cairo and exposes its pixels.
class PngImage {
public:
  explicit PngImage(const std::string& path)
      : surface_(cairo_image_surface_create_from_png(path.c_str()), cairo_surface_destroy) {}
  bool ok() const { return cairo_surface_status(surface_.get()) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }
  Rgb at(double px, double py) const {
    const int x = static_cast<int>(std::floor(px)), y = static_cast<int>(std::floor(py));
    EXPECT_TRUE(x >= 0 && y >= 0 && x < width() && y < height()) << "pixel " << x << "," << y << " outside";
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    const std::uint32_t v = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
    return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff), static_cast<int>(v & 0xff)};
  }

private:
  std::shared_ptr<cairo_surface_t> surface_;
};

::testing::AssertionResult near(const Rgb& got, const Color& want, int tolerance = 3) {
  const int r = static_cast<int>(std::lround(want.r * 255)), g = static_cast<int>(std::lround(want.g * 255)),
            b = static_cast<int>(std::lround(want.b * 255));
  if (std::abs(got.r - r) <= tolerance && std::abs(got.g - g) <= tolerance && std::abs(got.b - b) <= tolerance)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got rgb(" << got.r << "," << got.g << "," << got.b << "), want rgb(" << r
                                       << "," << g << "," << b << ")";
}

// PNG IHDR: width and height are big-endian at bytes 16..23.
void pngSize(const std::string& path, int& w, int& h) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), 24);
  ASSERT_TRUE(in) << path;
  ASSERT_EQ(header[1], 'P');
  ASSERT_EQ(header[2], 'N');
  ASSERT_EQ(header[3], 'G');
  w = (header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19];
  h = (header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23];
}

// Set KINONAV_RENDER_TEST_OUT=DIR to keep the pictures for looking at them.
void keep(const std::string& path) {
  if (const char* out = std::getenv("KINONAV_RENDER_TEST_OUT")) {
    std::filesystem::create_directories(out);
    std::filesystem::copy_file(path, std::filesystem::path(out) / std::filesystem::path(path).filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
}

std::string head(const std::string& path, std::size_t n) {
  std::ifstream in(path, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

// 6 m x 4 m at 0.1 m, origin (-1, -0.5). An obstacle block in the upper-left, an unknown block in
// the lower-right: a flipped axis would swap them.
OccupancyGrid makeGrid() {
  OccupancyGrid g(60, 40, 0.1, -1.0, -0.5);
  test::occupyCells(g, 5, 30, 12, 36);
  for (int cy = 3; cy < 8; ++cy)
    for (int cx = 48; cx < 55; ++cx) g.set(cx, cy, CellState::Unknown);
  return g;
}

Trajectory makeTrajectory() {
  Trajectory t;
  for (int k = 0; k <= 40; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.x = 0.5 + 0.08 * k;
    s.y = 1.5;
    s.vx = 0.8 * std::sin(M_PI * k / 40.0);
    t.append(s);
  }
  return t;
}

TEST(MapCanvasTest, OccupancyPixelsSitWhereTheWorldSaysWithYUp) {
  test::TempDir dir("render");
  const OccupancyGrid grid = makeGrid();
  MapCanvas canvas(grid, 40.0, {"occupancy", 44, true});  // 4 pixels per cell
  canvas.drawOccupancy(grid);
  canvas.drawMarker(0.5, 1.5, 0.0, MarkerKind::Start, "start");
  canvas.drawMarker(4.0, 1.0, M_PI / 2, MarkerKind::Goal, "goal");
  const std::string png = dir.file("occupancy.png");
  canvas.save(png);
  keep(png);

  int w = 0, h = 0;
  pngSize(png, w, h);
  EXPECT_EQ(w, canvas.width());
  EXPECT_EQ(h, canvas.height());
  EXPECT_EQ(canvas.width(), 44 + 240 + 44 / 3);  // margin + 6 m * 40 + right gap (no legend)

  PngImage img(png);
  ASSERT_TRUE(img.ok());
  auto pixelOfCell = [&](int cx, int cy) {
    const Eigen::Vector2d c = grid.cellCenter(cx, cy);
    return canvas.toPixel(c.x(), c.y());
  };
  // Obstacle block (upper left in the world) is black; its mirror images are white.
  Eigen::Vector2d p = pixelOfCell(8, 32);
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kBlack));
  p = pixelOfCell(8, 40 - 1 - 32);  // flipped in y
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kWhite));
  p = pixelOfCell(60 - 1 - 8, 32);  // flipped in x
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kWhite));
  // Unknown block lower right is grey.
  p = pixelOfCell(50, 5);
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kLightGrey));
  // Cell edges are exact: the first obstacle column starts at world x = -1 + 0.5.
  p = canvas.toPixel(-0.5, 2.8);
  EXPECT_TRUE(near(img.at(p.x() + 0.5, p.y()), colors::kBlack));
  EXPECT_TRUE(near(img.at(p.x() - 0.5, p.y()), colors::kWhite));
  // Markers: their centre pixels have the marker colours.
  p = canvas.toPixel(0.5, 1.5);
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kStart));
  p = canvas.toPixel(4.0, 1.0);
  EXPECT_TRUE(near(img.at(p.x(), p.y()), colors::kGoal));
  // The goal's heading arrow (yaw = +90 deg) points UP in the picture: pixels above are red, below white.
  EXPECT_TRUE(near(img.at(p.x(), p.y() - 14.0), colors::kGoal));
  EXPECT_TRUE(near(img.at(p.x(), p.y() + 14.0), colors::kWhite));
  // The start arrow (yaw = 0) points right.
  p = canvas.toPixel(0.5, 1.5);
  EXPECT_TRUE(near(img.at(p.x() + 14.0, p.y()), colors::kStart));
  EXPECT_TRUE(near(img.at(p.x() - 14.0, p.y()), colors::kWhite));
}

TEST(MapCanvasTest, CostmapTrajectoryAndFootprintsInPngSvgAndPdf) {
  test::TempDir dir("render");
  const OccupancyGrid grid = makeGrid();
  const RobotModel robot = test::boxRobot();
  CostmapParams params;
  params.inflation_radius = 0.9;
  params.unknown_is_obstacle = false;
  const Costmap costmap(grid, robot, params);
  const Trajectory traj = makeTrajectory();

  MapCanvas canvas(grid, 40.0);
  canvas.setTitle("costmap and trajectory");
  canvas.drawCostmap(costmap);
  canvas.drawTrajectory(traj, true, 1.0);
  canvas.drawFootprints(robot, traj, 10);
  canvas.drawCircle(3.0, 3.0, 0.25, {colors::kPurple, 2.0, {4.0, 2.0}});
  canvas.drawText(-0.8, -0.3, "label");
  canvas.drawTree(std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{{{0, 0}, {1, 1}}});
  canvas.drawMarker(0.5, 1.5, 0.0, MarkerKind::Start);

  const std::string png = dir.file("plan.png"), svg = dir.file("plan.svg"), pdf = dir.file("plan.pdf");
  canvas.save(png);
  canvas.save(svg);
  savePicture(canvas, pdf);
  keep(png);
  keep(svg);
  for (const auto& f : {png, svg, pdf}) {
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    EXPECT_GT(std::filesystem::file_size(f), 500u) << f;
  }
  EXPECT_NE(head(svg, 200).find("<svg"), std::string::npos);
  EXPECT_EQ(head(pdf, 5), "%PDF-");
  // No temporary files left beside the outputs.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 3);

  int w = 0, h = 0;
  pngSize(png, w, h);
  EXPECT_EQ(w, canvas.width());
  EXPECT_EQ(h, canvas.height());
  EXPECT_GT(canvas.width(), 44 + 240 + 40);  // the legend and colour bar panel

  PngImage img(png);
  ASSERT_TRUE(img.ok());
  auto at = [&](double x, double y) {
    const Eigen::Vector2d p = canvas.toPixel(x, y);
    return img.at(p.x(), p.y());
  };
  auto cellPixel = [&](int cx, int cy) {
    const Eigen::Vector2d c = grid.cellCenter(cx, cy);
    return at(c.x(), c.y());
  };
  EXPECT_TRUE(near(cellPixel(8, 32), costColor(costs::kLethal)));
  EXPECT_TRUE(near(cellPixel(50, 5), costColor(costs::kUnknown)));  // unknown is not an obstacle here
  // l1 = 0.2 m: a free cell 0.1 m from the block is inscribed; 0.5 m away it is inflated.
  ASSERT_EQ(costmap.cellCost(13, 32), costs::kInscribed);
  EXPECT_TRUE(near(cellPixel(13, 32), colors::kInscribed));
  const std::uint8_t inflated = costmap.cellCost(17, 32);
  ASSERT_GT(inflated, 0);
  ASSERT_LT(inflated, costs::kInscribed);
  EXPECT_TRUE(near(cellPixel(17, 32), costColor(inflated)));
  EXPECT_TRUE(near(cellPixel(40, 20), colors::kWhite));
  // The trajectory's middle (top speed 0.8 of 1.0) has the ramp colour for 0.8; its start the marker.
  EXPECT_TRUE(near(at(0.5 + 0.08 * 20 + 0.04, 1.5), rampColor(0.8), 12));
  EXPECT_TRUE(near(at(0.5, 1.5), colors::kStart));
}

TEST(MapCanvasTest, BadOutputsFailCleanly) {
  test::TempDir dir("render");
  const OccupancyGrid grid = makeGrid();
  MapCanvas canvas(grid, 10.0);
  canvas.drawOccupancy(grid);
  EXPECT_THROW(canvas.save(dir.file("map.bmp")), InputError);
  EXPECT_THROW(canvas.save(dir.file("noextension")), InputError);
  EXPECT_THROW(canvas.save(dir.file("missing/dir/map.png")), std::runtime_error);
  EXPECT_THROW(canvas.save(dir.file("missing/dir/map.svg")), std::runtime_error);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  EXPECT_EQ(pictureFormatFor("a/b.PNG"), PictureFormat::Png);
  EXPECT_EQ(pictureFormatFor("x.Svg"), PictureFormat::Svg);
  EXPECT_THROW(pictureFormatFor("dir.png/file"), InputError);
  EXPECT_THROW(MapCanvas(0, 0, 0, 1, 10), std::invalid_argument);
  EXPECT_THROW(MapCanvas(0, 0, 1, 1, -1), std::invalid_argument);
}

TEST(MapCanvasTest, FitScaleGivesWholePixelsPerCell) {
  OccupancyGrid g(384, 200, 0.05);
  const double ppm = MapCanvas::fitScale(g, 1000);
  EXPECT_DOUBLE_EQ(ppm * 0.05, 2.0);  // floor(1000 / 384) pixels per cell
  OccupancyGrid big(2000, 2000, 0.05);
  EXPECT_DOUBLE_EQ(MapCanvas::fitScale(big, 1000) * 0.05, 1.0);
}

}  // namespace
}  // namespace kinonav
