#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"
#include "kinonav/common/YamlFields.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <string>

using namespace kinonav;

namespace {

std::function<const char*(const char*)> environment(const std::map<std::string, std::string>& vars) {
  return [vars](const char* name) -> const char* {
    const auto it = vars.find(name);
    return it == vars.end() ? nullptr : it->second.c_str();
  };
}

std::string messageOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(InputLimits, DefaultsWhenNoVariableIsSet) {
  const InputLimits l = InputLimits::fromEnvironment(environment({}));
  EXPECT_EQ(l.max_map_cells, 67108864u);
  EXPECT_EQ(l.max_file_bytes, 536870912u);
  EXPECT_EQ(l.max_yaml_bytes, 1048576u);
  EXPECT_EQ(l.max_list_items, 10000u);
}

TEST(InputLimits, EachVariableOverridesItsBudgetOnly) {
  const InputLimits l = InputLimits::fromEnvironment(
      environment({{"KINONAV_MAX_MAP_CELLS", "400000000"}, {"KINONAV_MAX_LIST_ITEMS", "7"}}));
  EXPECT_EQ(l.max_map_cells, 400000000u);
  EXPECT_EQ(l.max_list_items, 7u);
  EXPECT_EQ(l.max_file_bytes, InputLimits{}.max_file_bytes);
  EXPECT_EQ(l.max_yaml_bytes, InputLimits{}.max_yaml_bytes);
  EXPECT_EQ(InputLimits::fromEnvironment(environment({{"KINONAV_MAX_FILE_BYTES", "999999999999999999"}})).max_file_bytes,
            999999999999999999u);
}

TEST(InputLimits, BadValuesNameTheVariableAndTheValue) {
  for (const std::string bad : {"0", "-5", "1e6", "64M", "", " 5", "1000000000000000000", "0x10"}) {
    const std::string m =
        messageOf([&] { InputLimits::fromEnvironment(environment({{"KINONAV_MAX_YAML_BYTES", bad}})); });
    EXPECT_EQ(m, "environment: field 'KINONAV_MAX_YAML_BYTES': expected a positive integer (at most 18 digits), got '" +
                     bad + "'");
  }
}

TEST(InputLimits, MapCellBudgetCountsWidthTimesHeight) {
  const std::uint64_t budget = InputLimits::current().max_map_cells;
  EXPECT_EQ(mapCellBudgetProblem(budget, 1, "grid"), "");
  EXPECT_EQ(mapCellBudgetProblem(8192, 8192, "grid"), "");  // 2^26 exactly
  EXPECT_NE(mapCellBudgetProblem(budget + 1, 1, "grid"), "");
  // No overflow at the largest sizes a header can state (32-bit width and height).
  EXPECT_EQ(mapCellBudgetProblem(4294967295u, 4294967295u, "PGM header: image"),
            "PGM header: image of 4294967295 x 4294967295 = 18 446 744 065 119 617 025 cells is more than the map "
            "cell budget of 67 108 864 cells (set KINONAV_MAX_MAP_CELLS to raise it)");
}

TEST(InputLimits, FileSizeIsCheckedBeforeReading) {
  const test::TempDir dir("input-limits");
  dir.write("f.txt", std::string(1000, 'a'));
  EXPECT_EQ(messageOf([&] { requireFileSizeWithin(dir.file("f.txt"), 1000, "KINONAV_MAX_FILE_BYTES"); }), "");
  EXPECT_EQ(messageOf([&] { requireFileSizeWithin(dir.file("f.txt"), 999, "KINONAV_MAX_FILE_BYTES"); }),
            dir.file("f.txt") + ": file of 1 000 bytes is larger than the budget of 999 bytes (set KINONAV_MAX_FILE_BYTES "
                                "to raise it)");
  // A file that cannot be sized is left to the caller's open, which names the real problem.
  EXPECT_EQ(messageOf([&] { requireFileSizeWithin(dir.file("missing"), 1, "KINONAV_MAX_FILE_BYTES"); }), "");
}

TEST(InputLimits, YamlListsAndMappingsAreCountedAtEveryDepth) {
  const test::TempDir dir("input-limits-yaml");
  const std::uint64_t items = InputLimits::current().max_list_items;
  std::string longList = "a:\n  b:\n    - [";
  for (std::uint64_t i = 0; i <= items; ++i) longList += (i ? ",1" : "1");
  longList += "]\n";
  dir.write("list.yaml", longList);
  EXPECT_EQ(messageOf([&] { loadYamlFile(dir.file("list.yaml")); }),
            dir.file("list.yaml") + ": field 'a.b[0]': list of " + std::to_string(items + 1) +
                " items is more than the budget of " + std::to_string(items) + " (set KINONAV_MAX_LIST_ITEMS to raise it)");
  std::string wideMap = "m: {";
  for (std::uint64_t i = 0; i <= items; ++i) wideMap += (i ? ", k" : "k") + std::to_string(i) + ": 1";
  wideMap += "}\n";
  dir.write("map.yaml", wideMap);
  EXPECT_NE(messageOf([&] { loadYamlFile(dir.file("map.yaml")); }).find("field 'm': mapping of"), std::string::npos);
  std::string atLimit = "a: [";
  for (std::uint64_t i = 0; i < items; ++i) atLimit += (i ? ",1" : "1");
  atLimit += "]\n";
  dir.write("ok.yaml", atLimit);
  EXPECT_EQ(loadYamlFile(dir.file("ok.yaml"))["a"].size(), items);
}
