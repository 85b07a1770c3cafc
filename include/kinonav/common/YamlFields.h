#pragma once
/// \file
/// Checked reading of YAML fields: every failure is an InputError naming the file and field.

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

namespace kinonav {

/// Loads a YAML file; a missing, unreadable, empty or malformed file is an InputError.
YAML::Node loadYamlFile(const std::string& path);

/// A YAML mapping together with where it came from ("file.yaml" and a key path "costmap.").
/// All getters validate presence, type and finiteness and name `source: field 'prefix.key'`.
class YamlFields {
public:
  YamlFields(YAML::Node node, std::string source, std::string prefix = "");

  bool has(const std::string& key) const;
  const YAML::Node& node() const { return node_; }
  const std::string& source() const { return source_; }
  /// Full dotted name of \p key, as used in messages.
  std::string fieldName(const std::string& key) const;

  double requireDouble(const std::string& key) const;
  double optionalDouble(const std::string& key, double fallback) const;
  int requireInt(const std::string& key) const;
  int optionalInt(const std::string& key, int fallback) const;
  bool optionalBool(const std::string& key, bool fallback) const;
  std::string requireString(const std::string& key) const;
  std::string optionalString(const std::string& key, const std::string& fallback) const;
  std::vector<double> requireDoubleList(const std::string& key, std::size_t minSize, std::size_t maxSize) const;
  /// A nested mapping (required).
  YamlFields child(const std::string& key) const;

  /// Numeric checks that throw InputError naming the field.
  double requirePositive(const std::string& key) const;      ///< > 0
  double requireNonNegative(const std::string& key) const;   ///< >= 0

  /// Throws InputError listing every key of the mapping not in \p allowed.
  void rejectUnknownKeys(const std::set<std::string>& allowed) const;

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

private:
  YAML::Node get(const std::string& key) const;
  YAML::Node node_;
  std::string source_;
  std::string prefix_;
};

/// Parses a number the way every kinonav file and flag does: the whole string, finite.
/// Returns false on junk, trailing characters, NaN or infinity.
bool parseFiniteDouble(const std::string& text, double& value);

}  // namespace kinonav
