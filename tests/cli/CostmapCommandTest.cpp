// kinonav costmap, run as a program: query values agree with the library, pictures are written,
// bad input exits 2 naming the culprit.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/robot/RobotModel.h"

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace kinonav {
namespace {

std::string sandbox() { return test::sharedMapsDir() + "/ros/tb3_sandbox.yaml"; }
std::string robotFile() { return test::sourcePath("robots/jueying_mini.yaml"); }

TEST(CostmapCommandTest, QueryMatchesTheLibrary) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const test::ProgramResult r = test::runKinonav("costmap --map " + sandbox() + " --robot " + robotFile() +
                          " --query 0.5,-1.2 --inflation-radius 0.6 --cost-scaling 4 --json");
  ASSERT_EQ(r.exitCode, 0) << r.output();
  const auto j = nlohmann::json::parse(r.out);
  const OccupancyGrid grid = loadMap(sandbox());
  CostmapParams params;
  params.inflation_radius = 0.6;
  params.cost_scaling_factor = 4.0;
  const Costmap costmap(grid, RobotModel::fromYaml(robotFile()), params);
  EXPECT_EQ(j["width"].get<int>(), grid.width());
  EXPECT_EQ(j["height"].get<int>(), grid.height());
  EXPECT_DOUBLE_EQ(j["l2"].get<double>(), 0.6);
  EXPECT_NEAR(j["query"]["distance"].get<double>(), costmap.distance(0.5, -1.2), 1e-12);
  EXPECT_EQ(j["query"]["cost"].get<int>(), costmap.cost(0.5, -1.2));
  EXPECT_NEAR(j["query"]["soft_cost"].get<double>(), costmap.softCost(0.5, -1.2), 1e-12);
  const auto& cells = j["cells"];
  EXPECT_EQ(cells["free"].get<std::size_t>() + cells["inflated"].get<std::size_t>() +
                cells["inscribed"].get<std::size_t>() + cells["lethal"].get<std::size_t>() +
                cells["unknown"].get<std::size_t>(),
            static_cast<std::size_t>(grid.width()) * grid.height());
  EXPECT_GT(cells["lethal"].get<std::size_t>(), 0u);
}

TEST(CostmapCommandTest, BareRunUsesTheBundledMapAndRobot) {
  const test::ProgramResult r = test::runKinonav("costmap --json");
  ASSERT_EQ(r.exitCode, 0) << r.output();
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NE(j["map"].get<std::string>().find("maps/polygon_world_30m.yaml"), std::string::npos);
  EXPECT_NE(j["robot"].get<std::string>().find("robots/jueying_mini.yaml"), std::string::npos);
  EXPECT_DOUBLE_EQ(j["l2"].get<double>(), 0.8);
}

TEST(CostmapCommandTest, OutsideQueryIsLethalAndTextSummaryNamesIt) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const test::ProgramResult r = test::runKinonav("costmap --map " + sandbox() + " --robot " + robotFile() + " --query 50,50");
  ASSERT_EQ(r.exitCode, 0) << r.output();
  EXPECT_NE(r.out.find("outside the map"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cost 254"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("384 x 384 cells"), std::string::npos) << r.out;
}

TEST(CostmapCommandTest, WritesPngAndSvg) {
  KINONAV_REQUIRE_SHARED_MAPS();
  test::TempDir dir("cli-costmap");
  for (const std::string name : {"sub/costmap.png", "costmap.svg"}) {
    const std::string out = dir.file(name);
    const test::ProgramResult r = test::runKinonav("costmap --map " + sandbox() + " --robot " + robotFile() + " --query 0,0 --out " + out);
    ASSERT_EQ(r.exitCode, 0) << r.output();
    ASSERT_TRUE(std::filesystem::exists(out)) << out;
    EXPECT_GT(std::filesystem::file_size(out), 1000u);
  }
  // 384 cells -> 2 pixels per cell: the PNG is wider than the 768-pixel map.
  std::ifstream png(dir.file("sub/costmap.png"), std::ios::binary);
  unsigned char h[24] = {};
  png.read(reinterpret_cast<char*>(h), 24);
  const int w = (h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19];
  EXPECT_GT(w, 768);
}

TEST(CostmapCommandTest, BadInputExitsTwoNamingTheCulprit) {
  KINONAV_REQUIRE_SHARED_MAPS();
  test::TempDir dir("cli-costmap");
  const std::string base = "costmap --map " + sandbox() + " --robot " + robotFile();
  test::ProgramResult r = test::runKinonav(base + " --query 1,x");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--query"), std::string::npos) << r.err;
  r = test::runKinonav(base + " --query 1");
  EXPECT_EQ(r.exitCode, 2);
  r = test::runKinonav(base + " --inflation-radius -1");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("--inflation-radius"), std::string::npos) << r.err;
  r = test::runKinonav(base + " --out " + dir.file("x.bmp"));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("x.bmp"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.bmp")));
  r = test::runKinonav("costmap --map " + dir.file("missing.yaml") + " --robot " + robotFile());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.yaml"), std::string::npos) << r.err;
  r = test::runKinonav(base + " --bogus");
  EXPECT_EQ(r.exitCode, 2);
  r = test::runKinonav("costmap --help");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.out.find("--query"), std::string::npos);
}

}  // namespace
}  // namespace kinonav
