#include "kinonav/benchmarking/Shard.h"

#include "kinonav/common/InputError.h"

#include <cctype>
#include <limits>

namespace kinonav {

namespace {
bool parseUnsigned(const std::string& s, unsigned int& out) {
  if (s.empty() || s.size() > 9) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = static_cast<unsigned int>(std::stoul(s));
  return true;
}
}  // namespace

Shard Shard::parse(const std::string& text, const std::string& source) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parseUnsigned(text.substr(0, slash), s.index) ||
      !parseUnsigned(text.substr(slash + 1), s.count))
    throw InputError(source, "", "expected I/N (shard I of N, 0 <= I < N), got '" + text + "'");
  if (s.count == 0 || s.index >= s.count)
    throw InputError(source, "", "shard index must be in [0, N) and N >= 1, got '" + text + "'");
  return s;
}

}  // namespace kinonav
