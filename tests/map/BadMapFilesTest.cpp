// Table of broken map files: each must fail with an InputError whose message names the file
// that was loaded and the field (or image part) at fault.

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include "MapTestFiles.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>

using namespace kinonav;
using kinonav::test::TempDir;

namespace {

struct BadCase {
  std::string name;
  std::map<std::string, std::string> files;  // written into the temp dir; "map.yaml"/"map.map" is loaded
  std::vector<std::string> mustMention;       // besides the loaded file's path
};

const std::string kGoodPgm = kinonav::test::encodePgmP5(2, 2, {0, 254, 205, 254});

std::string yamlWith(const std::string& replaceKey, const std::string& line) {
  const std::vector<std::pair<std::string, std::string>> fields = {
      {"image", "image: m.pgm"},        {"resolution", "resolution: 0.05"}, {"origin", "origin: [0.0, 0.0, 0.0]"},
      {"negate", "negate: 0"},          {"occupied_thresh", "occupied_thresh: 0.65"},
      {"free_thresh", "free_thresh: 0.196"}};
  std::string out;
  for (const auto& [key, text] : fields) {
    if (key == replaceKey) {
      if (!line.empty()) out += line + "\n";
    } else {
      out += text + "\n";
    }
  }
  if (replaceKey.empty() && !line.empty()) out += line + "\n";
  return out;
}

std::string pngWithoutTail() {
  const std::string png = kinonav::test::encodePng(40, 30, 0, 8, std::vector<int>(1200, 128));
  return png.substr(0, png.size() / 2);
}

std::string pngWithBadCrc() {
  std::string png = kinonav::test::encodePng(4, 4, 0, 8, std::vector<int>(16, 0));
  png[8 + 8 + 13] ^= 0x55;  // first byte of the IHDR CRC
  return png;
}

std::vector<BadCase> badCases() {
  const std::string good = kGoodPgm;
  return {
      {"missing image key", {{"map.yaml", yamlWith("image", "")}}, {"field 'image'", "missing"}},
      {"image file absent", {{"map.yaml", yamlWith("image", "image: nothere.pgm")}}, {"field 'image'", "nothere.pgm", "does not exist"}},
      {"empty image name", {{"map.yaml", yamlWith("image", "image: ''")}}, {"field 'image'", "empty"}},
      {"zero resolution", {{"map.yaml", yamlWith("resolution", "resolution: 0")}, {"m.pgm", good}}, {"field 'resolution'", "> 0", "got 0"}},
      {"negative resolution", {{"map.yaml", yamlWith("resolution", "resolution: -0.05")}, {"m.pgm", good}}, {"field 'resolution'", "-0.05"}},
      {"NaN resolution", {{"map.yaml", yamlWith("resolution", "resolution: .nan")}, {"m.pgm", good}}, {"field 'resolution'", "finite"}},
      {"non-numeric origin", {{"map.yaml", yamlWith("origin", "origin: [zero, 0.0, 0.0]")}, {"m.pgm", good}}, {"field 'origin'", "'zero'"}},
      {"short origin", {{"map.yaml", yamlWith("origin", "origin: [0.0, 0.0]")}, {"m.pgm", good}}, {"field 'origin'", "expected 3"}},
      {"rotated origin", {{"map.yaml", yamlWith("origin", "origin: [0.0, 0.0, 0.5]")}, {"m.pgm", good}}, {"field 'origin'", "rotated maps are not supported", "0.5"}},
      {"negate 2", {{"map.yaml", yamlWith("negate", "negate: 2")}, {"m.pgm", good}}, {"field 'negate'", "'2'"}},
      {"missing negate", {{"map.yaml", yamlWith("negate", "")}, {"m.pgm", good}}, {"field 'negate'", "missing"}},
      {"thresholds out of order", {{"map.yaml", yamlWith("free_thresh", "free_thresh: 0.7")}, {"m.pgm", good}}, {"field 'free_thresh'", "0.7", "0.65"}},
      {"occupied above 1", {{"map.yaml", yamlWith("occupied_thresh", "occupied_thresh: 1.5")}, {"m.pgm", good}}, {"field 'occupied_thresh'", "1.5"}},
      {"negative free", {{"map.yaml", yamlWith("free_thresh", "free_thresh: -0.1")}, {"m.pgm", good}}, {"field 'free_thresh'", "-0.1"}},
      {"unknown mode", {{"map.yaml", yamlWith("", "mode: fancy")}, {"m.pgm", good}}, {"field 'mode'", "'fancy'"}},
      {"unknown key", {{"map.yaml", yamlWith("", "colour: red")}, {"m.pgm", good}}, {"unknown field", "colour"}},
      {"wrong map_type", {{"map.yaml", yamlWith("", "map_type: costmap")}, {"m.pgm", good}}, {"field 'map_type'", "'costmap'"}},
      {"empty yaml", {{"map.yaml", "\n"}}, {"empty"}},
      {"malformed yaml", {{"map.yaml", "image: [unclosed\n"}}, {"malformed YAML"}},
      {"truncated P5", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P5\n4 4\n255\n\x01\x02\x03"}}, {"field 'image'", "m.pgm", "truncated", "16", "got 3"}},
      {"wrong magic", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P6\n1 1\n255\n\x01\x02\x03"}}, {"field 'image'", "m.pgm", "magic", "'P6'"}},
      {"16-bit maxval", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P5\n1 1\n65535\n\x01\x02"}}, {"field 'image'", "m.pgm", "maxval", "65535", "255"}},
      {"zero width", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P5\n0 1\n255\n"}}, {"m.pgm", "'width'", "got 0"}},
      {"junk in header", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P2\n2 two\n255\n0 0 0 0\n"}}, {"m.pgm", "'height'", "'two'"}},
      {"junk P2 pixel", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P2\n2 1\n255\n0 x\n"}}, {"m.pgm", "pixel (row 0, column 1)", "'x'"}},
      {"P2 value above maxval", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P2\n2 1\n100\n0 101\n"}}, {"m.pgm", "column 1", "101", "maxval 100"}},
      {"truncated P2", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "P2\n3 1\n255\n0 1\n"}}, {"m.pgm", "truncated", "got 2"}},
      {"not an image", {{"map.yaml", yamlWith("", "")}, {"m.pgm", "hello, I am text\n"}}, {"m.pgm", "unsupported image format"}},
      {"image is a directory", {{"map.yaml", yamlWith("image", "image: sub")}, {"sub/x", "x"}}, {"field 'image'", "directory"}},
      {"truncated PNG", {{"map.yaml", yamlWith("image", "image: m.png")}, {"m.png", pngWithoutTail()}}, {"field 'image'", "m.png", "PNG"}},
      {"PNG with bad CRC", {{"map.yaml", yamlWith("image", "image: m.png")}, {"m.png", pngWithBadCrc()}}, {"field 'image'", "m.png", "PNG", "CRC"}},
      {"MovingAI bad character", {{"map.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.?.\n"}}, {"field 'map'", "line 6", "column 2", "'?'"}},
      {"MovingAI short row", {{"map.map", "type octile\nheight 2\nwidth 3\nmap\n..\n...\n"}}, {"field 'map'", "line 5", "expected 3 characters, got 2"}},
      {"MovingAI truncated", {{"map.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n"}}, {"field 'map'", "truncated", "got 2"}},
      {"MovingAI not octile", {{"map.map", "type hex\nheight 1\nwidth 1\nmap\n.\n"}}, {"field 'type'", "line 1", "'hex'"}},
      {"MovingAI bad height", {{"map.map", "type octile\nheight -4\nwidth 1\nmap\n.\n"}}, {"field 'height'", "line 2", "'-4'"}},
      {"MovingAI no width", {{"map.map", "type octile\nheight 1\nmap\n.\n"}}, {"field 'width'", "missing"}},
      {"MovingAI extra rows", {{"map.map", "type octile\nheight 1\nwidth 1\nmap\n.\n@\n"}}, {"field 'map'", "line 6", "extra data"}},
  };
}

}  // namespace

TEST(BadMapFiles, EachFailsWithAnInputErrorNamingFileAndField) {
  const auto cases = badCases();
  ASSERT_GE(cases.size(), 15u);
  for (const BadCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir("bad");
    std::string target;
    for (const auto& [name, content] : c.files) {
      std::filesystem::create_directories(std::filesystem::path(dir.file(name)).parent_path());
      const std::string p = dir.write(name, content);
      if (name == "map.yaml" || name == "map.map") target = p;
    }
    ASSERT_FALSE(target.empty());
    std::string message;
    try {
      loadMap(target);
      ADD_FAILURE() << "loaded without error";
      continue;
    } catch (const InputError& e) {
      message = e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "not an InputError: " << e.what();
      continue;
    }
    EXPECT_NE(message.find(target), std::string::npos) << message;
    for (const std::string& part : c.mustMention) EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
  }
}

TEST(BadMapFiles, MissingFileAndBadMovingAiResolution) {
  TempDir dir("bad2");
  const std::string missing = dir.file("none.yaml");
  try {
    loadMap(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos);
  }
  const std::string m = dir.write("m.map", "type octile\nheight 1\nwidth 1\nmap\n.\n");
  for (double bad : {0.0, -1.0, std::nan("")}) {
    try {
      loadMap(m, bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("field 'resolution'"), std::string::npos) << e.what();
    }
  }
}
