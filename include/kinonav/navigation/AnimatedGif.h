#pragma once
/// \file
/// A small animated GIF (GIF89a) encoder for run animations, with no dependency beyond the
/// render layer's in-memory pictures: a fixed palette (6x6x6 colour cube + 40 greys),
/// nearest-colour quantisation, LZW compression, a looping
/// NETSCAPE2.0 block, and each frame stored as the rectangle that changed since the previous one.
/// White and black are exact; greys are within 3 levels.

#include "kinonav/render/Drawable.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kinonav {

class AnimatedGif {
public:
  /// The palette colour index nearest to (r, g, b).
  static std::uint8_t paletteIndex(std::uint8_t r, std::uint8_t g, std::uint8_t b);
  /// The 256 palette colours, r g b.
  static const std::vector<std::uint8_t>& palette();
  /// GIF's variable-width LZW of \p indices (8-bit symbols), packed LSB first, without sub-blocks.
  static std::vector<std::uint8_t> lzw(const std::vector<std::uint8_t>& indices);

  /// Appends a frame shown for \p delaySeconds (rounded to GIF's 1/100 s, at least 0.02 s). The
  /// first frame fixes the size; later frames of another size are an std::invalid_argument.
  void addFrame(const RgbImage& image, double delaySeconds);
  std::size_t frames() const { return frames_; }
  /// The whole file.
  const std::vector<std::uint8_t>& bytes() const { return out_; }
  /// Writes the file atomically (adds the trailer).
  void save(const std::string& path) const;

private:
  void header();
  int width_ = 0, height_ = 0;
  std::size_t frames_ = 0;
  std::vector<std::uint8_t> previous_;  ///< palette indices of the last frame
  std::vector<std::uint8_t> out_;
};

}  // namespace kinonav
