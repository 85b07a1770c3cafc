#pragma once
/// \file
/// Budgets on what one input may cost before kinonav allocates for it: the cells of a map, the
/// bytes of a file read whole, the bytes of a YAML document and the items of any one list in it.
/// A map whose header claims 100 000 x 100 000 cells, or a scenario with a million boxes, is
/// refused with an InputError (CLI exit 2) that names the file, the field, the value and the
/// budget, before anything of that size is allocated.
///
/// Every budget has a default sized for real robot maps and project files, and an environment
/// variable that overrides it for one process (docs/reliability.md lists them):
///   KINONAV_MAX_MAP_CELLS   cells of one map                                   (default 2^26 = 67 108 864)
///   KINONAV_MAX_FILE_BYTES  bytes of a map image, MovingAI map or trajectory   (default 2^29 = 512 MiB)
///   KINONAV_MAX_YAML_BYTES  bytes of one YAML file (map, robot, scenario, ...)  (default 2^20 = 1 MiB)
///   KINONAV_MAX_LIST_ITEMS  items of one YAML list or mapping                   (default 10 000)

#include <cstdint>
#include <functional>
#include <string>

namespace kinonav {

struct InputLimits {
  std::uint64_t max_map_cells = std::uint64_t(1) << 26;
  std::uint64_t max_file_bytes = std::uint64_t(1) << 29;
  std::uint64_t max_yaml_bytes = std::uint64_t(1) << 20;
  std::uint64_t max_list_items = 10000;

  /// The defaults with the overrides that \p lookup (getenv by default) returns for the variables
  /// above. A value must be a positive decimal integer; anything else throws InputError naming the
  /// variable ("environment: field 'KINONAV_MAX_MAP_CELLS': ...").
  static InputLimits fromEnvironment(const std::function<const char*(const char*)>& lookup = {});
  /// The process's limits: fromEnvironment() read once (thread-safe); a bad variable throws the
  /// same InputError on every call.
  static const InputLimits& current();
};

/// Throws InputError(\p path, "", ...) when the file is larger than \p maxBytes (named by
/// \p budgetVariable in the message). A file that cannot be sized is left to the caller's open.
void requireFileSizeWithin(const std::string& path, std::uint64_t maxBytes, const char* budgetVariable);

/// "image of W x H = N cells is more than the map cell budget of M cells (KINONAV_MAX_MAP_CELLS)"
/// when width x height exceeds InputLimits::current().max_map_cells, else "". \p what names the
/// thing ("PGM header: image", "grid").
std::string mapCellBudgetProblem(std::uint64_t width, std::uint64_t height, const std::string& what);

}  // namespace kinonav
