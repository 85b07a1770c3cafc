#pragma once
// Helpers shared by the test executables.

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace kinonav::test {

/// Absolute path of a file in the source tree.
std::string sourcePath(const std::string& relative);
/// ../shared/maps beside the project, or "" when that folder is absent.
std::string sharedMapsDir();
/// A fresh directory under the build tree, removed when the object dies.
class TempDir {
public:
  explicit TempDir(const std::string& tag = "t");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  /// Writes \p content into file \p name and returns its path.
  std::string write(const std::string& name, const std::string& content) const;

private:
  std::string path_;
};

/// The message of the kinonav::InputError \p f throws; "not an InputError: ..." for another
/// exception, "no exception" when it returns.
std::string inputErrorMessage(const std::function<void()>& f);

}  // namespace kinonav::test

/// \p text contains \p part (printing \p text otherwise).
#ifndef EXPECT_CONTAINS
#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)
#endif

/// Skips the current test with a clear message when ../shared/maps is absent.
#define KINONAV_REQUIRE_SHARED_MAPS()                                                          \
  do {                                                                                        \
    if (::kinonav::test::sharedMapsDir().empty())                                             \
      GTEST_SKIP() << "../shared/maps not found beside the project: real-map test skipped";   \
  } while (0)
