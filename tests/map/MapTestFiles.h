#pragma once
// Test-only writers of map files, independent of the loaders they test: a minimal PNG encoder
// (stored deflate blocks, own CRC-32 and Adler-32), PGM writers, and ROS YAML text.

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace kinonav::test {

inline std::uint32_t crc32(const std::string& data) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (const unsigned char b : data) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
  }
  return c ^ 0xFFFFFFFFu;
}

inline void putBE32(std::string& s, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) s += static_cast<char>((v >> shift) & 0xFF);
}

inline std::string pngChunk(const std::string& type, const std::string& data) {
  std::string out;
  putBE32(out, static_cast<std::uint32_t>(data.size()));
  const std::string body = type + data;
  out += body;
  putBE32(out, crc32(body));
  return out;
}

/// zlib stream of stored (uncompressed) deflate blocks.
inline std::string zlibStored(const std::string& raw) {
  std::string out("\x78\x01", 2);
  std::size_t pos = 0;
  do {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    const bool last = pos + n == raw.size();
    out += static_cast<char>(last ? 1 : 0);
    out += static_cast<char>(n & 0xFF);
    out += static_cast<char>(n >> 8);
    out += static_cast<char>(~n & 0xFF);
    out += static_cast<char>((~n >> 8) & 0xFF);
    out += raw.substr(pos, n);
    pos += n;
  } while (pos < raw.size());
  std::uint32_t a = 1, b = 0;
  for (const unsigned char c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  putBE32(out, (b << 16) | a);
  return out;
}

/// PNG of \p samples (row-major, row 0 top, channels interleaved); colorType 0 gray, 2 RGB,
/// 3 palette (samples are indices into \p palette RGB triples, \p trns their alphas), 4 gray+alpha,
/// 6 RGBA; bitDepth 8 or 16.
inline std::string encodePng(int width, int height, int colorType, int bitDepth, const std::vector<int>& samples,
                             const std::vector<int>& palette = {}, const std::vector<int>& trns = {}) {
  const int channels = colorType == 0 ? 1 : colorType == 2 ? 3 : colorType == 3 ? 1 : colorType == 4 ? 2 : 4;
  std::string ihdr;
  putBE32(ihdr, static_cast<std::uint32_t>(width));
  putBE32(ihdr, static_cast<std::uint32_t>(height));
  ihdr += static_cast<char>(bitDepth);
  ihdr += static_cast<char>(colorType);
  ihdr += std::string(3, '\0');  // deflate, adaptive filtering, no interlace
  std::string raw;
  for (int y = 0; y < height; ++y) {
    raw += '\0';  // filter type None
    for (int i = 0; i < width * channels; ++i) {
      const int v = samples[static_cast<std::size_t>(y) * width * channels + i];
      if (bitDepth == 16) raw += static_cast<char>((v >> 8) & 0xFF);
      raw += static_cast<char>(v & 0xFF);
    }
  }
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png += pngChunk("IHDR", ihdr);
  if (colorType == 3) {
    std::string plte;
    for (const int v : palette) plte += static_cast<char>(v);
    png += pngChunk("PLTE", plte);
    if (!trns.empty()) {
      std::string t;
      for (const int v : trns) t += static_cast<char>(v);
      png += pngChunk("tRNS", t);
    }
  }
  png += pngChunk("IDAT", zlibStored(raw));
  png += pngChunk("IEND", "");
  return png;
}

/// Binary PGM with an optional comment line in the header.
inline std::string encodePgmP5(int width, int height, const std::vector<int>& gray, int maxval = 255,
                               const std::string& comment = "") {
  std::string s = "P5\n" + (comment.empty() ? "" : "# " + comment + "\n") + std::to_string(width) + " " +
                  std::to_string(height) + "\n" + std::to_string(maxval) + "\n";
  for (const int v : gray) s += static_cast<char>(v);
  return s;
}

inline std::string encodePgmP2(int width, int height, const std::vector<int>& gray, int maxval = 255) {
  std::string s = "P2\n# plain graymap\n" + std::to_string(width) + " " + std::to_string(height) + "\n# maxval next\n" +
                  std::to_string(maxval) + "\n";
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) s += std::to_string(gray[static_cast<std::size_t>(y) * width + x]) + " ";
    s += "\n";
  }
  return s;
}

/// ROS map_server YAML text.
inline std::string rosYaml(const std::string& image, double resolution = 0.05, const std::string& extra = "",
                           int negate = 0, double occupied = 0.65, double free = 0.196) {
  return "image: " + image + "\nresolution: " + std::to_string(resolution) +
         "\norigin: [1.5, -2.0, 0.0]\nnegate: " + std::to_string(negate) +
         "\noccupied_thresh: " + std::to_string(occupied) + "\nfree_thresh: " + std::to_string(free) + "\n" + extra;
}

}  // namespace kinonav::test
