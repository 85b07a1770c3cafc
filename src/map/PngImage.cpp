// PNG decoding through libpng's low-level API.
//
// libpng reports errors by longjmp. Everything that must survive a jump lives in a heap-allocated
// PngReader created before setjmp, and the jump target only throws, so no destructor is skipped
// and no automatic variable changed after setjmp is read afterwards.

#include "RasterImage.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/InputLimits.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace kinonav::detail {

namespace {

struct PngReader {
  std::FILE* file = nullptr;
  png_structp png = nullptr;
  png_infop info = nullptr;
  char message[256] = {0};
  RasterImage image;
  std::vector<png_bytep> rows;
  std::vector<png_byte> raw;

  ~PngReader() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    if (file) std::fclose(file);
  }
};

void onPngError(png_structp png, png_const_charp msg) {
  auto* reader = static_cast<PngReader*>(png_get_error_ptr(png));
  std::snprintf(reader->message, sizeof(reader->message), "%s", msg ? msg : "unknown libpng error");
  longjmp(png_jmpbuf(png), 1);
}

void onPngWarning(png_structp, png_const_charp) {}  // ancillary-chunk complaints do not change pixels

}  // namespace

RasterImage readPng(const std::string& path) {
  auto reader = std::make_unique<PngReader>();
  reader->file = std::fopen(path.c_str(), "rb");
  if (!reader->file) throw InputError(path, "", "cannot open image file");
  png_byte signature[8];
  if (std::fread(signature, 1, 8, reader->file) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw InputError(path, "", "PNG signature: not a PNG file");
  reader->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, reader.get(), onPngError, onPngWarning);
  if (!reader->png) throw InputError(path, "", "PNG: cannot initialise libpng");
  reader->info = png_create_info_struct(reader->png);
  if (!reader->info) throw InputError(path, "", "PNG: cannot initialise libpng");

  PngReader* r = reader.get();
  if (setjmp(png_jmpbuf(r->png))) {
    const std::string what = r->message;
    // libpng says "Read Error" when the file ends early.
    throw InputError(path, "", what == "Read Error" ? "PNG: file is truncated (libpng: Read Error)" : "PNG: " + what);
  }

  png_init_io(r->png, r->file);
  png_set_sig_bytes(r->png, 8);
  png_set_user_limits(r->png, 1000000, 1000000);
  png_read_info(r->png, r->info);

  const png_uint_32 width = png_get_image_width(r->png, r->info);
  const png_uint_32 height = png_get_image_height(r->png, r->info);
  const int colorType = png_get_color_type(r->png, r->info);
  const int bitDepth = png_get_bit_depth(r->png, r->info);
  if (const std::string problem = mapCellBudgetProblem(width, height, "PNG: image"); !problem.empty())
    throw InputError(path, "", problem);
  // Normalise to 8 or 16 bits per sample, gray / gray+alpha / RGB / RGBA; keep 16-bit precision.
  if (colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(r->png);
  if (colorType == PNG_COLOR_TYPE_GRAY && bitDepth < 8) png_set_expand_gray_1_2_4_to_8(r->png);
  if (png_get_valid(r->png, r->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(r->png);
  png_set_interlace_handling(r->png);
  png_read_update_info(r->png, r->info);

  const int channels = png_get_channels(r->png, r->info);
  const int depth = png_get_bit_depth(r->png, r->info);
  const std::size_t rowBytes = png_get_rowbytes(r->png, r->info);
  if (channels < 1 || channels > 4 || (depth != 8 && depth != 16))
    throw InputError(path, "", "PNG: unsupported layout (" + std::to_string(channels) + " channels of " +
                                   std::to_string(depth) + " bits)");
  r->raw.resize(rowBytes * height);
  r->rows.resize(height);
  for (png_uint_32 y = 0; y < height; ++y) r->rows[y] = r->raw.data() + y * rowBytes;
  png_read_image(r->png, r->rows.data());
  png_read_end(r->png, nullptr);

  RasterImage& img = r->image;
  img.width = static_cast<int>(width);
  img.height = static_cast<int>(height);
  img.channels = channels;
  img.maxval = depth == 16 ? 65535u : 255u;
  const std::size_t samplesPerRow = static_cast<std::size_t>(width) * channels;
  img.samples.resize(samplesPerRow * height);
  for (png_uint_32 y = 0; y < height; ++y) {
    const png_byte* row = r->rows[y];
    std::uint16_t* out = &img.samples[y * samplesPerRow];
    if (depth == 8) {
      for (std::size_t i = 0; i < samplesPerRow; ++i) out[i] = row[i];
    } else {  // PNG stores 16-bit samples big-endian
      for (std::size_t i = 0; i < samplesPerRow; ++i)
        out[i] = static_cast<std::uint16_t>((row[2 * i] << 8) | row[2 * i + 1]);
    }
  }
  return std::move(img);
}

}  // namespace kinonav::detail
