#pragma once
/// \file
/// Output files are written whole or not at all: into a temporary file beside the target, then
/// renamed over it. A failure (or an exception before commit()) leaves no partial file behind.

#include <string>

namespace kinonav {

class AtomicFile {
public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  ///< Removes the temporary file unless commit() succeeded.
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write (same directory as the target, so rename is atomic).
  const std::string& tempPath() const { return temp_; }
  const std::string& path() const { return path_; }
  /// Renames the temporary file onto the target; throws std::runtime_error on failure.
  void commit();

private:
  std::string path_;
  std::string temp_;
  bool committed_ = false;
};

/// Writes \p content to \p path atomically; throws std::runtime_error naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Creates \p dir (and parents) if missing; throws std::runtime_error naming it on failure.
void ensureDirectory(const std::string& dir);

}  // namespace kinonav
