#pragma once
/// \file
/// A monotone priority queue (radix heap) for searches whose popped keys never decrease, such as
/// A* with a consistent heuristic.

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace kinonav {

/// Radix heap over 64-bit keys (Ahuja, Mehlhorn, Orlin, Tarjan 1990): an item lives in the bucket
/// of the highest bit in which its key differs from the last popped key, so push is O(1) and each
/// item moves down at most 64 times over its life. Requires every pushed key >= the last popped
/// key. Items with equal keys pop last-in first-out, which favours the newest (deepest) nodes of a
/// search among equal f.
template <class Value>
class RadixHeap {
public:
  struct Item {
    std::uint64_t key;
    Value value;
  };

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// The last popped key (0 before the first pop): the least key push() accepts.
  std::uint64_t lastKey() const { return last_; }

  void clear() {
    for (auto& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
  }

  /// Adds an item; \p key must be >= lastKey() (callers clamp rounding noise with lastKey()).
  void push(std::uint64_t key, const Value& value) {
    buckets_[bucketOf(key)].push_back({key, value});
    ++size_;
  }

  /// Removes and returns an item with the least key. Precondition: !empty().
  Item pop() {
    if (buckets_[0].empty()) refill();
    Item item = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return item;
  }

  /// Order-preserving map of a non-negative double to a key: IEEE-754 bit patterns of
  /// non-negative doubles sort as their unsigned integers.
  static std::uint64_t keyOf(double nonNegative) {
    std::uint64_t bits;
    std::memcpy(&bits, &nonNegative, sizeof bits);
    return bits;
  }

private:
  int bucketOf(std::uint64_t key) const {
    const std::uint64_t diff = key ^ last_;
    return diff == 0 ? 0 : 64 - __builtin_clzll(diff);
  }

  /// Moves the least non-empty bucket's items into lower buckets, its minimum becoming the last key.
  void refill() {
    int i = 1;
    while (buckets_[i].empty()) ++i;
    std::vector<Item>& from = buckets_[i];
    std::uint64_t least = std::numeric_limits<std::uint64_t>::max();
    for (const Item& it : from) least = it.key < least ? it.key : least;
    last_ = least;
    for (const Item& it : from) buckets_[bucketOf(it.key)].push_back(it);
    from.clear();
  }

  std::vector<Item> buckets_[65];
  std::size_t size_ = 0;
  std::uint64_t last_ = 0;
};

}  // namespace kinonav
