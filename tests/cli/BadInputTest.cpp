// Table-driven bad input through the installed program: every case runs `kinonav ...` on files
// made for it and checks the exit code (2 bad input, 3 valid input without a solution), that
// stderr names the file, field or value at fault, that the run ends within kRunLimitSeconds
// (killed otherwise), and that nothing was left in the case's --out directory.
// KINONAV_SHOW_STDERR=1 prints every case's stderr (to review the messages).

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
  std::vector<std::string> environment = {};   ///< NAME=value set for the run (the input budgets' overrides)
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
/// A small scenario on the good map: from the left of the wall to its right, through the gap.
std::string scenarioYaml(const std::string& extra = "", const std::string& start = "{x: 0.5, y: 0.5, yaw: 0}",
                         const std::string& goal = "goal: {x: 3.5, y: 0.5, yaw: 0}\n") {
  return "map: good.yaml\nrobot: robot.yaml\nstart: " + start + "\n" + goal + "time_limit: 30\nseed: 1\n" + extra;
}
Args simulate(const std::string& scenario = "{d}/s.yaml", Args extra = {}) {
  Args a = {"simulate", scenario, "--out", "{out}/sim", "--frame-period", "0"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
/// A small benchmark on the good map: one query, grid A*, one run.
std::string benchYaml(const std::string& extra = "", const std::string& queries = "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                      const std::string& planners = "planners:\n  - planner: grid_astar\n") {
  return "name: t\nrobot: robot.yaml\nmaps:\n  - file: good.yaml\n" + queries + planners + "runs: 1\ntime_limit: 1\n" + extra;
}
Args bench(const std::string& file = "{d}/b.yaml", Args extra = {}) {
  Args a = {"bench", file, "--out", "{out}/bench", "--no-plots", "--quiet"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
Args plan(const std::string& start, const std::string& goal, Args extra = {}) {
  Args a = {"plan", "--map", "{d}/good.yaml", "--robot", "{d}/robot.yaml", "--start", start, "--goal", goal,
            "--time-limit", "2", "--out", "{out}/plan"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// \p count boxes the map does not know, one per line of world.add.
std::string manyBoxes(int count) {
  std::string out = "world:\n  add:\n";
  for (int i = 0; i < count; ++i) out += "    - {box: {center: [3, 3], size: [0.1, 0.1]}}\n";
  return out;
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
      // Finite but absurd geometry (the fuzzer's 12 x 9 map at 5.1e307 m per cell): refused by every command.
      {"MapResolutionHugeMapInfo", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.051e309")}}, 2,
       "m.yaml: field 'resolution': must be a finite number of metres per cell in [0.001, 100], got 5.1e+307"},
      {"MapResolutionHugeCostmap", costmapWith("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "0.051e309")}}, 2,
       "m.yaml: field 'resolution'"},
      {"MapResolutionHugePlan", plan("1,1", "2,2"), {{"good.yaml", mapYaml("good.pgm", "0.051e309")}},
       2, "good.yaml: field 'resolution'"},
      {"MapResolution1e300Plan", plan("1,1", "2,2"), {{"good.yaml", mapYaml("good.pgm", "1e300")}},
       2, "got 1e+300"},
      {"MapResolutionTiny", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("good.pgm", "1e-9")}}, 2, "got 1e-09"},
      {"MapOriginHuge", plan("1,1", "2,2"), {{"good.yaml", mapYaml("good.pgm", "0.1", "[1e300, 0, 0]")}},
       2, "good.yaml: field 'origin': x and y must be finite and within"},
      {"MapExtentTooLarge", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("w.pgm", "100")}, {"w.pgm", "P5\n2000 1\n255\n" + std::string(2000, '\xfe')}}, 2,
       "field 'resolution': image width: 2000 cells at 100 m/cell is 200000 m, more than the 100000 m supported"},
      {"ScenarioDiscRadiusHuge", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{disc: {center: [2, 2], radius: 1e300}}]}\n")}},
       2, "field 'world.add[0].disc.radius': must be a finite length in (0, 100000] m, got 1e+300"},
      {"ScenarioBoxCentreFar", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{box: {center: [1e300, 2], size: [1, 1]}}]}\n")}},
       2, "field 'world.add[0].box.center': x and y must be finite and within"},
      {"ScenarioBoxSizeHuge", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{box: {center: [2, 2], size: [1e300, 1]}}]}\n")}},
       2, "field 'world.add[0].box.size': must be two lengths in (0, 100000] m, got [1e+300, 1]"},
      {"ScenarioLidarBeamsHuge", simulate(), {{"s.yaml", scenarioYaml("lidar: {beams: 100000000}\n")}}, 2,
       "field 'lidar.beams': must be in [1, 20000], got 100000000"},
      {"ScenarioLocalRateHuge", simulate(), {{"s.yaml", scenarioYaml("navigation: {local_rate: 1e300}\n")}}, 2,
       "must be a whole multiple of local_rate (1e+300), got 50"},
      {"ScenarioMovingBodyHuge", simulate(),
       {{"s.yaml", scenarioYaml("moving_obstacles: [{name: w, disc: {radius: 1e5}, waypoints: [[1, 1], [1, 3]], speed: 0.4}]\n")}},
       2, "field 'moving_obstacles[0]': body w is 200000 m wide, larger than the map"},
      {"ScenarioMapResolutionHuge", simulate(), {{"s.yaml", scenarioYaml()}, {"good.yaml", mapYaml("good.pgm", "1e300")}}, 2,
       "good.yaml: field 'resolution'"},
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
       2, "o.pgm: PGM header: image of 900000 x 900000 = 810 000 000 000 cells is more than the map cell budget of "
          "67 108 864 cells (set KINONAV_MAX_MAP_CELLS to raise it)"},
      {"ImagePgmMaxval16Bit", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("x.pgm")}, {"x.pgm", "P5\n1 1\n65535\n\0\0"}}, 2,
       "'maxval'"},
      {"ImagePgmZeroWidth", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("z.pgm")}, {"z.pgm", "P5\n0 4\n255\n"}}, 2,
       "'width': must be > 0"},
      {"ImagePngTruncated", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("t.png")}, {"t.png", png(30, 30).substr(0, 60)}},
       2, "PNG"},
      {"ImagePngBadCrc", mapInfo("{d}/m.yaml"),
       {{"m.yaml", mapYaml("c.png")}, {"c.png", [] { std::string p = png(8, 8); p[29] ^= 0x55; return p; }()}}, 2, "PNG"},
      {"ImagePngOversized", mapInfo("{d}/m.yaml"), {{"m.yaml", mapYaml("h.png")}, {"h.png", png(100000, 100000, false)}},
       2, "h.png: PNG: image of 100000 x 100000 = 10 000 000 000 cells is more than the map cell budget"},
      // MovingAI maps.
      {"MovingAiWrongType", mapInfo("{d}/g.map"), {{"g.map", "type hex\nheight 1\nwidth 1\nmap\n.\n"}}, 2, "'hex'"},
      {"MovingAiTruncated", mapInfo("{d}/g.map"), {{"g.map", "type octile\nheight 3\nwidth 2\nmap\n..\n"}}, 2,
       "truncated: expected 3 rows"},
      {"MovingAiBadCharacter", mapInfo("{d}/g.map"), {{"g.map", "type octile\nheight 1\nwidth 2\nmap\n.x\n"}}, 2,
       "unexpected character 'x'"},
      {"MovingAiHugeResolution", {"map-info", "--map", "{d}/g.map", "--resolution", "1e300"},
       {{"g.map", "type octile\nheight 1\nwidth 1\nmap\n.\n"}}, 2, "g.map: field 'resolution': must be a finite number"},
      {"MovingAiExtentTooLarge", {"map-info", "--map", "{d}/g.map", "--resolution", "100"},
       {{"g.map", "type octile\nheight 1\nwidth 1001\nmap\n" + std::string(1001, '.') + "\n"}}, 2,
       "g.map: field 'width': 1001 cells at 100 m/cell"},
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
      {"MakeMapHugeResolution", makeMap({"--resolution", "1e300"}), {}, 2, "field 'resolution': must be a finite number"},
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
      // The isotropic model exhausts its search; the omni model's (x, y, yaw) cells reach the
      // expansion limit first (also exit 3, "expansion limit").
      {"PlanGoalEnclosed", {"plan", "--map", "{d}/pocket.yaml", "--robot", "{d}/robot.yaml", "--start", "0.5,0.5",
                            "--goal", "2,2", "--time-limit", "10", "--model", "isotropic"},
       {}, 3, "goal unreachable"},
      // simulate: scenario files.
      {"ScenarioMissing", simulate("{d}/none.yaml"), {}, 2, "none.yaml"},
      {"ScenarioEmpty", simulate(), {{"s.yaml", ""}}, 2, "s.yaml: file is empty"},
      {"ScenarioMalformed", simulate(), {{"s.yaml", "map: [good.yaml\n"}}, 2, "malformed YAML"},
      {"ScenarioNotMapping", simulate(), {{"s.yaml", "- map\n"}}, 2, "expected a YAML mapping"},
      {"ScenarioUnknownKey", simulate(), {{"s.yaml", scenarioYaml("speed_of_light: 3\n")}}, 2, "s.yaml: unknown field(s): speed_of_light"},
      {"ScenarioMapMissing", simulate(), {{"s.yaml", "map: nope.yaml\n" + scenarioYaml().substr(14)}}, 2, "field 'map': no such file 'nope.yaml'"},
      {"ScenarioBadMap", simulate(), {{"s.yaml", scenarioYaml()}, {"good.yaml", mapYaml("good.pgm", "-0.1")}}, 2,
       "good.yaml: field 'resolution': must be > 0, got -0.1"},
      {"ScenarioBadRobot", simulate(), {{"s.yaml", scenarioYaml()}, {"robot.yaml", robotYaml("acc_lim_x", "-1")}}, 2,
       "robot.yaml: field 'acc_lim_x'"},
      {"ScenarioNoGoal", simulate(), {{"s.yaml", scenarioYaml("", "{x: 0.5, y: 0.5, yaw: 0}", "")}}, 2,
       "give exactly one of 'goal' or 'via_points'"},
      {"ScenarioGoalAndViaPoints", simulate(),
       {{"s.yaml", scenarioYaml("via_points: [{x: 1, y: 1, yaw: 0}]\n")}}, 2, "give exactly one of 'goal' or 'via_points'"},
      {"ScenarioViaPointsEmpty", simulate(), {{"s.yaml", scenarioYaml("via_points: []\n", "{x: 0.5, y: 0.5, yaw: 0}", "")}},
       2, "'via_points': expected at least one via point"},
      {"ScenarioStartNaN", simulate(), {{"s.yaml", scenarioYaml("", "{x: .nan, y: 0.5}")}}, 2, "field 'start.x': expected a finite number, got '.nan'"},
      {"ScenarioStartWrongType", simulate(), {{"s.yaml", scenarioYaml("", "{x: left, y: 0.5}")}}, 2, "field 'start.x': expected a finite number, got 'left'"},
      {"ScenarioGoalYawMissing", simulate(), {{"s.yaml", scenarioYaml("", "{x: 0.5, y: 0.5}", "goal: {x: 3.5, y: 0.5}\n")}},
       2, "'goal.yaw': missing"},
      {"ScenarioGoalNegativeDwell", simulate(),
       {{"s.yaml", scenarioYaml("via_points: [{x: 3.5, y: 0.5, yaw: 0, dwell: -1}]\n", "{x: 0.5, y: 0.5}", "")}}, 2,
       "'via_points[0].dwell': must be >= 0, got -1"},
      {"ScenarioStartOutsideMap", simulate(), {{"s.yaml", scenarioYaml("", "{x: -5, y: 0.5}")}}, 2, "field 'start': (-5, 0.5) is outside the map"},
      {"ScenarioGoalOutsideMap", simulate(), {{"s.yaml", scenarioYaml("", "{x: 0.5, y: 0.5}", "goal: {x: 3.5, y: 40, yaw: 0}\n")}},
       2, "field 'goal': (3.5, 40) is outside the map"},
      {"ScenarioTimeLimitNegative", simulate(), {{"s.yaml", "map: good.yaml\nrobot: robot.yaml\nstart: {x: 0.5, y: 0.5}\n"
                                                          "goal: {x: 3.5, y: 0.5, yaw: 0}\ntime_limit: -1\n"}},
       2, "'time_limit': must be > 0, got -1"},
      {"ScenarioSeedNegative", simulate(), {{"s.yaml", "map: good.yaml\nrobot: robot.yaml\nstart: {x: 0.5, y: 0.5}\n"
                                                     "goal: {x: 3.5, y: 0.5, yaw: 0}\nseed: -4\n"}},
       2, "'seed': must be >= 0, got -4"},
      {"ScenarioWorldUnknownCells", simulate(), {{"s.yaml", scenarioYaml("world: {unknown_cells: maybe}\n")}}, 2, "'maybe'"},
      {"ScenarioBoxNegativeSize", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{box: {center: [1, 1], size: [-1, 1]}}]}\n")}},
       2, "'world.add[0].box.size': must be two lengths in (0, 100000] m, got [-1, 1]"},
      {"ScenarioShapeTwoKinds", simulate(),
       {{"s.yaml", scenarioYaml("world: {add: [{box: {center: [1, 1], size: [1, 1]}, disc: {center: [1, 1], radius: 1}}]}\n")}},
       2, "expected exactly one of"},
      {"ScenarioDiscZeroRadius", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{disc: {center: [1, 1], radius: 0}}]}\n")}},
       2, "'world.add[0].disc.radius': must be > 0, got 0"},
      {"ScenarioPolygonTwoPoints", simulate(), {{"s.yaml", scenarioYaml("world: {add: [{polygon: [[0, 0], [1, 1]]}]}\n")}}, 2,
       "'world.add[0].polygon': expected at least 3 points, got 2"},
      {"ScenarioMovingObstacleNoMotion", simulate(),
       {{"s.yaml", scenarioYaml("moving_obstacles: [{disc: {radius: 0.2}}]\n")}}, 2,
       "expected either 'start' + 'velocity' or 'waypoints' + 'speed'"},
      {"ScenarioMovingObstacleZeroSpeed", simulate(),
       {{"s.yaml", scenarioYaml("moving_obstacles: [{disc: {radius: 0.2}, waypoints: [[1, 1], [2, 2]], speed: 0}]\n")}}, 2,
       "'moving_obstacles[0].speed': must be > 0, got 0"},
      {"ScenarioPlannerUnknown", simulate(), {{"s.yaml", scenarioYaml("planner: {name: teleport}\n")}}, 2, "teleport"},
      {"ScenarioPlannerZeroTimeLimit", simulate(), {{"s.yaml", scenarioYaml("planner: {time_limit: 0}\n")}}, 2,
       "'planner.time_limit': must be > 0, got 0"},
      {"ScenarioPlannerHardConstraint", simulate(), {{"s.yaml", scenarioYaml("planner: {hard_constraint: loose}\n")}}, 2,
       "'loose'"},
      {"ScenarioPlannerUnknownParam", simulate(), {{"s.yaml", scenarioYaml("planner: {params: {warp: 9}}\n")}}, 2, "unknown parameter 'warp'"},
      {"ScenarioGridAStarTimingModel", simulate(),
       {{"s.yaml", scenarioYaml("planner: {name: grid_astar, params: {model: tank}}\n")}}, 2,
       "'planner.params.model': expected isotropic or omni, got 'tank'"},
      {"ScenarioLocalPlannerKind", simulate(), {{"s.yaml", scenarioYaml("local_planner: {kind: dwa}\n")}}, 2, "'dwa'"},
      {"ScenarioLidarFov", simulate(), {{"s.yaml", scenarioYaml("lidar: {fov_deg: 400}\n")}}, 2, "'lidar.fov_deg': must be in (0, 360], got 400"},
      {"ScenarioLidarBeamsZero", simulate(), {{"s.yaml", scenarioYaml("lidar: {beams: 0}\n")}}, 2, "'lidar.beams': must be in [1, 20000], got 0"},
      {"ScenarioLidarRangeInf", simulate(), {{"s.yaml", scenarioYaml("lidar: {range_max: .inf}\n")}}, 2, "'lidar.range_max': expected a finite number, got '.inf'"},
      {"ScenarioCommandRateNotMultiple", simulate(),
       {{"s.yaml", scenarioYaml("navigation: {local_rate: 10, command_rate: 15}\n")}}, 2, "'navigation.command_rate': must be a whole multiple of local_rate"},
      {"ScenarioCostmapNegativeInflation", simulate(), {{"s.yaml", scenarioYaml("costmap: {inflation_radius: -1}\n")}}, 2,
       "'costmap.inflation_radius': must be >= 0, got -1"},
      {"ScenarioTebUnknownParameter", simulate(), {{"s.yaml", scenarioYaml("teb: {warp_factor: 9}\n")}}, 2, "'teb.warp_factor': unknown TEB parameter"},
      // simulate: command-line values.
      {"SimulateLocalPlannerUnknown", simulate("{d}/s.yaml", {"--local-planner", "dwa"}), {{"s.yaml", scenarioYaml()}}, 2,
       "'dwa'"},
      {"SimulatePlannerUnknown", simulate("{d}/s.yaml", {"--planner", "teleport"}), {{"s.yaml", scenarioYaml()}}, 2,
       "teleport"},
      {"SimulateRobotMissing", simulate("{d}/s.yaml", {"--robot", "{d}/nobody.yaml"}), {{"s.yaml", scenarioYaml()}}, 2,
       "nobody.yaml"},
      {"SimulateZeroTimeLimit", simulate("{d}/s.yaml", {"--time-limit", "0"}), {{"s.yaml", scenarioYaml()}}, 2,
       "--time-limit"},
      {"SimulateNegativeSeed", simulate("{d}/s.yaml", {"--seed", "-1"}), {{"s.yaml", scenarioYaml()}}, 2, "--seed"},
      {"SimulateNegativeFramePeriod", {"simulate", "{d}/s.yaml", "--out", "{out}/sim", "--frame-period", "-1"}, {{"s.yaml", scenarioYaml()}}, 2,
       "option '--frame-period': must be >= 0, got '-1'"},
      {"SimulateBridgeWithRealtime", simulate("{d}/s.yaml", {"--bridge", "127.0.0.1:9", "--realtime"}),
       {{"s.yaml", scenarioYaml()}}, 2, "--realtime"},
      {"SimulateBridgeLocalAlone", simulate("{d}/s.yaml", {"--bridge-local", "127.0.0.1:9"}), {{"s.yaml", scenarioYaml()}},
       2, "--bridge-local"},
      {"SimulateBridgeMalformed", simulate("{d}/s.yaml", {"--bridge", "robot-dog"}), {{"s.yaml", scenarioYaml()}}, 2,
       "robot-dog"},
      // bench: benchmark files.
      {"BenchMissing", bench("{d}/none.yaml"), {}, 2, "none.yaml"},
      {"BenchEmpty", bench(), {{"b.yaml", ""}}, 2, "b.yaml: file is empty"},
      {"BenchMalformed", bench(), {{"b.yaml", "maps: [\n"}}, 2, "malformed YAML"},
      {"BenchUnknownKey", bench(), {{"b.yaml", benchYaml("colour: red\n")}}, 2, "b.yaml: unknown field(s): colour"},
      {"BenchNameBad", bench(), {{"b.yaml", "name: a b\n" + benchYaml().substr(8)}}, 2, "'a b'"},
      {"BenchRobotEmpty", bench(), {{"b.yaml", benchYaml()}, {"robot.yaml", ""}}, 2, "robot.yaml: file is empty"},
      {"BenchMapsEmpty", bench(), {{"b.yaml", "name: t\nrobot: robot.yaml\nmaps: []\nqueries:\n  - start: [0.5, 0.5]\n"
                                            "    goal: [3.5, 0.5]\nplanners:\n  - planner: grid_astar\n"}},
       2, "'maps'"},
      {"BenchMapFileMissing", bench(), {{"b.yaml", "name: t\nrobot: robot.yaml\nmaps:\n  - file: nope.yaml\n"
                                                 "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n"
                                                 "planners:\n  - planner: grid_astar\n"}},
       2, "'maps[0].file': file 'nope.yaml' not found"},
      {"BenchBadMap", bench(), {{"b.yaml", benchYaml()}, {"good.yaml", mapYaml("good.pgm", "0.1", "[0, 0, 0]", "2")}}, 2,
       "good.yaml: field 'occupied_thresh'"},
      {"BenchDuplicateMapName", bench(),
       {{"b.yaml", "name: t\nrobot: robot.yaml\nmaps:\n  - file: good.yaml\n  - file: good.yaml\n"
                   "queries:\n  - random: {count: 1, seed: 1}\nplanners:\n  - planner: grid_astar\n"}},
       2, "duplicate map name"},
      {"BenchUnknownPlanner", bench(), {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                                                            "planners:\n  - planner: teleport\n")}},
       2, "unknown planner 'teleport'"},
      {"BenchUnknownPlanningModel", bench(), {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                                                                 "planners:\n  - planner: kinodynamic_astar\n    params: {model: tank}\n")}},
       2, "planner 'kinodynamic_astar': field 'model': bad value 'tank'"},
      {"BenchPlannerUnknownParam", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                             "planners:\n  - planner: grid_astar\n    params: {warp: 9}\n")}},
       2, "unknown parameter 'warp'"},
      {"BenchPlannerParamNotScalar", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                             "planners:\n  - planner: grid_astar\n    params: {cost_weight: [1, 2]}\n")}},
       2, "'planners[0].params.cost_weight': expected a single value"},
      {"BenchTimingModelUnknown", bench(), {{"b.yaml", benchYaml("problem: {time_parameterization: {model: tank}}\n")}},
       2, "'problem.time_parameterization.model': expected isotropic or omni, got 'tank'"},
      {"BenchPlannerZeroRuns", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n",
                             "planners:\n  - planner: grid_astar\n    runs: 0\n")}},
       2, "'planners[0].runs': must be >= 1, got 0"},
      {"BenchTimeLimitNegative", bench(), {{"b.yaml", "time_limit: -2\n" + benchYaml().substr(0, benchYaml().size() - 14)}},
       2, "'time_limit': must be > 0, got -2"},
      {"BenchTimeLimitNaN", bench(), {{"b.yaml", "time_limit: .nan\n" + benchYaml().substr(0, benchYaml().size() - 14)}},
       2, "'time_limit': expected a finite number, got '.nan'"},
      {"BenchSeedZero", bench(), {{"b.yaml", benchYaml("seed: 0\n")}}, 2, "'seed': expected an integer in [1, 4294967295], got 0"},
      {"BenchQueryStartOutsideMap", bench(), {{"b.yaml", benchYaml("", "queries:\n  - start: [-5, 0.5]\n    goal: [3.5, 0.5]\n")}},
       2, "'queries[0].start': (-5, 0.5) is outside map 'good'"},
      {"BenchQueryStartInObstacle", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - start: [2.05, 2.5]\n    goal: [3.5, 0.5]\n")}}, 2, "'queries[0].start': (2.05, 2.5) is in collision"},
      {"BenchQueryGoalMissing", bench(), {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n")}}, 2,
       "missing (start is given)"},
      {"BenchQueryStartNaN", bench(), {{"b.yaml", benchYaml("", "queries:\n  - start: [.nan, 0.5]\n    goal: [3.5, 0.5]\n")}},
       2, "'queries[0].start': element 0: expected a finite number, got '.nan'"},
      {"BenchQueryRandomAndExplicit", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - start: [0.5, 0.5]\n    goal: [3.5, 0.5]\n    random: {count: 1}\n")}}, 2,
       "give either start and goal or random"},
      {"BenchRandomCountZero", bench(), {{"b.yaml", benchYaml("", "queries:\n  - random: {count: 0}\n")}}, 2, "'queries[0].random.count': must be in [1, 100000], got 0"},
      {"BenchRandomDistancesOutOfOrder", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - random: {count: 1, min_distance: 3, max_distance: 1}\n")}}, 2,
       "must be >= min_distance"},
      {"BenchRandomImpossible", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - random: {count: 2, min_distance: 50, max_distance: 60}\n")}}, 2, "'queries[0].random': found only 0 of 2"},
      {"BenchQueryUnknownMap", bench(),
       {{"b.yaml", benchYaml("", "queries:\n  - {map: elsewhere, start: [0.5, 0.5], goal: [3.5, 0.5]}\n")}}, 2,
       "unknown map 'elsewhere'"},
      {"BenchCostThresholdOutOfRange", bench(), {{"b.yaml", benchYaml("problem: {cost_threshold: 300}\n")}}, 2,
       "'problem.cost_threshold': must be in [1, 255], got 300"},
      {"BenchGeometricSpaceUnknown", bench(), {{"b.yaml", benchYaml("problem: {geometric_space: r3}\n")}}, 2, "'r3'"},
      {"BenchControlStepsOutOfOrder", bench(),
       {{"b.yaml", benchYaml("problem: {min_control_steps: 5, max_control_steps: 2}\n")}}, 2, "'problem.max_control_steps': must be >= min_control_steps"},
      {"BenchMetricsDtTooLarge", bench(), {{"b.yaml", benchYaml("problem: {metrics_dt: 1}\n")}}, 2, "'problem.metrics_dt': must be <= 0.1 s"},
      {"BenchReferenceUnknown", bench(), {{"b.yaml", benchYaml("report: {reference: nobody}\n")}}, 2, "'nobody'"},
      // Input budgets (common/InputLimits.h): refused before anything of the claimed size is allocated.
      // (The PGM and PNG headers claiming 900 000^2 and 100 000^2 cells are ImagePgmOversized, ImagePngOversized.)
      {"BudgetMovingAiHeader", {"map-info", "--map", "{d}/g.map"},
       {{"g.map", "type octile\nheight 9000\nwidth 9000\nmap\n"}}, 2,
       "g.map: header: map of 9000 x 9000 = 81 000 000 cells is more than the map cell budget"},
      {"BudgetMakeMap", makeMap({"--width", "450", "--height", "450", "--resolution", "0.05"}), {}, 2,
       "field 'width': the map of 9000 x 9000 = 81 000 000 cells is more than the map cell budget"},
      {"BudgetMapCellsOverridden", costmapWith("{d}/good.yaml"), {}, 2,
       "good.pgm: PGM header: image of 40 x 40 = 1 600 cells is more than the map cell budget of 1 000 cells",
       {"KINONAV_MAX_MAP_CELLS=1000"}},
      {"BudgetOverrideNotANumber", mapInfo("{d}/good.yaml"), {}, 2,
       "environment: field 'KINONAV_MAX_MAP_CELLS': expected a positive integer (at most 18 digits), got '64M'",
       {"KINONAV_MAX_MAP_CELLS=64M"}},
      {"BudgetOverrideZero", plan("0.5,0.5", "3.5,0.5"), {}, 2, "field 'KINONAV_MAX_YAML_BYTES'",
       {"KINONAV_MAX_YAML_BYTES=0"}},
      {"BudgetYamlFileTooLarge", costmapWith("{d}/good.yaml", "{d}/big.yaml"),
       {{"big.yaml", robotYaml() + "# " + std::string(1100000, 'x') + "\n"}}, 2,
       "big.yaml: file of 1 100 157 bytes is larger than the budget of 1 048 576 bytes (set KINONAV_MAX_YAML_BYTES"},
      {"BudgetScenarioHugeList", simulate(), {{"s.yaml", scenarioYaml(manyBoxes(10001))}}, 2,
       "s.yaml: field 'world.add': list of 10001 items is more than the budget of 10000 (set KINONAV_MAX_LIST_ITEMS"},
      {"BudgetListItemsOverridden", simulate(), {{"s.yaml", scenarioYaml(manyBoxes(8))}}, 2,
       "s.yaml: field 'world.add': list of 8 items is more than the budget of 7", {"KINONAV_MAX_LIST_ITEMS=7"}},
      {"BudgetTrajectoryFile", drive("{d}/traj.csv"), {}, 2,
       "traj.csv: file of 87 bytes is larger than the budget of 50 bytes (set KINONAV_MAX_FILE_BYTES",
       {"KINONAV_MAX_FILE_BYTES=50"}},
      // bench: command-line values.
      {"BenchRunsOptionZero", bench("{d}/b.yaml", {"--runs", "0"}), {{"b.yaml", benchYaml()}}, 2, "--runs"},
      {"BenchTimeLimitOptionZero", bench("{d}/b.yaml", {"--time-limit", "0"}), {{"b.yaml", benchYaml()}}, 2,
       "--time-limit"},
      {"BenchShardOutOfRange", bench("{d}/b.yaml", {"--shard", "3/2"}), {{"b.yaml", benchYaml()}}, 2, "'3/2'"},
      {"BenchShardMalformed", bench("{d}/b.yaml", {"--shard", "half"}), {{"b.yaml", benchYaml()}}, 2, "'half'"},
      {"BenchMergeWithShard", bench("{d}/b.yaml", {"--shard", "0/2", "--merge"}), {{"b.yaml", benchYaml()}}, 2,
       "'--merge' and '--shard'"},
      {"BenchTwoFiles", {"bench", "{d}/b.yaml", "{d}/b.yaml", "--out", "{out}/bench"}, {{"b.yaml", benchYaml()}}, 2,
       "only one FILE.yaml may be given"},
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
  std::vector<std::string> argv;
  if (!c.environment.empty()) {
    argv.push_back("/usr/bin/env");
    argv.insert(argv.end(), c.environment.begin(), c.environment.end());
  }
  argv.push_back(KINONAV_CLI);
  argv.insert(argv.end(), args.begin(), args.end());
  const test::ProgramResult o = test::runProgram(argv, kRunLimitSeconds, dir.file("stdout.txt"), dir.file("stderr.txt"));

  if (std::getenv("KINONAV_SHOW_STDERR")) std::cout << "STDERR[" << c.name << "] " << o.err;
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
