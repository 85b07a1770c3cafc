// kinonav map-info and make-map, run as programs: JSON agrees with the library, bad input exits 2
// with a message naming the file or option.

#include "kinonav/map/MapIO.h"
#include "kinonav/map/PolygonWorldGenerator.h"

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace kinonav {
namespace {

std::string fileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(MapInfoCommand, DefaultMapJson) {
  const test::ProgramResult r = test::runKinonav("map-info --json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const OccupancyGrid g = loadMap(test::sourcePath("maps/polygon_world_30m.yaml"));
  EXPECT_EQ(j["width"].get<int>(), 600);
  EXPECT_EQ(j["height"].get<int>(), 600);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.05);
  EXPECT_EQ(j["origin"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["free"].get<std::size_t>(), g.count(CellState::Free));
  EXPECT_EQ(j["occupied"].get<std::size_t>(), g.count(CellState::Occupied));
  EXPECT_EQ(j["unknown"].get<std::size_t>(), 0u);
  EXPECT_EQ(j["free_components"].get<int>(), 1);
}

TEST(MapInfoCommand, SharedRosAndMovingAiMaps) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string root = test::sharedMapsDir();
  const test::ProgramResult w = test::runKinonav("map-info --map " + root + "/ros/warehouse.yaml --json");
  ASSERT_EQ(w.exitCode, 0) << w.err;
  const auto j = nlohmann::json::parse(w.out);
  EXPECT_EQ(j["width"].get<int>(), 1006);
  EXPECT_EQ(j["height"].get<int>(), 1674);
  EXPECT_DOUBLE_EQ(j["resolution"].get<double>(), 0.03);
  EXPECT_DOUBLE_EQ(j["origin"][0].get<double>(), -15.1);
  EXPECT_DOUBLE_EQ(j["origin"][1].get<double>(), -25.0);
  EXPECT_DOUBLE_EQ(j["origin"][2].get<double>(), 0.0);
  EXPECT_EQ(j["free"].get<std::size_t>(), 1422292u);
  EXPECT_EQ(j["occupied"].get<std::size_t>(), 30951u);
  EXPECT_EQ(j["unknown"].get<std::size_t>(), 230801u);

  const test::ProgramResult m = test::runKinonav("map-info --map " + root + "/movingai/random-32-32-10.map --resolution 0.5 --json");
  ASSERT_EQ(m.exitCode, 0) << m.err;
  const auto k = nlohmann::json::parse(m.out);
  EXPECT_EQ(k["width"].get<int>(), 32);
  EXPECT_DOUBLE_EQ(k["resolution"].get<double>(), 0.5);
  EXPECT_EQ(k["free"].get<std::size_t>(), 922u);
  EXPECT_EQ(k["occupied"].get<std::size_t>(), 102u);

  const test::ProgramResult text = test::runKinonav("map-info --map " + root + "/ros/tb3_sandbox.yaml");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("384 x 384 cells of 0.05 m"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("origin (-10, -10, 0)"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("unknown 138683"), std::string::npos) << text.out;
}

TEST(MapInfoCommand, BadInputExitsTwoNamingTheCulprit) {
  test::TempDir dir("mapinfo");
  const test::ProgramResult missing = test::runKinonav("map-info --map " + dir.file("nope.yaml"));
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find(dir.file("nope.yaml")), std::string::npos) << missing.err;

  dir.write("m.pgm", "P5\n2 1\n255\n\x00\xfe");
  const std::string bad = dir.write("bad.yaml", "image: m.pgm\nresolution: -1\norigin: [0, 0, 0]\nnegate: 0\n"
                                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const test::ProgramResult badRes = test::runKinonav("map-info --map " + bad);
  EXPECT_EQ(badRes.exitCode, 2);
  EXPECT_NE(badRes.err.find("bad.yaml"), std::string::npos) << badRes.err;
  EXPECT_NE(badRes.err.find("field 'resolution'"), std::string::npos) << badRes.err;
  EXPECT_TRUE(badRes.out.empty()) << badRes.out;

  const test::ProgramResult unknownOption = test::runKinonav("map-info --colour red");
  EXPECT_EQ(unknownOption.exitCode, 2);
  EXPECT_NE(unknownOption.err.find("--colour"), std::string::npos) << unknownOption.err;

  const test::ProgramResult resolutionForRos = test::runKinonav("map-info --resolution 0.1");
  EXPECT_EQ(resolutionForRos.exitCode, 2);
  EXPECT_NE(resolutionForRos.err.find("--resolution"), std::string::npos) << resolutionForRos.err;

  const test::ProgramResult help = test::runKinonav("map-info --help");
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--map FILE"), std::string::npos);
}

TEST(MakeMapCommand, WritesTheGeneratorsMapReproducibly) {
  test::TempDir dir("makemap");
  const std::string a = dir.file("a.yaml"), b = dir.file("b.yaml");
  const std::string opts = " --seed 5 --size 12 --obstacles 9 --min-gap 1.0 --max-radius 1.5";
  const test::ProgramResult ra = test::runKinonav("make-map --out " + a + opts + " --json");
  ASSERT_EQ(ra.exitCode, 0) << ra.err;
  const test::ProgramResult rb = test::runKinonav("make-map --out " + b + opts + " --png " + dir.file("b.png"));
  ASSERT_EQ(rb.exitCode, 0) << rb.err;
  EXPECT_NE(rb.out.find("one connected free region"), std::string::npos) << rb.out;
  const std::string pa = fileBytes(dir.file("a.pgm")), pb = fileBytes(dir.file("b.pgm"));
  ASSERT_GT(pa.size(), 240u * 240u);
  ASSERT_GT(pb.size(), 240u * 240u);
  EXPECT_TRUE(pa.substr(pa.size() - 240 * 240) == pb.substr(pb.size() - 240 * 240)) << "same seed, same pixels";
  EXPECT_EQ(fileBytes(dir.file("b.png")).substr(0, 4), "\x89PNG");

  PolygonWorldParams p;
  p.seed = 5;
  p.width = p.height = 12.0;
  p.obstacle_count = 9;
  p.min_gap = 1.0;
  p.max_obstacle_radius = 1.5;
  const PolygonWorld w = PolygonWorldGenerator(p).generate();
  const OccupancyGrid loaded = loadMap(a);
  EXPECT_EQ(loaded.cells(), w.grid.cells());
  const auto j = nlohmann::json::parse(ra.out);
  EXPECT_EQ(j["obstacles_placed"].get<int>(), w.placed);
  EXPECT_EQ(j["free_components"].get<int>(), 1);
  EXPECT_NE(fileBytes(a).find("# regenerate: kinonav make-map --out " + a + opts), std::string::npos) << fileBytes(a);

  const test::ProgramResult badGap = test::runKinonav("make-map --out " + dir.file("c.yaml") + " --min-gap 0.01");
  EXPECT_EQ(badGap.exitCode, 2);
  EXPECT_NE(badGap.err.find("min_gap"), std::string::npos) << badGap.err;
  const test::ProgramResult badDir = test::runKinonav("make-map --out " + dir.file("no/such/dir/c.yaml"));
  EXPECT_EQ(badDir.exitCode, 2);
  EXPECT_NE(badDir.err.find("no/such/dir/c.yaml"), std::string::npos) << badDir.err;
  const test::ProgramResult noOut = test::runKinonav("make-map --seed 1");
  EXPECT_EQ(noOut.exitCode, 2);
  EXPECT_NE(noOut.err.find("--out"), std::string::npos) << noOut.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("c.yaml")));
}

}  // namespace
}  // namespace kinonav
