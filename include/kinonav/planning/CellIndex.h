#pragma once
/// \file
/// Map from a search cell key (mixed-radix index of position and velocity cells) to the node that
/// currently holds the cell: open addressing with linear probing, cleared in time proportional to
/// the number of cells used (not the table size).

#include <cstdint>
#include <vector>

namespace kinonav {

class CellIndex {
public:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  /// Node holding \p key, or kNone.
  std::uint32_t find(std::uint64_t key) const;
  /// Sets (or replaces) the node of \p key.
  void set(std::uint64_t key, std::uint32_t node);
  std::size_t size() const { return size_; }
  /// Forgets every key; keeps the table's memory.
  void clear();

private:
  struct Slot {
    std::uint64_t key = 0;
    std::uint32_t node = kNone;  ///< kNone: empty
  };
  std::size_t slotOf(std::uint64_t key) const;
  void grow();

  std::vector<Slot> slots_;
  std::vector<std::size_t> used_;  ///< occupied slots, for clear()
  std::size_t size_ = 0;
};

}  // namespace kinonav
