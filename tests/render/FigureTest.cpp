// Plot panels and figures: sizes add up, series and limits land where their values say.

#include "kinonav/render/Figure.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/render/PlotPanel.h"

#include "TestSupport.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>

namespace kinonav {
namespace {

int countPixels(const std::string& png, const Color& c, int tolerance = 4) {
  std::shared_ptr<cairo_surface_t> s(cairo_image_surface_create_from_png(png.c_str()), cairo_surface_destroy);
  EXPECT_EQ(cairo_surface_status(s.get()), CAIRO_STATUS_SUCCESS);
  const int w = cairo_image_surface_get_width(s.get()), h = cairo_image_surface_get_height(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const unsigned char* data = cairo_image_surface_get_data(s.get());
  const int r = static_cast<int>(std::lround(c.r * 255)), g = static_cast<int>(std::lround(c.g * 255)),
            b = static_cast<int>(std::lround(c.b * 255));
  int n = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint32_t v = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
      if (std::abs(int((v >> 16) & 0xff) - r) <= tolerance && std::abs(int((v >> 8) & 0xff) - g) <= tolerance &&
          std::abs(int(v & 0xff) - b) <= tolerance)
        ++n;
    }
  return n;
}

TEST(PlotPanelTest, SeriesAndLimitsAreDrawn) {
  test::TempDir dir("plot");
  PlotPanel panel(500, 220, "speed");
  panel.setLabels("t [s]", "v [m/s]");
  std::vector<double> t, v;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.05 * k);
    v.push_back(0.7 * std::sin(M_PI * k / 100.0));
  }
  panel.addSeries("vx", t, v, colors::kBlue, 2.0);
  panel.addLimit(0.75, "max_vel_x", colors::kRed);
  const std::string png = dir.file("panel.png");
  panel.save(png);
  ASSERT_TRUE(std::filesystem::exists(png));
  // The curve spans most of the width, the dashed limit about 60 % of it.
  EXPECT_GT(countPixels(png, colors::kBlue), 400);
  EXPECT_GT(countPixels(png, colors::kRed), 200);
  EXPECT_THROW(panel.addSeries("bad", {1, 2}, {1}), std::invalid_argument);
  EXPECT_THROW(PlotPanel(10, 10), std::invalid_argument);
}

TEST(FigureTest, RowsStackAndSizesAddUp) {
  test::TempDir dir("figure");
  OccupancyGrid grid(50, 30, 0.1);
  auto map = std::make_shared<MapCanvas>(grid, 40.0);
  map->drawOccupancy(grid);
  auto p1 = std::make_shared<PlotPanel>(300, 150, "a");
  p1->addSeries("x", {0, 1, 2}, {0, 1, 0});
  auto p2 = std::make_shared<PlotPanel>(250, 180, "b");
  p2->addSeries("y", {0, 1, 2}, {1, 0, 1});
  Figure fig("", 10);
  fig.addRow({map}).addRow({p1, p2});
  EXPECT_EQ(fig.rows(), 2u);
  EXPECT_EQ(fig.width(), std::max(map->width(), 300 + 10 + 250));
  EXPECT_EQ(fig.height(), map->height() + 10 + 180);
  const std::string png = dir.file("figure.png"), svg = dir.file("figure.svg");
  fig.save(png);
  fig.save(svg);
  if (const char* out = std::getenv("KINONAV_RENDER_TEST_OUT")) {  // keep it for looking at it
    std::filesystem::create_directories(out);
    fig.save(std::string(out) + "/figure.png");
  }
  EXPECT_GT(std::filesystem::file_size(png), 500u);
  EXPECT_GT(std::filesystem::file_size(svg), 500u);
  EXPECT_THROW(fig.addRow({nullptr}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
