// Loading and saving maps: every real map, the map_server semantics (modes, negate, alpha,
// thresholds), PGM and PNG variants, MovingAI, and the save -> load round trip.

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include "MapTestFiles.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

using namespace kinonav;
using kinonav::test::TempDir;
namespace fs = std::filesystem;

namespace {

struct ExpectedMap {
  int width, height;
  double resolution;
  std::size_t free, occupied, unknown;
};

// Counts computed with an independent Python reading of the same files and map_server's rules
// (p = 1 - v/255 or v/255 when negated; p > occupied -> occupied, p < free -> free).
const std::map<std::string, ExpectedMap>& expectedSharedMaps() {
  static const std::map<std::string, ExpectedMap> table = {
      {"ros/100by100_10.yaml", {2000, 2000, 0.05, 3586940, 413060, 0}},
      {"ros/depot.yaml", {604, 307, 0.05, 179481, 5947, 0}},  // free_thresh 0.25: 205 reads as free
      {"ros/lse_arena.yaml", {80, 60, 0.05, 4455, 345, 0}},
      {"ros/map_circular.yaml", {384, 384, 0.05, 7930, 920, 138606}},
      {"ros/smoothers_world.yaml", {300, 300, 0.05, 79424, 10576, 0}},
      {"ros/tb3_sandbox.yaml", {384, 384, 0.05, 7903, 870, 138683}},
      {"ros/warehouse.yaml", {1006, 1674, 0.03, 1422292, 30951, 230801}},
      {"ros/willow-full-0.05.yaml", {1165, 945, 0.05, 549308, 13459, 538158}},
      {"movingai/Berlin_1_256.map", {256, 256, 1.0, 47540, 17996, 0}},
      {"movingai/brc202d.map", {530, 481, 1.0, 43151, 211779, 0}},
      {"movingai/den312d.map", {65, 81, 1.0, 2445, 2820, 0}},
      {"movingai/den520d.map", {256, 257, 1.0, 28178, 37614, 0}},
      {"movingai/ht_chantry.map", {162, 141, 1.0, 7461, 15381, 0}},
      {"movingai/lak303d.map", {194, 194, 1.0, 14784, 22852, 0}},
      {"movingai/maze-128-128-2.map", {128, 128, 1.0, 10858, 5526, 0}},
      {"movingai/random-32-32-10.map", {32, 32, 1.0, 922, 102, 0}},
      {"movingai/random-64-64-10.map", {64, 64, 1.0, 3687, 409, 0}},
      {"movingai/room-64-64-8.map", {64, 64, 1.0, 3232, 864, 0}},
      {"movingai/warehouse-20-40-10-2-2.map", {340, 164, 1.0, 38756, 17004, 0}},
  };
  return table;
}

std::string inputErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("NOT AN InputError: ") + e.what();
  }
  return "";
}

// A grid with all three states, as a reference for orientation checks: cell (cx, cy) state from
// a hash, so any flip or transpose shows.
CellState patternState(int cx, int cy) { return static_cast<CellState>((cx * 7 + cy * 13 + cx * cy) % 3); }

int trinaryGray(CellState s) { return s == CellState::Occupied ? 0 : s == CellState::Free ? 254 : 205; }

}  // namespace

TEST(SharedMaps, EveryMapLoadsWithExpectedSizeAndCounts) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string root = kinonav::test::sharedMapsDir();
  int loaded = 0;
  for (const char* sub : {"ros", "movingai"}) {
    for (const auto& entry : fs::directory_iterator(root + "/" + sub)) {
      const std::string ext = entry.path().extension().string();
      if (ext != ".yaml" && ext != ".map") continue;
      const std::string rel = std::string(sub) + "/" + entry.path().filename().string();
      SCOPED_TRACE(rel);
      OccupancyGrid g;
      ASSERT_NO_THROW(g = loadMap(entry.path().string())) << rel;
      ++loaded;
      const std::size_t total = static_cast<std::size_t>(g.width()) * g.height();
      EXPECT_EQ(g.count(CellState::Free) + g.count(CellState::Occupied) + g.count(CellState::Unknown), total);
      // Plausible for any navigation map: some free space and some obstacles.
      EXPECT_GT(g.count(CellState::Free), total / 50);
      EXPECT_GT(g.count(CellState::Occupied), 0u);
      const auto it = expectedSharedMaps().find(rel);
      if (it == expectedSharedMaps().end()) {
        ADD_FAILURE() << rel << " is not in the expected table: add its numbers";
        continue;
      }
      const ExpectedMap& e = it->second;
      EXPECT_EQ(g.width(), e.width);
      EXPECT_EQ(g.height(), e.height);
      EXPECT_DOUBLE_EQ(g.resolution(), e.resolution);
      EXPECT_EQ(g.count(CellState::Free), e.free);
      EXPECT_EQ(g.count(CellState::Occupied), e.occupied);
      EXPECT_EQ(g.count(CellState::Unknown), e.unknown);
      EXPECT_EQ(g.source, entry.path().string());
    }
  }
  EXPECT_EQ(loaded, static_cast<int>(expectedSharedMaps().size()));
}

TEST(SharedMaps, OriginsAndRowOrder) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string root = kinonav::test::sharedMapsDir();
  const OccupancyGrid w = loadMap(root + "/ros/warehouse.yaml");
  EXPECT_DOUBLE_EQ(w.originX(), -15.1);
  EXPECT_DOUBLE_EQ(w.originY(), -25.0);
  const OccupancyGrid tb3 = loadMap(root + "/ros/tb3_sandbox.yaml");
  EXPECT_DOUBLE_EQ(tb3.originX(), -10.0);

  // MovingAI: the first text row is the top row (cy = height - 1), read independently here.
  const std::string path = root + "/movingai/random-32-32-10.map";
  const OccupancyGrid g = loadMap(path, 0.5);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(g.originX(), 0.0);
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i < 4; ++i) std::getline(in, line);
  for (int row = 0; row < 32; ++row) {
    ASSERT_TRUE(std::getline(in, line));
    for (int col = 0; col < 32; ++col)
      ASSERT_EQ(g.at(col, 31 - row), line[col] == '.' ? CellState::Free : CellState::Occupied) << row << "," << col;
  }

  // ROS: the PGM's first raster row is the top of the map.
  std::ifstream pgm(root + "/ros/lse_arena.pgm", std::ios::binary);
  std::stringstream buf;
  buf << pgm.rdbuf();
  const std::string bytes = buf.str();
  const std::string raster = bytes.substr(bytes.size() - 80 * 60);
  const OccupancyGrid lse = loadMap(root + "/ros/lse_arena.yaml");
  for (int row = 0; row < 60; ++row)
    for (int col = 0; col < 80; ++col) {
      const int v = static_cast<unsigned char>(raster[static_cast<std::size_t>(row) * 80 + col]);
      const double p = 1.0 - v / 255.0;
      const CellState expect = p > 0.65 ? CellState::Occupied : p < 0.196 ? CellState::Free : CellState::Unknown;
      ASSERT_EQ(lse.at(col, 59 - row), expect) << row << "," << col;
    }
}

TEST(RosMap, PgmP5AndP2WithCommentsEverywhereReadTheSame) {
  TempDir dir("pgm");
  const int W = 7, H = 5;
  std::vector<int> gray;
  for (int row = 0; row < H; ++row)
    for (int col = 0; col < W; ++col) gray.push_back(trinaryGray(patternState(col, H - 1 - row)));
  // P5 with a comment before every header token, including right after the magic.
  std::string p5 = "P5#magic comment\n# line comment\n" + std::to_string(W) + "#after width\n # indented\n" +
                   std::to_string(H) + "\n#before maxval\n255\n";
  for (const int v : gray) p5 += static_cast<char>(v);
  dir.write("a.pgm", p5);
  dir.write("b.pgm", kinonav::test::encodePgmP2(W, H, gray));
  // P2 with comments between raster values as netpbm allows.
  std::string p2 = "P2 " + std::to_string(W) + " " + std::to_string(H) + " 255\n";
  for (std::size_t i = 0; i < gray.size(); ++i) p2 += std::to_string(gray[i]) + (i % 5 == 4 ? " # five\n" : "\t");
  dir.write("c.pgm", p2);
  for (const char* name : {"a", "b", "c"}) {
    SCOPED_TRACE(name);
    const std::string yaml = dir.write(std::string(name) + ".yaml", kinonav::test::rosYaml(std::string(name) + ".pgm"));
    const OccupancyGrid g = loadMap(yaml);
    ASSERT_EQ(g.width(), W);
    ASSERT_EQ(g.height(), H);
    EXPECT_DOUBLE_EQ(g.resolution(), 0.05);
    EXPECT_DOUBLE_EQ(g.originX(), 1.5);
    EXPECT_DOUBLE_EQ(g.originY(), -2.0);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) EXPECT_EQ(g.at(cx, cy), patternState(cx, cy)) << cx << "," << cy;
  }
}

TEST(RosMap, SmallMaxvalScalesShades) {
  TempDir dir("maxval");
  // maxval 15: 0 -> p 1 (occupied), 15 -> p 0 (free), 12 -> p 0.2 (unknown), 3 -> p 0.8 (occupied).
  dir.write("m.pgm", kinonav::test::encodePgmP5(4, 1, {0, 15, 12, 3}, 15));
  const OccupancyGrid g = loadMap(dir.write("m.yaml", kinonav::test::rosYaml("m.pgm")));
  EXPECT_EQ(g.at(0, 0), CellState::Occupied);
  EXPECT_EQ(g.at(1, 0), CellState::Free);
  EXPECT_EQ(g.at(2, 0), CellState::Unknown);
  EXPECT_EQ(g.at(3, 0), CellState::Occupied);
}

TEST(RosMap, TrinaryThresholdsAreStrictAsMapServer) {
  TempDir dir("thresh");
  // occupied 0.6, free 0.2 chosen so that pixel values give p exactly on the thresholds:
  // v = 102 -> p = 0.6 (not > 0.6: unknown), v = 101 -> p > 0.6 (occupied),
  // v = 204 -> p = 0.2 (not < 0.2: unknown), v = 205 -> p < 0.2 (free).
  dir.write("t.pgm", kinonav::test::encodePgmP5(4, 1, {102, 101, 204, 205}));
  const OccupancyGrid g = loadMap(dir.write("t.yaml", kinonav::test::rosYaml("t.pgm", 0.1, "", 0, 0.6, 0.2)));
  const double p102 = 1.0 - 102 / 255.0, p204 = 1.0 - 204 / 255.0;
  EXPECT_EQ(g.at(0, 0), p102 > 0.6 ? CellState::Occupied : CellState::Unknown);
  EXPECT_EQ(g.at(1, 0), CellState::Occupied);
  EXPECT_EQ(g.at(2, 0), p204 < 0.2 ? CellState::Free : CellState::Unknown);
  EXPECT_EQ(g.at(3, 0), CellState::Free);
}

TEST(RosMap, NegateSwapsBlackAndWhite) {
  TempDir dir("negate");
  dir.write("n.pgm", kinonav::test::encodePgmP5(3, 1, {0, 255, 128}));
  const OccupancyGrid plain = loadMap(dir.write("plain.yaml", kinonav::test::rosYaml("n.pgm", 0.05, "", 0)));
  const OccupancyGrid neg = loadMap(dir.write("neg.yaml", kinonav::test::rosYaml("n.pgm", 0.05, "", 1)));
  EXPECT_EQ(plain.at(0, 0), CellState::Occupied);
  EXPECT_EQ(plain.at(1, 0), CellState::Free);
  EXPECT_EQ(plain.at(2, 0), CellState::Unknown);
  EXPECT_EQ(neg.at(0, 0), CellState::Free);
  EXPECT_EQ(neg.at(1, 0), CellState::Occupied);
  EXPECT_EQ(neg.at(2, 0), CellState::Unknown);
  // 'true'/'false' are accepted as map_server accepts booleans.
  const OccupancyGrid negTrue = loadMap(
      dir.write("negt.yaml", "image: n.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: true\n"
                             "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_EQ(negTrue.at(0, 0), CellState::Free);
}

TEST(RosMap, ScaleAndRawModesMapToThreeStates) {
  TempDir dir("modes");
  // Gray values: 0 (p 1), 254 (p ~0), 150 (p 0.41, between thresholds), 100 (raw 100), 101, 50.
  const std::vector<int> gray = {0, 254, 150, 100, 101, 50};
  dir.write("g.pgm", kinonav::test::encodePgmP5(6, 1, gray));
  auto load = [&](const std::string& mode, int negate) {
    return loadMap(dir.write("g-" + mode + std::to_string(negate) + ".yaml",
                             kinonav::test::rosYaml("g.pgm", 0.05, "mode: " + mode + "\n", negate)));
  };
  const OccupancyGrid tri = load("trinary", 0), scale = load("scale", 0), raw = load("raw", 0), rawNeg = load("raw", 1);
  // trinary: 150 lies between the thresholds -> unknown; 100 -> p 0.608 unknown; 101 -> unknown; 50 -> p 0.80 occupied.
  const std::vector<CellState> triExpect = {CellState::Occupied, CellState::Free, CellState::Unknown,
                                            CellState::Unknown, CellState::Unknown, CellState::Occupied};
  // scale: the middle band gets a value rint(100 (p - free)/(occ - free)) < 100 -> free (Nav2 static layer).
  const std::vector<CellState> scaleExpect = {CellState::Occupied, CellState::Free, CellState::Free,
                                              CellState::Free, CellState::Free, CellState::Occupied};
  // raw: the pixel value is the occupancy: 0 free, 100 occupied, 50 free, > 100 unknown; negate ignored.
  const std::vector<CellState> rawExpect = {CellState::Free, CellState::Unknown, CellState::Unknown,
                                            CellState::Occupied, CellState::Unknown, CellState::Free};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(tri.at(i, 0), triExpect[i]) << "trinary " << gray[i];
    EXPECT_EQ(scale.at(i, 0), scaleExpect[i]) << "scale " << gray[i];
    EXPECT_EQ(raw.at(i, 0), rawExpect[i]) << "raw " << gray[i];
    EXPECT_EQ(rawNeg.at(i, 0), rawExpect[i]) << "raw negate " << gray[i];
  }
}

TEST(RosMap, PngGrayRgbAlphaPaletteAnd16Bit) {
  using kinonav::test::encodePng;
  TempDir dir("png");
  auto load = [&](const std::string& name, const std::string& png, const std::string& mode = "trinary") {
    dir.write(name + ".png", png);
    return loadMap(dir.write(name + "-" + mode + ".yaml",
                             kinonav::test::rosYaml(name + ".png", 0.05, "mode: " + mode + "\n")));
  };
  // 2x2 gray, row 0 top: [0 254; 205 255] -> top-left occupied.
  const OccupancyGrid g8 = load("g8", encodePng(2, 2, 0, 8, {0, 254, 205, 255}));
  EXPECT_EQ(g8.at(0, 1), CellState::Occupied);
  EXPECT_EQ(g8.at(1, 1), CellState::Free);
  EXPECT_EQ(g8.at(0, 0), CellState::Unknown);
  EXPECT_EQ(g8.at(1, 0), CellState::Free);
  // 16-bit gray keeps precision: 0.6 of full scale -> p 0.4 unknown; 0.3 -> p 0.7 occupied.
  const OccupancyGrid g16 = load("g16", encodePng(2, 1, 0, 16, {39321, 19661}));
  EXPECT_EQ(g16.at(0, 0), CellState::Unknown);
  EXPECT_EQ(g16.at(1, 0), CellState::Occupied);
  // RGB: channels averaged. (255,255,0) -> shade 2/3 -> p 0.333 unknown; (255,255,240) -> free; (255,0,0) -> p 0.667 occupied.
  const OccupancyGrid rgb = load("rgb", encodePng(3, 1, 2, 8, {255, 255, 0, 255, 255, 240, 255, 0, 0}));
  EXPECT_EQ(rgb.at(0, 0), CellState::Unknown);
  EXPECT_EQ(rgb.at(1, 0), CellState::Free);
  EXPECT_EQ(rgb.at(2, 0), CellState::Occupied);
  // Gray+alpha, trinary: alpha averaged in as a 4th channel after the gray counted 3 times.
  // (255, 0): shade (765 + 0)/4/255 = 0.75 -> p 0.25 unknown; (255, 255) free; (0, 255) -> p 0.75 occupied.
  const std::string ga = encodePng(3, 1, 4, 8, {255, 0, 255, 255, 0, 255});
  const OccupancyGrid gaTri = load("ga", ga);
  EXPECT_EQ(gaTri.at(0, 0), CellState::Unknown);
  EXPECT_EQ(gaTri.at(1, 0), CellState::Free);
  EXPECT_EQ(gaTri.at(2, 0), CellState::Occupied);
  // Scale: any pixel that is not fully opaque is unknown; alpha is not averaged in.
  const OccupancyGrid gaScale = load("ga", ga, "scale");
  EXPECT_EQ(gaScale.at(0, 0), CellState::Unknown);
  EXPECT_EQ(gaScale.at(1, 0), CellState::Free);
  EXPECT_EQ(gaScale.at(2, 0), CellState::Occupied);
  // RGBA, trinary: black and fully transparent -> shade 0 -> p 1 occupied; white half transparent:
  // (765 + 128)/4/255 = 0.875 -> p 0.125 free.
  const OccupancyGrid rgba = load("rgba", encodePng(2, 1, 6, 8, {0, 0, 0, 0, 255, 255, 255, 128}));
  EXPECT_EQ(rgba.at(0, 0), CellState::Occupied);
  EXPECT_EQ(rgba.at(1, 0), CellState::Free);
  const OccupancyGrid rgbaScale = load("rgba", encodePng(2, 1, 6, 8, {0, 0, 0, 0, 255, 255, 255, 128}), "scale");
  EXPECT_EQ(rgbaScale.at(0, 0), CellState::Unknown);
  EXPECT_EQ(rgbaScale.at(1, 0), CellState::Unknown);
  // Palette with tRNS: index 0 black opaque, index 1 white transparent (scale -> unknown).
  const std::string pal = encodePng(2, 1, 3, 8, {0, 1}, {0, 0, 0, 255, 255, 255}, {255, 0});
  const OccupancyGrid palScale = load("pal", pal, "scale");
  EXPECT_EQ(palScale.at(0, 0), CellState::Occupied);
  EXPECT_EQ(palScale.at(1, 0), CellState::Unknown);
  const OccupancyGrid palRaw = load("pal", pal, "raw");  // raw: value round(255 shade): 0 free, 255 unknown
  EXPECT_EQ(palRaw.at(0, 0), CellState::Free);
  EXPECT_EQ(palRaw.at(1, 0), CellState::Unknown);
}

TEST(RosMap, LargerPngMatchesTheSamePgm) {
  TempDir dir("pngpgm");
  const int W = 300, H = 230;  // more than one stored deflate block
  std::mt19937 rng(7);
  std::vector<int> gray(static_cast<std::size_t>(W) * H);
  for (int& v : gray) v = static_cast<int>(rng() % 256);
  dir.write("x.png", kinonav::test::encodePng(W, H, 0, 8, gray));
  dir.write("x.pgm", kinonav::test::encodePgmP5(W, H, gray));
  const OccupancyGrid a = loadMap(dir.write("a.yaml", kinonav::test::rosYaml("x.png")));
  const OccupancyGrid b = loadMap(dir.write("b.yaml", kinonav::test::rosYaml("x.pgm")));
  ASSERT_EQ(a.width(), W);
  ASSERT_EQ(a.height(), H);
  EXPECT_EQ(a.cells(), b.cells());
}

TEST(RosMap, ImagePathRelativeToYamlOrAbsolute) {
  TempDir dir("paths");
  fs::create_directories(dir.file("sub/img"));
  dir.write("sub/img/m.pgm", kinonav::test::encodePgmP5(2, 1, {0, 254}));
  const OccupancyGrid rel = loadMap(dir.write("sub/rel.yaml", kinonav::test::rosYaml("img/m.pgm")));
  EXPECT_EQ(rel.at(0, 0), CellState::Occupied);
  const OccupancyGrid abs = loadMap(dir.write("abs.yaml", kinonav::test::rosYaml(dir.file("sub/img/m.pgm"))));
  EXPECT_EQ(abs.at(1, 0), CellState::Free);
}

TEST(RosMap, SaveThenLoadRoundTrip) {
  TempDir dir("roundtrip");
  std::mt19937 rng(42);
  for (int trial = 0; trial < 5; ++trial) {
    const int W = 1 + static_cast<int>(rng() % 90), H = 1 + static_cast<int>(rng() % 70);
    const double res = std::vector<double>{0.05, 0.03, 0.1, 1.0, 0.025}[trial];
    const double ox = -3.25 + trial * 1.1, oy = 7.1 - trial * 0.37;
    OccupancyGrid g(W, H, res, ox, oy);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) g.set(cx, cy, static_cast<CellState>(rng() % 3));
    const std::string yaml = dir.file("rt" + std::to_string(trial) + ".yaml");
    saveRosMap(g, yaml, trial % 2 ? "made by a test\nsecond line: with colon" : "");
    const OccupancyGrid back = loadMap(yaml);
    ASSERT_EQ(back.width(), W);
    ASSERT_EQ(back.height(), H);
    EXPECT_EQ(back.resolution(), res);  // written with enough digits to read back exactly
    EXPECT_EQ(back.originX(), ox);
    EXPECT_EQ(back.originY(), oy);
    EXPECT_EQ(back.cells(), g.cells());
    // The image is binary P5 named after the YAML.
    std::ifstream pgm(dir.file("rt" + std::to_string(trial) + ".pgm"), std::ios::binary);
    char magic[2];
    pgm.read(magic, 2);
    EXPECT_EQ(std::string(magic, 2), "P5");
  }
  // Nothing but the maps themselves (no temporary files left behind).
  for (const auto& e : fs::directory_iterator(dir.path())) {
    const std::string ext = e.path().extension().string();
    EXPECT_TRUE(ext == ".yaml" || ext == ".pgm") << e.path();
  }
}

TEST(RosMap, SaveFailuresAreInputErrorsAndWriteNothing) {
  TempDir dir("savefail");
  const OccupancyGrid g(3, 3, 0.1);
  const std::string missingDir = dir.file("no/such/dir/m.yaml");
  const std::string msg = inputErrorOf([&] { saveRosMap(g, missingDir); });
  EXPECT_NE(msg.find(missingDir), std::string::npos) << msg;
  EXPECT_TRUE(fs::is_empty(dir.path()));
  const std::string badExt = inputErrorOf([&] { saveRosMap(g, dir.file("m.txt")); });
  EXPECT_NE(badExt.find(".yaml"), std::string::npos) << badExt;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(MovingAi, CharactersCrlfAndResolution) {
  TempDir dir("mai");
  const std::string text = "type octile\r\nheight 3\r\nwidth 4\r\nmap\r\n.GS@\r\nOTW.\r\n....\r\n";
  const OccupancyGrid g = loadMap(dir.write("m.map", text), 0.25);
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 3);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.25);
  const char* rows[] = {".GS@", "OTW.", "...."};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 4; ++col) {
      const char c = rows[row][col];
      const bool free = c == '.' || c == 'G' || c == 'S';
      EXPECT_EQ(g.at(col, 2 - row), free ? CellState::Free : CellState::Occupied) << row << "," << col;
    }
  // width before height is accepted too; trailing blank lines are fine.
  const OccupancyGrid h = loadMap(dir.write("w.map", "type octile\nwidth 2\nheight 1\nmap\n.@\n\n"));
  EXPECT_EQ(h.at(1, 0), CellState::Occupied);
  EXPECT_DOUBLE_EQ(h.resolution(), 1.0);
}

TEST(LoadMap, DispatchesByExtension) {
  TempDir dir("ext");
  dir.write("m.pgm", kinonav::test::encodePgmP5(1, 1, {0}));
  EXPECT_NO_THROW(loadMap(dir.write("a.YML", kinonav::test::rosYaml("m.pgm"))));
  const std::string msg = inputErrorOf([&] { loadMap(dir.write("m.txt", "x")); });
  EXPECT_NE(msg.find("m.txt"), std::string::npos);
  EXPECT_NE(msg.find("unknown map format"), std::string::npos) << msg;
}
