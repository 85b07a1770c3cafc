#include "kinonav/benchmarking/Shard.h"

#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

namespace kinonav {
namespace {

TEST(Shard, ParsesAndPartitionsTheProblems) {
  const Shard s = Shard::parse("2/5");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 5u);
  EXPECT_EQ(s.toString(), "2/5");
  EXPECT_FALSE(s.isWhole());
  EXPECT_TRUE(Shard{}.isWhole());
  // Every problem belongs to exactly one shard of N.
  for (unsigned n = 1; n <= 7; ++n)
    for (std::size_t p = 0; p < 50; ++p) {
      int owners = 0;
      for (unsigned i = 0; i < n; ++i) owners += Shard::parse(std::to_string(i) + "/" + std::to_string(n)).contains(p);
      ASSERT_EQ(owners, 1) << p << " of " << n;
    }
}

TEST(Shard, RejectsMalformedText) {
  for (const char* bad : {"", "3", "1/", "/4", "4/4", "5/4", "0/0", "-1/4", "1/4x", "a/b", "1.0/4", " 1/4"}) {
    try {
      Shard::parse(bad);
      FAIL() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace kinonav
