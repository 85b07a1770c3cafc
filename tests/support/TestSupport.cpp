#include "TestSupport.h"

#include "kinonav/common/InputError.h"

#include <atomic>
#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace kinonav::test {

std::string sourcePath(const std::string& relative) { return std::string(KINONAV_SOURCE_DIR) + "/" + relative; }

std::string sharedMapsDir() {
  const std::string dir = KINONAV_SHARED_MAPS_DIR;
  return std::filesystem::is_directory(dir) ? dir : std::string();
}

TempDir::TempDir(const std::string& tag) {
  static std::atomic<int> counter{0};
  path_ = std::string(KINONAV_BINARY_DIR) + "/test-tmp/" + tag + "-" + std::to_string(::getpid()) + "-" +
          std::to_string(counter++);
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, const std::string& content) const {
  const std::string p = file(name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

std::string inputErrorMessage(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not an InputError: ") + e.what();
  }
  return "no exception";
}

}  // namespace kinonav::test
