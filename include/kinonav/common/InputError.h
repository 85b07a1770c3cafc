#pragma once
/// \file
/// Errors for bad user input (files, fields, command-line values).

#include <stdexcept>
#include <string>

namespace kinonav {

/// Bad input: a file, a field in it, or a command-line value. The message always names where
/// the problem is ("robots/x.yaml: field 'max_vel_x': must be > 0, got -1"). The CLI maps it to
/// exit code 2.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  /// "<source>: field '<field>': <problem>"; \p field may be empty for file-level problems.
  InputError(const std::string& source, const std::string& field, const std::string& problem);

  const std::string& source() const noexcept { return source_; }
  const std::string& field() const noexcept { return field_; }

private:
  std::string source_;
  std::string field_;
};

/// Input is valid but the problem has no solution (start in collision, goal unreachable, ...).
/// The CLI maps it to exit code 3.
class NoSolutionError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

}  // namespace kinonav
