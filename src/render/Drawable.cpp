#include "kinonav/render/Drawable.h"

#include "RenderContext.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <memory>
#include <stdexcept>

namespace kinonav {

namespace render_detail {

namespace {
void selectFont(cairo_t* cr, double size, bool bold) {
  // Cairo and fontconfig keep font caches for the life of the process; release them at exit (as
  // Cairo's own test suite does) so leak checkers (make test-asan) see only our allocations.
  static std::once_flag releaseAtExit;
  std::call_once(releaseAtExit, [] {
    std::atexit([] {
      cairo_debug_reset_static_data();
      FcFini();
    });
  });
  cairo_select_font_face(cr, kFontFamily, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}
}  // namespace

double drawLabel(cairo_t* cr, double x, double y, const std::string& text, double size, const Color& color, HAlign h,
                 VAlign v, bool bold) {
  cairo_save(cr);
  selectFont(cr, size, bold);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_font_extents_t fe;
  cairo_font_extents(cr, &fe);
  double dx = 0.0;
  if (h == HAlign::Center) dx = -te.x_advance / 2.0;
  if (h == HAlign::Right) dx = -te.x_advance;
  double dy = 0.0;
  if (v == VAlign::Top) dy = fe.ascent;
  if (v == VAlign::Middle) dy = (fe.ascent - fe.descent) / 2.0;
  if (v == VAlign::Bottom) dy = -fe.descent;
  setColor(cr, color);
  cairo_move_to(cr, x + dx, y + dy);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
  cairo_restore(cr);
  return te.x_advance;
}

double labelWidth(const std::string& text, double size, bool bold) {
  // A 1x1 scratch surface just for font metrics.
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(s);
  selectFont(cr, size, bold);
  cairo_text_extents_t te;
  cairo_text_extents(cr, text.c_str(), &te);
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return te.x_advance;
}

double niceStep(double range, int targetTicks) {
  if (!(range > 0.0) || !std::isfinite(range)) return 1.0;
  const double raw = range / std::max(1, targetTicks);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * mag;
}

std::string tickLabel(double value, double step) {
  int decimals = 0;
  if (step < 1.0) decimals = std::min(6, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  if (std::fabs(value) < step * 1e-6) value = 0.0;  // no "-0"
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace render_detail

PictureFormat pictureFormatFor(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  std::string ext = (dot == std::string::npos || (slash != std::string::npos && dot < slash)) ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".png") return PictureFormat::Png;
  if (ext == ".svg") return PictureFormat::Svg;
  if (ext == ".pdf") return PictureFormat::Pdf;
  throw InputError(path, "", "unsupported picture format '" + ext + "' (use .png, .svg or .pdf)");
}

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

void check(cairo_status_t status, const std::string& path) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(path + ": cannot write picture (" + cairo_status_to_string(status) + ")");
}

}  // namespace

void Drawable::save(const std::string& path) const {
  const PictureFormat format = pictureFormatFor(path);
  const int w = std::max(1, width()), h = std::max(1, height());
  AtomicFile file(path);
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface;
  switch (format) {
    case PictureFormat::Png: surface.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h)); break;
    case PictureFormat::Svg: surface.reset(cairo_svg_surface_create(file.tempPath().c_str(), w, h)); break;
    case PictureFormat::Pdf: surface.reset(cairo_pdf_surface_create(file.tempPath().c_str(), w, h)); break;
  }
  check(cairo_surface_status(surface.get()), path);
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);  // white paper
    cairo_paint(cr.get());
    render_detail::Context context{cr.get()};
    draw(context);
    check(cairo_status(cr.get()), path);
  }
  if (format == PictureFormat::Png) check(cairo_surface_write_to_png(surface.get(), file.tempPath().c_str()), path);
  cairo_surface_finish(surface.get());  // SVG and PDF are written out here
  check(cairo_surface_status(surface.get()), path);
  surface.reset();
  file.commit();
}

void savePicture(const Drawable& drawable, const std::string& path) { drawable.save(path); }

RgbImage renderRgb(const Drawable& drawable) {
  RgbImage image;
  image.width = std::max(1, drawable.width());
  image.height = std::max(1, drawable.height());
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height));
  check(cairo_surface_status(surface.get()), "in-memory picture");
  {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);  // white paper
    cairo_paint(cr.get());
    render_detail::Context context{cr.get()};
    drawable.draw(context);
    check(cairo_status(cr.get()), "in-memory picture");
  }
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  image.rgb.resize(static_cast<std::size_t>(image.width) * image.height * 3);
  for (int y = 0; y < image.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = row[x];  // xRGB in native endianness
      std::uint8_t* out = &image.rgb[(static_cast<std::size_t>(y) * image.width + x) * 3];
      out[0] = static_cast<std::uint8_t>((p >> 16) & 0xff);
      out[1] = static_cast<std::uint8_t>((p >> 8) & 0xff);
      out[2] = static_cast<std::uint8_t>(p & 0xff);
    }
  }
  return image;
}

}  // namespace kinonav
