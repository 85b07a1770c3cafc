#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/YamlFields.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace kinonav;

namespace {
YamlFields fields(const std::string& text) { return YamlFields(YAML::Load(text), "f.yaml"); }

std::string messageOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ParseFiniteDouble, AcceptsNumbersRejectsJunkAndNonFinite) {
  double v = 0;
  EXPECT_TRUE(parseFiniteDouble("1.5", v));
  EXPECT_DOUBLE_EQ(v, 1.5);
  EXPECT_TRUE(parseFiniteDouble("-2e-3", v));
  EXPECT_DOUBLE_EQ(v, -2e-3);
  for (const char* bad : {"", "abc", "1.5x", "nan", "inf", "-inf", "1e999", ".", "1,2"})
    EXPECT_FALSE(parseFiniteDouble(bad, v)) << bad;
}

TEST(YamlFields, MessagesNameFileFieldAndValue) {
  EXPECT_EQ(messageOf([] { fields("a: 1").requireDouble("b"); }), "f.yaml: field 'b': missing");
  EXPECT_EQ(messageOf([] { fields("a: x").requireDouble("a"); }), "f.yaml: field 'a': expected a finite number, got 'x'");
  EXPECT_EQ(messageOf([] { fields("a: .nan").requireDouble("a"); }),
            "f.yaml: field 'a': expected a finite number, got '.nan'");
  EXPECT_EQ(messageOf([] { fields("a: -1").requirePositive("a"); }), "f.yaml: field 'a': must be > 0, got -1");
  EXPECT_EQ(messageOf([] { fields("c: {d: [1, x]}").child("c").requireDoubleList("d", 2, 2); }),
            "f.yaml: field 'c.d': element 1: expected a finite number, got 'x'");
  EXPECT_EQ(messageOf([] { fields("a: 1\nzz: 2").rejectUnknownKeys({"a"}); }), "f.yaml: unknown field(s): zz");
  EXPECT_EQ(messageOf([] { fields("a: 1.5").requireInt("a"); }), "f.yaml: field 'a': expected an integer, got '1.5'");
  EXPECT_EQ(messageOf([] { fields("a: maybe").optionalBool("a", false); }),
            "f.yaml: field 'a': expected true or false, got 'maybe'");
}

TEST(YamlFields, LoadFileErrors) {
  test::TempDir dir("yaml");
  EXPECT_NE(messageOf([&] { loadYamlFile(dir.file("missing.yaml")); }).find("cannot open file"), std::string::npos);
  EXPECT_NE(messageOf([&] { loadYamlFile(dir.write("e.yaml", "  \n")); }).find("file is empty"), std::string::npos);
  EXPECT_NE(messageOf([&] { loadYamlFile(dir.write("m.yaml", "a: [1, 2")); }).find("malformed YAML"), std::string::npos);
  EXPECT_NE(messageOf([&] { loadYamlFile(dir.write("l.yaml", "- 1\n- 2\n")); }).find("mapping"), std::string::npos);
}

TEST(AtomicFile, WritesWholeOrNothing) {
  test::TempDir dir("atomic");
  const std::string target = dir.file("out.txt");
  writeFileAtomically(target, "hello");
  std::ifstream in(target);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "hello");
  {
    AtomicFile f(dir.file("never.txt"));
    std::ofstream(f.tempPath()) << "partial";
    // no commit: destructor removes the temporary file
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("never.txt")));
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename(), "out.txt");
  EXPECT_THROW(writeFileAtomically(dir.file("no/such/dir/x.txt"), "x"), std::runtime_error);
}

// Found by fuzz_robot_yaml: a complex key ("{[a]: 1}") made rejectUnknownKeys throw
// YAML::TypedBadConversion instead of an InputError.
TEST(YamlFields, NonScalarKeyIsAnInputError) {
  EXPECT_EQ(messageOf([] { fields("{[a, b]: 1, name: x}").rejectUnknownKeys({"name"}); }),
            "f.yaml: a key that is not a plain name (line 1)");
  EXPECT_EQ(messageOf([] { YamlFields(YAML::Load("outer:\n  ? {k: v}\n  : 1\n"), "f.yaml").child("outer").rejectUnknownKeys({}); }),
            "f.yaml: field 'outer': a key that is not a plain name (line 2)");
}
