#pragma once
// Private to the render layer: the Cairo context behind render_detail::Context, and small
// drawing helpers shared by the canvases.

#include "kinonav/render/Color.h"
#include "kinonav/render/Drawable.h"

#include <cairo.h>

#include <string>

namespace kinonav::render_detail {

struct Context {
  cairo_t* cr = nullptr;
};

/// Font used for every label.
constexpr const char* kFontFamily = "DejaVu Sans";

inline void setColor(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

/// Horizontal anchor of a text label relative to its reference point.
enum class HAlign { Left, Center, Right };
enum class VAlign { Top, Middle, Baseline, Bottom };

/// Draws \p text at (x, y) in picture units with the given anchors; returns its advance width.
double drawLabel(cairo_t* cr, double x, double y, const std::string& text, double size, const Color& color,
                 HAlign h = HAlign::Left, VAlign v = VAlign::Baseline, bool bold = false);
/// Width of \p text at \p size (without drawing).
double labelWidth(const std::string& text, double size, bool bold = false);

/// "Nice" tick step (1, 2 or 5 times a power of ten) giving about \p targetTicks ticks over \p range.
double niceStep(double range, int targetTicks);
/// Tick label with just enough decimals for \p step.
std::string tickLabel(double value, double step);

}  // namespace kinonav::render_detail
