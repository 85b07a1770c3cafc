#pragma once
/// \file
/// Something that can be drawn into a rectangle of a picture (a map canvas, a plot panel, a
/// figure of both) and saved as PNG, SVG or PDF. Cairo stays inside src/render.

#include <cstdint>
#include <string>
#include <vector>

namespace kinonav {

namespace render_detail {
struct Context;  // the drawing context of a picture being rendered (defined in src/render)
}

/// Picture formats, chosen from the file extension.
enum class PictureFormat { Png, Svg, Pdf };

/// ".png", ".svg" or ".pdf" (any case); anything else is an InputError naming \p path.
PictureFormat pictureFormatFor(const std::string& path);

/// A drawable rectangle of width() x height() picture units (pixels in PNG, points in SVG/PDF).
class Drawable {
public:
  virtual ~Drawable() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  /// Draws with the top-left corner at the context's current origin. Used by the render layer.
  virtual void draw(render_detail::Context& context) const = 0;

  /// Writes the picture to \p path in the format of its extension, atomically (temporary file,
  /// then rename): the file is whole or absent. Throws InputError for an unknown extension and
  /// std::runtime_error naming the path when writing fails.
  void save(const std::string& path) const;
};

/// Same as drawable.save(path).
void savePicture(const Drawable& drawable, const std::string& path);

/// Pixels of a picture rendered in memory: 8-bit RGB, rows from the top, no padding.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes
};

/// Renders \p drawable on white paper into memory, as save() renders a PNG (for encoders of other
/// formats, such as animations).
RgbImage renderRgb(const Drawable& drawable);

}  // namespace kinonav
