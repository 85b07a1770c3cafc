#include "kinonav/common/InputLimits.h"

#include "kinonav/common/InputError.h"

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <system_error>

namespace kinonav {

namespace {

constexpr const char* kEnvironment = "environment";

/// A positive decimal integer of at most 18 digits (so it fits std::uint64_t with room).
std::optional<std::uint64_t> parseCount(const std::string& text) {
  if (text.empty() || text.size() > 18) return std::nullopt;
  std::uint64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  if (v == 0) return std::nullopt;
  return v;
}

std::string withDigitGroups(std::uint64_t v) {
  std::string digits = std::to_string(v), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ' ';
    out += digits[i];
  }
  return out;
}

struct CachedLimits {
  InputLimits limits;
  std::string error;  ///< the InputError's message when a variable is bad
};

}  // namespace

InputLimits InputLimits::fromEnvironment(const std::function<const char*(const char*)>& lookup) {
  const auto get = [&](const char* name) -> const char* { return lookup ? lookup(name) : std::getenv(name); };
  InputLimits limits;
  const std::pair<const char*, std::uint64_t*> budgets[] = {{"KINONAV_MAX_MAP_CELLS", &limits.max_map_cells},
                                                            {"KINONAV_MAX_FILE_BYTES", &limits.max_file_bytes},
                                                            {"KINONAV_MAX_YAML_BYTES", &limits.max_yaml_bytes},
                                                            {"KINONAV_MAX_LIST_ITEMS", &limits.max_list_items}};
  for (const auto& [name, target] : budgets) {
    const char* value = get(name);
    if (value == nullptr) continue;
    const auto parsed = parseCount(value);
    if (!parsed)
      throw InputError(kEnvironment, name, std::string("expected a positive integer (at most 18 digits), got '") +
                                               value + "'");
    *target = *parsed;
  }
  return limits;
}

const InputLimits& InputLimits::current() {
  static const CachedLimits cached = [] {
    CachedLimits c;
    try {
      c.limits = fromEnvironment();
    } catch (const InputError& e) {
      c.error = e.what();
    }
    return c;
  }();
  if (!cached.error.empty()) throw InputError(cached.error);
  return cached.limits;
}

void requireFileSizeWithin(const std::string& path, std::uint64_t maxBytes, const char* budgetVariable) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return;
  if (bytes > maxBytes)
    throw InputError(path, "", "file of " + withDigitGroups(bytes) + " bytes is larger than the budget of " +
                                   withDigitGroups(maxBytes) + " bytes (set " + budgetVariable + " to raise it)");
}

std::string mapCellBudgetProblem(std::uint64_t width, std::uint64_t height, const std::string& what) {
  const std::uint64_t budget = InputLimits::current().max_map_cells;
  // width, height < 2^32 each, so the product fits 64 bits.
  const std::uint64_t cells = width * height;
  if (cells <= budget) return "";
  return what + " of " + std::to_string(width) + " x " + std::to_string(height) + " = " + withDigitGroups(cells) +
         " cells is more than the map cell budget of " + withDigitGroups(budget) +
         " cells (set KINONAV_MAX_MAP_CELLS to raise it)";
}

}  // namespace kinonav
