#pragma once
/// \file
/// Non-throwing file-system queries for paths that come from the user. std::filesystem's plain
/// overloads throw filesystem_error for names the OS rejects (too long, embedded bytes the file
/// system refuses); a user's bad path is bad input, so callers turn `false` into an InputError
/// that names the field.

#include <filesystem>
#include <string>
#include <system_error>

namespace kinonav {

/// True when \p path names an existing regular file (false for any error, never throws).
inline bool isRegularFile(const std::filesystem::path& path) noexcept {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && !ec;
}

/// True when \p path names an existing directory (false for any error, never throws).
inline bool isDirectory(const std::filesystem::path& path) noexcept {
  std::error_code ec;
  return std::filesystem::is_directory(path, ec) && !ec;
}

/// True when something exists at \p path (false for any error, never throws).
inline bool pathExists(const std::filesystem::path& path) noexcept {
  std::error_code ec;
  return std::filesystem::exists(path, ec) && !ec;
}

}  // namespace kinonav
