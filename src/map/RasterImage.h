#pragma once
// Private to the map layer: a decoded raster image (PGM or PNG) before map_server's thresholds
// turn it into occupancy. Samples keep the file's precision (maxval 255 or 65535 for PNG, the
// header's maxval for PGM) so shades are computed exactly as map_server does.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace kinonav::detail {

struct RasterImage {
  int width = 0;
  int height = 0;
  int channels = 1;           ///< 1 gray, 2 gray+alpha, 3 RGB, 4 RGBA
  std::uint32_t maxval = 255; ///< value of a full-intensity sample (also of an opaque alpha)
  /// Row-major, row 0 is the TOP of the picture, channels interleaved.
  std::vector<std::uint16_t> samples;

  bool hasAlpha() const { return channels == 2 || channels == 4; }
  const std::uint16_t* pixel(int col, int row) const {
    return &samples[(static_cast<std::size_t>(row) * width + col) * channels];
  }
};

/// PGM, binary (P5) or plain (P2), maxval <= 255, '#' comments anywhere in the header.
/// Throws InputError naming \p path and the header item or pixel at fault.
RasterImage decodePgm(const std::string& bytes, const std::string& path);
/// PNG through libpng: gray, gray+alpha, RGB, RGBA, palette (expanded), 1-16 bits.
RasterImage readPng(const std::string& path);
/// Reads \p path and decodes it by its magic bytes (PGM P5/P2 or PNG).
RasterImage readRasterImage(const std::string& path);

/// Binary PGM (P5, maxval 255) of an 8-bit gray picture, rows top first.
std::string encodePgm(int width, int height, const std::vector<std::uint8_t>& gray, const std::string& comment);

}  // namespace kinonav::detail
