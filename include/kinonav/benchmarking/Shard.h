#pragma once
/// \file
/// A deterministic share of a benchmark's problems, for spreading one benchmark over several
/// processes or machines (`kinonav bench --shard I/N`).

#include <cstddef>
#include <string>

namespace kinonav {

/// Shard \p index of \p count (0 <= index < count): the problems whose index is index modulo count.
/// The default shard 0/1 holds every problem.
struct Shard {
  unsigned int index = 0;
  unsigned int count = 1;

  /// Parses "I/N"; InputError naming \p source and the text otherwise.
  static Shard parse(const std::string& text, const std::string& source = "--shard");
  bool contains(std::size_t problemIndex) const { return problemIndex % count == index; }
  bool isWhole() const { return count == 1; }
  std::string toString() const { return std::to_string(index) + "/" + std::to_string(count); }
};

}  // namespace kinonav
