// Table-driven bad input through the installed program: every case runs `kinonav ...` on files
// made for it and checks the exit code (2 bad input, 3 valid input without a solution), that
// stderr names the file, field or value at fault, that the run ends within kRunLimitSeconds
// (killed otherwise), and that nothing was left in the case's --out directory.

#include "ProgramRun.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace kinonav {
namespace {

constexpr double kRunLimitSeconds = 20.0;

// ---- Files --------------------------------------------------------------------------------

/// A w x h binary PGM, free (254) everywhere but a wall of occupied cells (0) in columns
/// [wallFrom, wallTo) over all rows but the last \p gapRows rows.
std::string pgm(int w, int h, int wallFrom = -1, int wallTo = -1, int gapRows = 0) {
  std::string out = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col)
      out += static_cast<char>(col >= wallFrom && col < wallTo && row < h - gapRows ? 0 : 254);
  return out;
}

/// A pocket map: free ring outside, a closed box of walls whose inside is free.
std::string pocketPgm(int n) {
  std::string out = "P5\n" + std::to_string(n) + " " + std::to_string(n) + "\n255\n";
  const int a = n / 2 - 6, b = n / 2 + 6;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const bool wall = (row >= a && row <= b && (col == a || col == a + 1 || col == b || col == b - 1)) ||
                        (col >= a && col <= b && (row == a || row == a + 1 || row == b || row == b - 1));
      out += static_cast<char>(wall ? 0 : 254);
    }
  return out;
}

std::uint32_t crc32(const std::string& bytes) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

std::string be32(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)};
}

std::string pngChunk(const std::string& type, const std::string& data) {
  return be32(static_cast<std::uint32_t>(data.size())) + type + data + be32(crc32(type + data));
}

/// An 8-bit gray PNG (stored deflate blocks, no compression library needed); \p w x \p h all free.
std::string png(std::uint32_t w, std::uint32_t h, bool withPixels = true) {
  std::string ihdr = be32(w) + be32(h) + std::string("\x08\x00\x00\x00\x00", 5);
  std::string out = "\x89PNG\r\n\x1a\n" + pngChunk("IHDR", ihdr);
  if (!withPixels) return out + pngChunk("IDAT", "x") + pngChunk("IEND", "");  // libpng stops at IDAT
  std::string raw;
  for (std::uint32_t y = 0; y < h; ++y) raw += '\0' + std::string(w, static_cast<char>(254));
  std::string z = "\x78\x01";
  std::uint32_t s1 = 1, s2 = 0;
  for (const unsigned char c : raw) {
    s1 = (s1 + c) % 65521;
    s2 = (s2 + s1) % 65521;
  }
  for (std::size_t pos = 0; pos < raw.size() || pos == 0; pos += 65535) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n >= raw.size();
    z += static_cast<char>(last ? 1 : 0);
    z += static_cast<char>(n & 0xFF);
    z += static_cast<char>(n >> 8);
    z += static_cast<char>(~n & 0xFF);
    z += static_cast<char>((~n >> 8) & 0xFF);
    z += raw.substr(pos, n);
    if (last) break;
  }
  z += be32((s2 << 16) | s1);
  return out + pngChunk("IDAT", z) + pngChunk("IEND", "");
}

std::string mapYaml(const std::string& image = "good.pgm", const std::string& resolution = "0.1",
                    const std::string& origin = "[0, 0, 0]", const std::string& occ = "0.65",
                    const std::string& fre = "0.196", const std::string& extra = "") {
  return "image: " + image + "\nresolution: " + resolution + "\norigin: " + origin +
         "\nnegate: 0\noccupied_thresh: " + occ + "\nfree_thresh: " + fre + "\n" + extra;
}

std::string robotYaml(const std::string& field = "", const std::string& value = "") {
  std::map<std::string, std::string> f = {
      {"name", "test_robot"},  {"max_vel_x", "0.8"},     {"max_vel_x_backwards", "0.3"}, {"max_vel_y", "0.4"},
      {"max_vel_theta", "1"}, {"acc_lim_x", "1"},       {"acc_lim_y", "1"},              {"acc_lim_theta", "2"},
      {"footprint_radius", "0.1"}};
  if (!field.empty()) f[field] = value;
  std::string out;
  for (const auto& [k, v] : f) out += k + ": " + v + "\n";
  return out;
}

const char* kTrajHeader = "t,x,y,yaw,vx,vy,wz,ax,ay\n";
const std::string kGoodTraj = std::string(kTrajHeader) + "0,0,0,0,0,0,0,0,0\n0.5,0.1,0,0,0.2,0,0,0,0\n1,0.2,0,0,0,0,0,0,0\n";

// ---- Cases --------------------------------------------------------------------------------

struct BadCase {
  std::string name;
  std::vector<std::string> args;               ///< "{d}" = the case's folder, "{out}" = its empty output folder
  std::map<std::string, std::string> files;    ///< written into {d} on top of the good defaults
  int exitCode;
  std::string message;                         ///< stderr must contain it ("{d}" replaced)
};

std::ostream& operator<<(std::ostream& os, const BadCase& c) { return os << c.name; }

using Args = std::vector<std::string>;
using Files = std::map<std::string, std::string>;

Args mapInfo(const std::string& map) { return {"map-info", "--map", map}; }
Args costmapWith(const std::string& map, const std::string& robot = "{d}/robot.yaml") {
  return {"costmap", "--map", map, "--robot", robot, "--out", "{out}/costmap.png"};
}
Args makeMap(Args extra) {
  Args a = {"make-map", "--out", "{out}/m.yaml", "--size", "12", "--png", "{out}/m.png"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
Args drive(const std::string& traj, Args extra = {}) {
  Args a = {"drive", "--trajectory", traj, "--robot", "{d}/robot.yaml", "--driver", "deeprobotics",
            "--robot-address", "127.0.0.1:9", "--listen", "127.0.0.1:0", "--wait-odometry", "0", "--settle", "0"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
Args plan(const std::string& start, const std::string& goal, Args extra = {}) {
  Args a = {"plan", "--map", "{d}/good.yaml", "--robot", "{d}/robot.yaml", "--start", start, "--goal", goal,
            "--time-limit", "2", "--out", "{out}/plan"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::vector<BadCase> cases() {
  const std::string P5Header = "P5\n4 4\n255\n";
  return {
      // Map YAML.
      {"MapMissing", mapInfo("{d}/nope.yaml"), {}, 2, "{d}/nope.yaml"},
      {"MapEmptyYaml", mapInfo("{d}/m.yaml"), {{"m.yaml", ""}}, 2, "m.yaml: file is empty"},
      {"MapYamlNotMapping", mapInfo("{d}/m.yaml"), {{"m.yaml", "- 1\n- 2\n"}}, 2, "expected a YAML mapping"},
      {"MapYamlMalformed", mapInfo("{d}/m.yaml"), {{"m.yaml", "image: [good.pgm\n"}}, 2, "malformed YAML"},
      {"MapResolutionZero", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0")}}, 2, "'resolution'"},
      {"MapResolutionNegative", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "-0.05")}}, 2, "-0.05"},
      {"MapResolutionNaN", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", ".nan")}}, 2, "'resolution'"},
      {"MapResolutionInf", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", ".inf")}}, 2, "'resolution'"},
      {"MapResolutionWrongType", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "fine")}}, 2, "'fine'"},
      {"MapOriginNaN", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.1", "[.nan, 0, 0]")}}, 2, "'origin'"},
      {"MapOriginYaw", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0.5]")}}, 2, "yaw 0.5"},
      {"MapOriginTooShort", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0]")}}, 2, "'origin'"},
      {"MapOccupiedThreshAboveOne", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", "1.5")}},
       2, "'occupied_thresh'"},
      {"MapThresholdsOutOfOrder", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", "0.3", "0.6")}}, 2, "'free_thresh': must be below"},
      {"MapThresholdInf", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", ".inf")}}, 2,
       "'occupied_thresh'"},
      {"MapUnknownKey", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", "0.65", "0.196", "colour: red\n")}}, 2, "colour"},
      {"MapNegateTwo", mapInfo("{d}/m.yaml"), {{"m.yaml", "image: good.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 2\n"
                                                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n"}},
       2, "'negate'"},
      {"MapModeUnknown", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", "0.65", "0.196", "mode: fancy\n")}}, 2, "'fancy'"},
      {"MapImageKeyMissing", mapInfo("{d}/m.yaml"), {{"m.yaml", "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                                                                "occupied_thresh: 0.65\nfree_thresh: 0.196\n"}},
       2, "'image'"},
      {"MapNonScalarKey", mapInfo("{d}/m.yaml"), {{"m.yaml", "{[a, b]: 1, image: good.pgm}\n"}}, 2, "not a plain name"},
      {"MapUnknownExtension", mapInfo("{d}/map.txt"), {{"map.txt", "x"}}, 2, "unknown map format '.txt'"},
      // Images.
      {"ImageMissing", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("gone.pgm")}}, 2, "gone.pgm"},
      {"ImageEmpty", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("e.pgm")}, {"e.pgm", ""}}, 2, "image file is empty"},
      {"ImageIsDirectory", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml(".")}}, 2, "is a directory"},
      {"ImageWrongMagic", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("g.gif")}, {"g.gif", "GIF89a\x01\x00"}}, 2,
       "unsupported image format"},
      {"ImagePgmP6", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("c.pgm")}, {"c.pgm", "P6\n1 1\n255\nabc"}}, 2, "magic"},
      {"ImagePgmTruncated", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("t.pgm")}, {"t.pgm", P5Header + "abc"}}, 2,
       "truncated: expected 16 bytes"},
      {"ImagePgmOversized", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("o.pgm")}, {"o.pgm", "P5\n900000 900000\n255\n"}},
       2, "larger than supported"},
      {"ImagePgmMaxval16Bit", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("x.pgm")}, {"x.pgm", "P5\n1 1\n65535\n\0\0"}}, 2,
       "'maxval'"},
      {"ImagePgmZeroWidth", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("z.pgm")}, {"z.pgm", "P5\n0 4\n255\n"}}, 2,
       "'width': must be > 0"},
      {"ImagePngTruncated", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("t.png")}, {"t.png", png(30, 30).substr(0, 60)}},
       2, "PNG"},
      {"ImagePngBadCrc", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("c.png")}, {"c.png", [] { std::string p = png(8, 8); p[29] ^= 0x55; return p; }()}}, 2, "PNG"},
      {"ImagePngOversized", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("h.png")}, {"h.png", png(100000, 100000, false)}},
       2, "larger than supported"},
      // MovingAI maps.
      {"MovingAiWrongType", mapInfo("{d}/g.map"), {{"g.map", "type hex\nheight 1\nwidth 1\nmap\n.\n"}}, 2, "'hex'"},
      {"MovingAiTruncated", mapInfo("{d}/g.map"), {{"g.map", "type octile\nheight 3\nwidth 2\nmap\n..\n"}}, 2,
       "truncated: expected 3 rows"},
      {"MovingAiBadCharacter", mapInfo("{d}/g.map"), {{"g.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n"}}, 2,
       "unexpected character 'x'"},
      {"MovingAiZeroResolution", {"map-info", "--map", "{d}/g.map", "--resolution", "0"},
       {{"g.map", "type octile\nheight 1\nwidth 1\nmap\n.\n"}}, 2, "resolution"},
      // Robot files (through costmap, which must leave no picture behind).
      {"RobotMissing", costmapWith("{d}/good.yaml", "{d}/nobody.yaml"), {}, 2, "nobody.yaml"},
      {"RobotEmpty", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", "\n"}}, 2, "r.yaml: file is empty"},
      {"RobotNegativeLimit", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", robotYaml("max_vel_x", "-1")}}, 2,
       "'max_vel_x'"},
      {"RobotNaNLimit", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", robotYaml("acc_lim_y", ".nan")}}, 2,
       "'acc_lim_y'"},
      {"RobotInfRadius", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", robotYaml("footprint_radius", ".inf")}},
       2, "'footprint_radius'"},
      {"RobotWrongType", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", robotYaml("max_vel_theta", "fast")}}, 2,
       "'fast'"},
      {"RobotUnknownKey", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", robotYaml("wheel_count", "4")}}, 2,
       "wheel_count"},
      {"RobotNonScalarKey", costmapWith("{d}/good.yaml", "{d}/r.yaml"), {{"r.yaml", "{[x]: 1, name: r}\n"}}, 2,
       "not a plain name"},
      {"CostmapBadMapLeavesNoPicture", costmapWith("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "-1")}}, 2, "-1"},
      // Command-line values.
      {"UnknownCommand", {"frobnicate"}, {}, 2, "frobnicate"},
      {"UnknownOption", {"map-info", "--bogus"}, {}, 2, "bogus"},
      {"OptionWithoutValue", {"map-info", "--map"}, {}, 2, "--map"},
      {"CostmapQueryOneNumber", {"costmap", "--map", "{d}/good.yaml", "--query", "1"}, {}, 2, "--query"},
      {"CostmapQueryNotNumbers", {"costmap", "--map", "{d}/good.yaml", "--query", "a,b"}, {}, 2, "'a,b'"},
      {"CostmapQueryNaN", {"costmap", "--map", "{d}/good.yaml", "--query", "nan,1"}, {}, 2, "'nan,1'"},
      {"CostmapNegativeInflation", {"costmap", "--map", "{d}/good.yaml", "--inflation-radius", "-1", "--out",
                                    "{out}/c.png"}, {}, 2, "inflation-radius"},
      {"CostmapNegativeCostScaling", {"costmap", "--map", "{d}/good.yaml", "--cost-scaling", "-1", "--out", "{out}/c.png"},
       {}, 2, "--cost-scaling': must be >= 0, got '-1'"},
      {"MakeMapZeroSize", makeMap({"--size", "0"}), {}, 2, "--size"},
      {"MakeMapNaNResolution", makeMap({"--resolution", "nan"}), {}, 2, "--resolution"},
      {"MakeMapNonconvexAboveOne", makeMap({"--nonconvex", "2"}), {}, 2, "'nonconvex_fraction': must be between 0 and 1, got 2"},
      {"MakeMapRadiiOutOfOrder", makeMap({"--min-radius", "2", "--max-radius", "1"}), {}, 2, "radius"},
      {"MakeMapOutNotYaml", {"make-map", "--out", "{out}/m.txt", "--size", "12"}, {}, 2, "m.txt"},
      // Trajectory CSV (through drive; parsed before any socket is opened).
      {"TrajectoryMissing", drive("{d}/none.csv"), {}, 2, "none.csv"},
      {"TrajectoryEmpty", drive("{d}/t.csv"), {{"t.csv", ""}}, 2, "t.csv: file is empty"},
      {"TrajectoryBadHeader", drive("{d}/t.csv"), {{"t.csv", "time,x,y\n0,0,0\n"}}, 2, "expected header"},
      {"TrajectoryNaN", drive("{d}/t.csv"), {{"t.csv", std::string(kTrajHeader) + "0,0,0,0,0,0,0,0,0\n1,nan,0,0,0,0,0,0,0\n"}},
       2, "line 3"},
      {"TrajectoryInf", drive("{d}/t.csv"), {{"t.csv", std::string(kTrajHeader) + "0,0,0,0,0,0,0,0,0\n1,0,0,0,inf,0,0,0,0\n"}},
       2, "line 3"},
      {"TrajectoryTimesNotIncreasing", drive("{d}/t.csv"),
       {{"t.csv", std::string(kTrajHeader) + "1,0,0,0,0,0,0,0,0\n1,0,0,0,0,0,0,0,0\n"}}, 2, "strictly increase"},
      {"TrajectoryTooFewValues", drive("{d}/t.csv"), {{"t.csv", std::string(kTrajHeader) + "0,0,0\n"}}, 2,
       "expected 9 values, got 3"},
      {"TrajectorySingleSample", drive("{d}/t.csv"), {{"t.csv", std::string(kTrajHeader) + "0,0,0,0,0,0,0,0,0\n"}}, 2,
       "at least 2 samples"},
      {"DriveZeroRate", drive("{d}/traj.csv", {"--rate", "0"}), {}, 2, "--rate"},
      {"DriveUnknownFeedback", drive("{d}/traj.csv", {"--feedback", "maybe"}), {}, 2, "'maybe'"},
      {"DriveUnknownDriver", {"drive", "--trajectory", "{d}/traj.csv", "--robot", "{d}/robot.yaml", "--driver", "acme"},
       {}, 2, "'acme'"},
      // plan: command-line values, start/goal placement, no solution.
      {"PlanStartMalformed", plan("1;2", "3,3"), {}, 2, "'1;2'"},
      {"PlanGoalNaN", plan("1,1", "nan,3"), {}, 2, "--goal"},
      {"PlanStartFourValues", plan("1,1,0,0", "3,3"), {}, 2, "--start"},
      {"PlanStartOutsideMap", plan("-5,1", "3,3"), {}, 2, "start"},
      {"PlanGoalOutsideMap", plan("1,1", "3,30"), {}, 2, "goal"},
      {"PlanZeroTimeLimit", plan("1,1", "3,3", {"--time-limit", "0"}), {}, 2, "--time-limit"},
      {"PlanNegativeGoalTolerance", plan("1,1", "3,3", {"--goal-tolerance", "-0.1"}), {}, 2, "--goal-tolerance"},
      {"PlanNegativeRhoC", plan("1,1", "3,3", {"--rho-c", "-1"}), {}, 2, "--rho-c"},
      {"PlanBadParam", plan("1,1", "3,3", {"--param", "=3"}), {}, 2, "--param"},
      {"PlanUnknownPlanner", plan("1,1", "3,3", {"--planner", "teleport"}), {}, 2, "teleport"},
      {"PlanUnknownOptimizer", plan("1,1", "3,3", {"--optimize", "magic"}), {}, 2, "magic"},
      {"PlanBadRobot", plan("1,1", "3,3"), {{"robot.yaml", robotYaml("max_vel_y", "-2")}}, 2,
       "'max_vel_y'"},
      {"PlanStartInObstacle", plan("2.05,2.5", "3.5,3.5"), {}, 3, "start"},
      {"PlanGoalInObstacle", plan("1,1", "2.05,2.5"), {}, 3, "goal"},
      {"PlanGoalEnclosed", {"plan", "--map", "{d}/pocket.yaml", "--robot", "{d}/robot.yaml", "--start", "0.5,0.5",
                            "--goal", "2,2", "--time-limit", "1"},
       {}, 3, "goal unreachable"},
  };
}

// ---- Running ------------------------------------------------------------------------------

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

class BadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadInput, ExitsWithMessageAndLeavesNoOutput) {
  const BadCase& c = GetParam();
  const test::TempDir dir("badinput-" + c.name);
  // Good defaults every case may override: a 4 m x 4 m map (0.1 m cells) with a wall at
  // x in [2.0, 2.2) up to y = 3.6, a closed pocket map, a small robot and a trajectory.
  dir.write("good.pgm", pgm(40, 40, 20, 22, 4));
  dir.write("good.yaml", mapYaml());
  dir.write("pocket.pgm", pocketPgm(40));
  dir.write("pocket.yaml", mapYaml("pocket.pgm"));
  dir.write("robot.yaml", robotYaml());
  dir.write("traj.csv", kGoodTraj);
  for (const auto& [name, content] : c.files) dir.write(name, content);
  const std::string outDir = dir.file("out");
  std::filesystem::create_directories(outDir);

  std::vector<std::string> args;
  for (const std::string& a : c.args) args.push_back(replaceAll(replaceAll(a, "{out}", outDir), "{d}", dir.path()));
  std::vector<std::string> argv{KINONAV_CLI};
  argv.insert(argv.end(), args.begin(), args.end());
  const test::ProgramResult o = test::runProgram(argv, kRunLimitSeconds, dir.file("stdout.txt"), dir.file("stderr.txt"));

  ASSERT_FALSE(o.timedOut) << "killed after " << kRunLimitSeconds << " s";
  ASSERT_EQ(o.signal, 0) << "died of signal " << o.signal << "; stderr:\n" << o.err;
  EXPECT_EQ(o.exitCode, c.exitCode) << "stderr:\n" << o.err;
  const std::string expected = replaceAll(c.message, "{d}", dir.path());
  EXPECT_NE(o.err.find(expected), std::string::npos) << "stderr does not contain '" << expected << "':\n" << o.err;
  EXPECT_EQ(o.err.find("terminate called"), std::string::npos) << o.err;
  std::vector<std::string> left;
  for (const auto& e : std::filesystem::recursive_directory_iterator(outDir)) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << "output left behind: " << (left.empty() ? "" : left.front()) << " (" << left.size()
                            << " entries)";
}

INSTANTIATE_TEST_SUITE_P(Table, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<BadCase>& info) { return info.param.name; });

TEST(BadInputTable, HasAtLeastFortyDistinctCases) {
  const auto all = cases();
  EXPECT_GE(all.size(), 40u);
  std::map<std::string, int> names;
  for (const auto& c : all) EXPECT_EQ(++names[c.name], 1) << c.name;
}

}  // namespace
}  // namespace kinonav
