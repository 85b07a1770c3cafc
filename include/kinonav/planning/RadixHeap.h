#pragma once
/// \file
/// A monotone priority queue (radix heap) for searches whose popped keys never decrease, such as
/// A* with a consistent heuristic.

#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <vector>

namespace kinonav {

/// Radix heap over 64-bit keys (Ahuja, Mehlhorn, Orlin, Tarjan 1990): an item lives in the bucket
/// of the highest bit in which its key differs from the last popped key, so push is O(1) and each
/// item moves down at most 64 times over its life. Requires every pushed key >= the last popped
/// key. Items with equal keys pop last-in first-out, which favours the newest (deepest) nodes of a
/// search among equal f.
///
/// A bucket is a list of fixed-size chunks (keys and values in separate arrays, so no padding)
/// drawn from one pool: a growing bucket never copies its items, and the chunks a refill empties
/// are at once reused by the buckets below. The pool is kept by clear(), so repeated searches
/// allocate nothing.
template <class Value>
class RadixHeap {
public:
  struct Item {
    std::uint64_t key;
    Value value;
  };

  RadixHeap() = default;
  RadixHeap(const RadixHeap&) = delete;
  RadixHeap& operator=(const RadixHeap&) = delete;

  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  /// The last popped key (0 before the first pop): the least key push() accepts.
  std::uint64_t lastKey() const { return last_; }

  void clear() {
    for (Bucket& b : buckets_) {
      while (b.newest) release(b);
    }
    size_ = 0;
    last_ = 0;
  }

  /// Adds an item; \p key must be >= lastKey() (callers clamp rounding noise with lastKey()).
  void push(std::uint64_t key, const Value& value) {
    append(buckets_[bucketOf(key)], key, value);
    ++size_;
  }

  /// Removes and returns an item with the least key. Precondition: !empty().
  Item pop() {
    if (!buckets_[0].newest) refill();
    Bucket& b = buckets_[0];
    Chunk* c = b.newest;
    const int i = --c->count;
    const Item item{c->keys[i], c->values[i]};
    if (i == 0) release(b);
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
  static constexpr int kChunkItems = 1024;
  struct Chunk {
    Chunk* older;  // towards the bucket's first chunk
    Chunk* newer;  // towards its last (the one pushed to and popped from)
    int count;
    std::uint64_t keys[kChunkItems];
    Value values[kChunkItems];
  };
  struct Bucket {
    Chunk* oldest = nullptr;
    Chunk* newest = nullptr;
  };

  int bucketOf(std::uint64_t key) const {
    const std::uint64_t diff = key ^ last_;
    return diff == 0 ? 0 : 64 - __builtin_clzll(diff);
  }

  void append(Bucket& b, std::uint64_t key, const Value& value) {
    Chunk* c = b.newest;
    if (!c || c->count == kChunkItems) {
      c = acquire();
      c->older = b.newest;
      c->newer = nullptr;
      c->count = 0;
      (b.newest ? b.newest->newer : b.oldest) = c;
      b.newest = c;
    }
    c->keys[c->count] = key;
    c->values[c->count] = value;
    ++c->count;
  }

  Chunk* acquire() {
    if (!free_) {
      pool_.emplace_back(new Chunk);
      return pool_.back().get();
    }
    Chunk* c = free_;
    free_ = c->older;
    return c;
  }

  /// Returns the bucket's newest chunk to the free list.
  void release(Bucket& b) {
    Chunk* c = b.newest;
    b.newest = c->older;
    (b.newest ? b.newest->newer : b.oldest) = nullptr;
    c->older = free_;
    free_ = c;
  }

  /// Moves the least non-empty bucket's items into lower buckets, its minimum becoming the last
  /// key. Items keep their order (oldest first), so equal keys still pop newest first.
  void refill() {
    int i = 1;
    while (!buckets_[i].oldest) ++i;
    Bucket from = buckets_[i];
    buckets_[i] = Bucket{};
    std::uint64_t least = std::numeric_limits<std::uint64_t>::max();
    for (const Chunk* c = from.oldest; c; c = c->newer)
      for (int k = 0; k < c->count; ++k) least = c->keys[k] < least ? c->keys[k] : least;
    last_ = least;
    for (Chunk* c = from.oldest; c;) {
      for (int k = 0; k < c->count; ++k) append(buckets_[bucketOf(c->keys[k])], c->keys[k], c->values[k]);
      Chunk* next = c->newer;
      c->older = free_;
      free_ = c;
      c = next;
    }
  }

  Bucket buckets_[65];
  Chunk* free_ = nullptr;  // linked through `older`
  std::vector<std::unique_ptr<Chunk>> pool_;  // every chunk, owned
  std::size_t size_ = 0;
  std::uint64_t last_ = 0;
};

}  // namespace kinonav
