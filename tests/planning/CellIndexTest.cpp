#include "kinonav/planning/CellIndex.h"

#include <gtest/gtest.h>

#include <random>
#include <unordered_map>

namespace {

class CellIndexModes : public ::testing::TestWithParam<std::uint64_t> {};

TEST_P(CellIndexModes, BehavesLikeAMapThroughGrowthAndClear) {
  kinonav::CellIndex index;
  index.reset(GetParam());
  EXPECT_EQ(index.isDirect(), GetParam() <= kinonav::CellIndex::kMaxDirectCells);
  std::unordered_map<std::uint64_t, std::uint32_t> reference;
  std::mt19937_64 rng(1);
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 50000; ++i) {
      const std::uint64_t key = rng() % 30000;  // many repeats: replacements
      const auto node = static_cast<std::uint32_t>(rng() % 1000000);
      index.set(key, node);
      reference[key] = node;
    }
    EXPECT_EQ(index.size(), reference.size());
    for (const auto& [key, node] : reference) ASSERT_EQ(index.find(key), node);
    for (std::uint64_t key = 30000; key < 31000; ++key) ASSERT_EQ(index.find(key), kinonav::CellIndex::kNone);
    index.clear();
    reference.clear();
    EXPECT_EQ(index.size(), 0u);
    EXPECT_EQ(index.find(5), kinonav::CellIndex::kNone);
  }
}

// A small key space uses the flat array, a huge one the hash table.
INSTANTIATE_TEST_SUITE_P(DirectAndHashed, CellIndexModes,
                         ::testing::Values(std::uint64_t{31000}, std::uint64_t{1} << 40));

}  // namespace
