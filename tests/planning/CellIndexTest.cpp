#include "kinonav/planning/CellIndex.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <random>
#include <unordered_map>

#ifdef __GLIBC__
#include <malloc.h>
#include <sys/resource.h>
#endif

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

#ifdef __GLIBC__
long minorFaults() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_minflt;
}

// A direct table costs the pages its keys touch, whatever the heap holds: here the heap keeps a
// free, once-written chunk of the table's size that malloc_trim has handed back to the system (the
// state a benchmark's runs leave), which calloc would reuse and zero whole (6 143 page faults for
// 24 MB; the first 0.1 s anytime run on willow-full in anytime.yaml ended after 0-191 expansions).
TEST(CellIndex, AResetTouchesOnlyThePagesItsKeysUse) {
  constexpr std::uint64_t kKeys = 6u << 20;  // 24 MB of table, below glibc's largest mmap threshold
  constexpr std::size_t kBytes = kKeys * sizeof(std::uint32_t);
  // The mmap threshold where glibc's dynamic threshold ends up after a large block's free (32 MB).
  // A sanitizer's allocator replaces glibc's and ignores mallopt: no such heap to set up there.
  if (mallopt(M_MMAP_THRESHOLD, 32 << 20) != 1) GTEST_SKIP() << "malloc is not glibc's (mallopt unsupported)";
  void* heap = std::malloc(kBytes);             // now from the heap
  void* guard = std::malloc(std::size_t{1} << 20);  // after it: its free does not merge into the top
  std::memset(guard, 1, std::size_t{1} << 20);
  std::memset(heap, 1, kBytes);
  std::free(heap);
  malloc_trim(0);
  const long before = minorFaults();
  kinonav::CellIndex index;
  index.reset(kKeys);
  ASSERT_TRUE(index.isDirect());
  constexpr std::uint64_t kPageKeys = 4096 / sizeof(std::uint32_t);
  for (std::uint64_t k = 0; k < 200; ++k) index.set(k * 7 * kPageKeys, static_cast<std::uint32_t>(k));
  const long faults = minorFaults() - before;
  for (std::uint64_t k = 0; k < 200; ++k) ASSERT_EQ(index.find(k * 7 * kPageKeys), k);
  EXPECT_EQ(index.find(1), kinonav::CellIndex::kNone);
  std::free(guard);
  mallopt(M_MMAP_THRESHOLD, 128 << 10);  // glibc's default
  EXPECT_LT(faults, 1000) << "of " << kBytes / 4096 << " pages";
}
#endif

}  // namespace
