#pragma once
/// \file
/// Map from a search cell key (mixed-radix index of position and velocity cells) to the node that
/// currently holds the cell. When the key space is small enough the map is a flat array indexed by
/// the key (neighbouring cells are neighbours in memory, and its pages are only touched where the
/// search goes); otherwise open addressing with linear probing. Either way clear() costs time in
/// proportion to the cells used, not the key space.

#include <cstdint>
#include <cstddef>
#include <memory>
#include <vector>

namespace kinonav {

class CellIndex {
public:
  static constexpr std::uint32_t kNone = 0xffffffffu;
  /// Key spaces up to this many cells use the flat array (4 bytes per cell, of address space).
  static constexpr std::uint64_t kMaxDirectCells = std::uint64_t{1} << 26;

  /// Forgets every key and prepares for keys in [0, keySpace).
  void reset(std::uint64_t keySpace);
  /// Node holding \p key, or kNone.
  std::uint32_t find(std::uint64_t key) const {
    if (direct_) return direct_.get()[key] - 1;  // 0 (empty) wraps to kNone
    return findHashed(key);
  }
  /// Sets (or replaces) the node of \p key.
  void set(std::uint64_t key, std::uint32_t node);
  std::size_t size() const { return size_; }
  bool isDirect() const { return direct_ != nullptr; }
  /// Forgets every key; keeps the memory.
  void clear();

private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t node = kNone;  ///< kNone: empty
  };
  /// Releases the direct table (anonymous mapping of \p bytes).
  struct TableDeleter {
    TableDeleter() noexcept : bytes(0) {}
    explicit TableDeleter(std::size_t size) noexcept : bytes(size) {}
    void operator()(std::uint32_t* p) const;
    std::size_t bytes;
  };
  std::uint32_t findHashed(std::uint64_t key) const;
  std::size_t slotOf(std::uint64_t key) const;
  void grow();

  // Direct mode: node + 1 per key, 0 = empty. An anonymous mapping of its own, so that untouched
  // pages cost nothing: calloc serves tables below glibc's mmap threshold (up to 32 MB) from the
  // heap and then zeroes them whole, page faults and all where malloc_trim had returned the pages
  // (100 ms of a 0.1 s benchmark run on willow-full).
  std::unique_ptr<std::uint32_t, TableDeleter> direct_;
  std::uint64_t directSize_ = 0;
  std::vector<std::uint64_t> usedKeys_;
  // Hashed mode.
  std::vector<Slot> slots_;
  std::vector<std::size_t> used_;
  std::size_t size_ = 0;
};

}  // namespace kinonav
