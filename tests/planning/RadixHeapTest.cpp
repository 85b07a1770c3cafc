#include "kinonav/planning/RadixHeap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace kinonav {
namespace {

TEST(RadixHeap, KeyOfKeepsTheOrderOfNonNegativeDoubles) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(0.0, 1e6);
  for (int i = 0; i < 100000; ++i) {
    const double a = i % 3 == 0 ? std::ldexp(value(rng), -40) : value(rng), b = value(rng);
    EXPECT_EQ(a < b, RadixHeap<int>::keyOf(a) < RadixHeap<int>::keyOf(b)) << a << " " << b;
  }
  EXPECT_LT(RadixHeap<int>::keyOf(0.0), RadixHeap<int>::keyOf(std::numeric_limits<double>::denorm_min()));
}

// A search-like workload: pops interleaved with pushes of keys >= the last popped key, checked
// against a multimap of the same items.
TEST(RadixHeap, PopsTheLeastKeyOfAMonotoneWorkload) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> step(0.0, seed % 2 ? 3.0 : 1e-3);
    RadixHeap<int> heap;
    std::multimap<std::uint64_t, int> reference;
    double last = 0.0;
    int id = 0;
    for (int round = 0; round < 20000; ++round) {
      const int pushes = static_cast<int>(rng() % 4);
      for (int p = 0; p < pushes; ++p) {
        // Equal keys on purpose now and then.
        const double f = rng() % 5 == 0 ? last : last + step(rng);
        heap.push(RadixHeap<int>::keyOf(f), id);
        reference.emplace(RadixHeap<int>::keyOf(f), id);
        ++id;
      }
      if (heap.empty()) continue;
      ASSERT_EQ(heap.size(), reference.size());
      const auto item = heap.pop();
      const auto least = reference.begin();
      ASSERT_EQ(item.key, least->first) << "seed " << seed << " round " << round;
      const auto [lo, hi] = reference.equal_range(item.key);
      const auto match = std::find_if(lo, hi, [&](const auto& kv) { return kv.second == item.value; });
      ASSERT_NE(match, hi);
      reference.erase(match);
      std::memcpy(&last, &item.key, sizeof last);
      EXPECT_EQ(heap.lastKey(), item.key);
    }
    while (!heap.empty()) {
      const auto item = heap.pop();
      ASSERT_EQ(item.key, reference.begin()->first);
      reference.erase(reference.begin());
    }
    EXPECT_TRUE(reference.empty());
  }
}

TEST(RadixHeap, EqualKeysPopNewestFirst) {
  RadixHeap<int> heap;
  heap.push(RadixHeap<int>::keyOf(2.0), 1);
  heap.push(RadixHeap<int>::keyOf(1.0), 2);
  heap.push(RadixHeap<int>::keyOf(1.0), 3);
  heap.push(RadixHeap<int>::keyOf(1.0), 4);
  EXPECT_EQ(heap.pop().value, 4);
  EXPECT_EQ(heap.pop().value, 3);
  heap.push(RadixHeap<int>::keyOf(1.0), 5);
  EXPECT_EQ(heap.pop().value, 5);
  EXPECT_EQ(heap.pop().value, 2);
  EXPECT_EQ(heap.pop().value, 1);
  EXPECT_TRUE(heap.empty());
  heap.clear();
  EXPECT_EQ(heap.lastKey(), 0u);
}

// The whole pop sequence, ties included, of a workload whose buckets span many chunks: every pop
// must give the least key and, among equal keys, the item pushed last. Keys are drawn from a few
// values above the last popped one so that thousands of items share keys and buckets; after a
// clear() the same heap (its chunks reused) must repeat the sequence exactly.
TEST(RadixHeap, PopsLeastKeyNewestFirstAcrossChunksAndAfterClear) {
  std::mt19937_64 rng(11);
  std::vector<std::pair<int, int>> script;  // (pushes, pops) per round
  for (int round = 0; round < 400; ++round) script.emplace_back(static_cast<int>(rng() % 3000), static_cast<int>(rng() % 2500));
  std::vector<int> firstRun;
  RadixHeap<int> heap;
  for (int run = 0; run < 2; ++run) {
    heap.clear();
    std::mt19937_64 keys(5);
    // Reference: ordered by (key ascending, push index descending).
    std::set<std::pair<std::uint64_t, int>> reference;
    std::vector<int> popped;
    std::uint64_t last = 0;
    int id = 0;
    for (const auto& [pushes, pops] : script) {
      for (int p = 0; p < pushes; ++p, ++id) {
        const std::uint64_t key = last + keys() % 4 * (std::uint64_t{1} << (keys() % 40));
        heap.push(key, id);
        reference.emplace(key, -id);
      }
      for (int p = 0; p < pops && !heap.empty(); ++p) {
        const auto item = heap.pop();
        const auto least = *reference.begin();
        reference.erase(reference.begin());
        ASSERT_EQ(item.key, least.first) << "run " << run << " pop " << popped.size();
        ASSERT_EQ(item.value, -least.second) << "run " << run << " pop " << popped.size();
        popped.push_back(item.value);
        last = item.key;
      }
      ASSERT_EQ(heap.size(), reference.size());
    }
    EXPECT_GT(reference.size(), 10000u);  // left in the heap for clear()
    if (run == 0) firstRun = popped;
    else EXPECT_EQ(popped, firstRun);
  }
}

}  // namespace
}  // namespace kinonav
