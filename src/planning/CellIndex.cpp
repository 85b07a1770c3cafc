#include "kinonav/planning/CellIndex.h"

#include <cstdlib>
#include <new>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/mman.h>
#define KINONAV_CELL_INDEX_MMAP 1
#endif

namespace kinonav {

namespace {
/// splitmix64 finaliser: spreads neighbouring cells over the table.
inline std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}
}  // namespace

void CellIndex::TableDeleter::operator()(std::uint32_t* p) const {
#ifdef KINONAV_CELL_INDEX_MMAP
  munmap(p, bytes);
#else
  std::free(p);
#endif
}

void CellIndex::reset(std::uint64_t keySpace) {
  clear();
  if (keySpace <= kMaxDirectCells) {
    if (!direct_ || directSize_ < keySpace) {
      direct_.reset();
      const std::size_t bytes = static_cast<std::size_t>(keySpace) * sizeof(std::uint32_t);
#ifdef KINONAV_CELL_INDEX_MMAP
      void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
      if (m == MAP_FAILED) throw std::bad_alloc();
      auto* p = static_cast<std::uint32_t*>(m);  // zero pages, each mapped at its first write
#else
      auto* p = static_cast<std::uint32_t*>(std::calloc(keySpace, sizeof(std::uint32_t)));
      if (p == nullptr) throw std::bad_alloc();
#endif
      direct_ = std::unique_ptr<std::uint32_t, TableDeleter>(p, TableDeleter(bytes));
      directSize_ = keySpace;
    }
  } else {
    direct_.reset();
    directSize_ = 0;
  }
}

std::size_t CellIndex::slotOf(std::uint64_t key) const {
  const std::size_t mask = slots_.size() - 1;
  std::size_t i = static_cast<std::size_t>(mix(key)) & mask;
  while (slots_[i].node != kNone && slots_[i].key != key) i = (i + 1) & mask;
  return i;
}

std::uint32_t CellIndex::findHashed(std::uint64_t key) const {
  if (slots_.empty()) return kNone;
  return slots_[slotOf(key)].node;
}

void CellIndex::set(std::uint64_t key, std::uint32_t node) {
  if (direct_) {
    std::uint32_t& slot = direct_.get()[key];
    if (slot == 0) {
      ++size_;
      usedKeys_.push_back(key);
    }
    slot = node + 1;
    return;
  }
  if ((size_ + 1) * 2 > slots_.size()) grow();
  const std::size_t i = slotOf(key);
  if (slots_[i].node == kNone) {
    ++size_;
    used_.push_back(i);
  }
  slots_[i].key = key;
  slots_[i].node = node;
}

void CellIndex::clear() {
  if (direct_)
    for (std::uint64_t k : usedKeys_) direct_.get()[k] = 0;
  usedKeys_.clear();
  for (std::size_t i : used_) slots_[i] = Slot{};
  used_.clear();
  size_ = 0;
}

void CellIndex::grow() {
  std::vector<Slot> old;
  old.swap(slots_);
  slots_.assign(old.empty() ? 1024 : old.size() * 2, Slot{});
  used_.clear();
  size_ = 0;
  for (const Slot& s : old)
    if (s.node != kNone) set(s.key, s.node);
}

}  // namespace kinonav
