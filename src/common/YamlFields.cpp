#include "kinonav/common/YamlFields.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace kinonav {

bool parseFiniteDouble(const std::string& text, double& value) {
  if (text.empty()) return false;
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE) return false;
  while (*end == ' ' || *end == '\t') ++end;
  if (*end != '\0' || !std::isfinite(v)) return false;
  value = v;
  return true;
}

namespace {

/// Refuses any list or mapping of more than \p maxItems items, naming it by its path from the top
/// ("world.add", "queries[3].random"); the walk is bounded by the document's size, which the
/// caller has already bounded.
void requireListsWithin(const YAML::Node& node, const std::string& where, std::uint64_t maxItems,
                        const std::string& path) {
  if (node.IsSequence()) {
    if (node.size() > maxItems)
      throw InputError(path, where, "list of " + std::to_string(node.size()) + " items is more than the budget of " +
                                        std::to_string(maxItems) + " (set KINONAV_MAX_LIST_ITEMS to raise it)");
    std::size_t i = 0;
    for (const YAML::Node& item : node) requireListsWithin(item, where + "[" + std::to_string(i++) + "]", maxItems, path);
  } else if (node.IsMap()) {
    if (node.size() > maxItems)
      throw InputError(path, where, "mapping of " + std::to_string(node.size()) + " keys is more than the budget of " +
                                        std::to_string(maxItems) + " (set KINONAV_MAX_LIST_ITEMS to raise it)");
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string("?");
      requireListsWithin(entry.second, where.empty() ? key : where + "." + key, maxItems, path);
    }
  }
}

}  // namespace

YAML::Node loadYamlFile(const std::string& path) {
  const InputLimits& limits = InputLimits::current();
  requireFileSizeWithin(path, limits.max_yaml_bytes, "KINONAV_MAX_YAML_BYTES");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(path, "", "file is empty");
  try {
    YAML::Node node = YAML::Load(text);
    if (!node.IsMap()) throw InputError(path, "", "expected a YAML mapping at the top level");
    requireListsWithin(node, "", limits.max_list_items, path);
    return node;
  } catch (const YAML::Exception& e) {
    throw InputError(path, "", std::string("malformed YAML: ") + e.what());
  }
}

YamlFields::YamlFields(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)) {
  if (!node_.IsMap())
    throw InputError(source_, prefix_.empty() ? std::string() : prefix_.substr(0, prefix_.size() - 1),
                     "expected a mapping");
}

std::string YamlFields::fieldName(const std::string& key) const { return prefix_ + key; }

void YamlFields::fail(const std::string& key, const std::string& problem) const {
  throw InputError(source_, fieldName(key), problem);
}

bool YamlFields::has(const std::string& key) const {
  const YAML::Node n = node_[key];
  return n.IsDefined() && !n.IsNull();
}

YAML::Node YamlFields::get(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  return node_[key];
}

namespace {
std::string describe(const YAML::Node& n) {
  if (n.IsScalar()) return "'" + n.Scalar() + "'";
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a mapping";
  return "null";
}
}  // namespace

double YamlFields::requireDouble(const std::string& key) const {
  const YAML::Node n = get(key);
  double v = 0.0;
  if (!n.IsScalar() || !parseFiniteDouble(n.Scalar(), v)) fail(key, "expected a finite number, got " + describe(n));
  return v;
}

double YamlFields::optionalDouble(const std::string& key, double fallback) const {
  return has(key) ? requireDouble(key) : fallback;
}

int YamlFields::requireInt(const std::string& key) const {
  const YAML::Node n = get(key);
  double v = 0.0;
  if (!n.IsScalar() || !parseFiniteDouble(n.Scalar(), v) || v != std::floor(v) || std::fabs(v) > 2e9)
    fail(key, "expected an integer, got " + describe(n));
  return static_cast<int>(v);
}

int YamlFields::optionalInt(const std::string& key, int fallback) const {
  return has(key) ? requireInt(key) : fallback;
}

bool YamlFields::optionalBool(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  const YAML::Node n = node_[key];
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) fail(key, "expected true or false, got " + describe(n));
  return v;
}

std::string YamlFields::requireString(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsScalar()) fail(key, "expected a string, got " + describe(n));
  return n.Scalar();
}

std::string YamlFields::optionalString(const std::string& key, const std::string& fallback) const {
  return has(key) ? requireString(key) : fallback;
}

std::vector<double> YamlFields::requireDoubleList(const std::string& key, std::size_t minSize,
                                                  std::size_t maxSize) const {
  const YAML::Node n = get(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers, got " + describe(n));
  if (n.size() < minSize || n.size() > maxSize) {
    std::ostringstream os;
    os << "expected " << minSize;
    if (maxSize != minSize) os << " to " << maxSize;
    os << " numbers, got " << n.size();
    fail(key, os.str());
  }
  std::vector<double> values;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0.0;
    if (!n[i].IsScalar() || !parseFiniteDouble(n[i].Scalar(), v))
      fail(key, "element " + std::to_string(i) + ": expected a finite number, got " + describe(n[i]));
    values.push_back(v);
  }
  return values;
}

YamlFields YamlFields::child(const std::string& key) const {
  const YAML::Node n = get(key);
  if (!n.IsMap()) fail(key, "expected a mapping, got " + describe(n));
  return YamlFields(n, source_, fieldName(key) + ".");
}

double YamlFields::requirePositive(const std::string& key) const {
  const double v = requireDouble(key);
  if (!(v > 0.0)) fail(key, "must be > 0, got " + node_[key].Scalar());
  return v;
}

double YamlFields::requireNonNegative(const std::string& key) const {
  const double v = requireDouble(key);
  if (v < 0.0) fail(key, "must be >= 0, got " + node_[key].Scalar());
  return v;
}

void YamlFields::rejectUnknownKeys(const std::set<std::string>& allowed) const {
  std::string unknown;
  for (const auto& kv : node_) {
    // A key may be any YAML node ("{[a, b]: 1}"); only scalar keys can name a field.
    if (!kv.first.IsScalar())
      throw InputError(source_, prefix_.empty() ? std::string() : prefix_.substr(0, prefix_.size() - 1),
                       "a key that is not a plain name (line " + std::to_string(kv.first.Mark().line + 1) + ")");
    const std::string key = kv.first.Scalar();
    if (!allowed.count(key)) unknown += (unknown.empty() ? "" : ", ") + fieldName(key);
  }
  if (!unknown.empty()) throw InputError(source_, "", "unknown field(s): " + unknown);
}

}  // namespace kinonav
