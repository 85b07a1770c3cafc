#include "kinonav/navigation/RunPictures.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace kinonav;

TEST(RunPictures, Base64MatchesRfc4648Vectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(RunPictures, WritesRunFramesAndAnimation) {
  OccupancyGrid known(120, 80, 0.05);
  SimWorld world(known);
  world.addObstacle(Shape::box({3.0, 2.0}, 0.5, 0.5));
  world.addMovingObstacle(MovingObstacle::bouncing("m", Shape::disc({0, 0}, 0.2), {{1, 3}, {5, 3}}, 0.5));
  RobotModel robot;
  robot.name = "r";
  robot.max_vel_x = 0.5;
  robot.footprint = {{0.2, 0.1}, {-0.2, 0.1}, {-0.2, -0.1}, {0.2, -0.1}};
  SimulationReport report;
  for (int k = 0; k <= 20; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.x = 0.5 + 0.2 * k;
    s.y = 1.0;
    s.vx = 0.5;
    report.executed.append(s);
    if (k % 5 == 0) {
      SimulationFrame f;
      f.t = s.t;
      f.robot = s;
      f.moving.push_back(world.movingObstacles()[0].shapeAt(s.t));
      f.band.append(s);
      TrajectorySample e = s;
      e.x += 1.0;
      f.band.append(e);
      f.plan = 1;
      report.frames.push_back(f);
    }
  }
  std::vector<Trajectory> plans{report.executed};
  RunPictureInput in;
  in.world = &world;
  in.robot = &robot;
  in.report = &report;
  in.plans = &plans;
  in.goals = {{4.5, 1.0, 0.0, 0.0}};
  in.start = {0.5, 1.0, 0.0};
  in.title = "test <run> & co";
  test::TempDir dir("pictures");
  EXPECT_EQ(writeRunPictures(in, dir.path()), 5u);
  for (const char* f : {"run.png", "run.svg", "run.gif", "run_animation.svg", "frames/frame_0000.png",
                        "frames/frame_0004.png"})
    EXPECT_GT(std::filesystem::file_size(dir.file(f)), 100u) << f;
  EXPECT_FALSE(std::filesystem::exists(dir.file("frames/frame_0005.png")));
  std::ifstream in2(dir.file("run_animation.svg"));
  std::stringstream ss;
  ss << in2.rdbuf();
  const std::string svg = ss.str();
  EXPECT_NE(svg.find("&lt;run&gt; &amp; co"), std::string::npos);
  std::size_t groups = 0;
  for (std::size_t p = svg.find("<g visibility"); p != std::string::npos; p = svg.find("<g visibility", p + 1)) ++groups;
  EXPECT_EQ(groups, 5u);
  EXPECT_NE(svg.find("data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // PNG signature
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(RunPictures, RenderedPixelsMatchTheCanvas) {
  OccupancyGrid grid(40, 20, 0.1);
  for (int y = 0; y < 20; ++y) grid.set(5, y, CellState::Occupied);
  MapCanvas canvas(grid, 10.0);
  canvas.drawOccupancy(grid);
  const RgbImage image = renderRgb(canvas);
  EXPECT_EQ(image.width, canvas.width());
  EXPECT_EQ(image.height, canvas.height());
  ASSERT_EQ(image.rgb.size(), static_cast<std::size_t>(image.width) * image.height * 3);
  auto pixel = [&](const Eigen::Vector2d& p, int c) {
    return image.rgb[(static_cast<std::size_t>(p.y()) * image.width + static_cast<std::size_t>(p.x())) * 3 + c];
  };
  const Eigen::Vector2d wall = canvas.toPixel(0.55, 1.0), free = canvas.toPixel(2.55, 1.0);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(pixel(wall, c), 0);
    EXPECT_EQ(pixel(free, c), 255);
  }
}
