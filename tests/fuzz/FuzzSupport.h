#pragma once
// Shared by the file-parser fuzz targets: the property every target checks is "the parser either
// returns a valid object or throws kinonav::InputError"; any other exception, a crash or UB is a bug.

#include "kinonav/common/InputError.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace kinonav::fuzz {

/// A per-process scratch folder (created once, removed at exit) for parsers that take a path.
/// The path lives in a plain char array so the exit handler never sees a destroyed string.
inline const std::string& scratchDir() {
  static char removeAtExit[512] = {0};
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() / ("kinonav-fuzz-" + std::to_string(::getpid()))).string();
    std::filesystem::create_directories(d);
    std::snprintf(removeAtExit, sizeof removeAtExit, "%s", d.c_str());
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(removeAtExit, ec);
    });
    return d;
  }();
  return dir;
}

/// Writes \p size bytes to scratchDir()/name (the same file every run) and returns its path.
inline std::string writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratchDir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

[[noreturn]] inline void bug(const std::string& what) {
  std::fprintf(stderr, "fuzz: property violated: %s\n", what.c_str());
  std::abort();
}

inline void requireFinite(double v, const char* what) {
  if (!std::isfinite(v)) bug(std::string(what) + " is not finite");
}

/// Runs \p parse: an InputError is an accepted answer; any other exception aborts (a bug).
template <class F>
void acceptOnlyInputError(F&& parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    bug(std::string("exception that is not an InputError: ") + e.what());
  } catch (...) {
    bug("non-std exception");
  }
}

}  // namespace kinonav::fuzz
