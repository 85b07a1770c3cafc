// Chooses the image decoder by the file's magic bytes, not its extension.

#include "RasterImage.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kinonav::detail {

RasterImage readRasterImage(const std::string& path) {
  if (!pathExists(path)) throw InputError(path, "", "image file does not exist");
  if (isDirectory(path)) throw InputError(path, "", "is a directory, not an image file");
  requireFileSizeWithin(path, InputLimits::current().max_file_bytes, "KINONAV_MAX_FILE_BYTES");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open image file");
  char head[8] = {0};
  in.read(head, 8);
  const std::streamsize got = in.gcount();
  if (got == 0) throw InputError(path, "", "image file is empty");
  static const unsigned char pngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (got == 8 && std::equal(head, head + 8, reinterpret_cast<const char*>(pngSignature))) return readPng(path);
  if (head[0] == 'P') {
    in.seekg(0);
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return decodePgm(buffer.str(), path);
  }
  throw InputError(path, "", "unsupported image format (expected a PGM 'P5'/'P2' or a PNG file)");
}

}  // namespace kinonav::detail
