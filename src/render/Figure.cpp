#include "kinonav/render/Figure.h"

#include "RenderContext.h"

#include <algorithm>
#include <stdexcept>

namespace kinonav {

Figure::Figure(std::string title, int spacing) : title_(std::move(title)), spacing_(std::max(0, spacing)) {}

Figure& Figure::addRow(std::vector<std::shared_ptr<const Drawable>> items) {
  for (const auto& item : items)
    if (!item) throw std::invalid_argument("Figure::addRow: null drawable");
  rows_.push_back(std::move(items));
  return *this;
}

int Figure::titleHeight() const { return title_.empty() ? 0 : 30; }

int Figure::width() const {
  int w = 0;
  for (const auto& row : rows_) {
    int rw = 0;
    for (const auto& item : row) rw += item->width() + spacing_;
    w = std::max(w, rw - (row.empty() ? 0 : spacing_));
  }
  return std::max(1, w);
}

int Figure::height() const {
  int h = titleHeight();
  for (const auto& row : rows_) {
    int rh = 0;
    for (const auto& item : row) rh = std::max(rh, item->height());
    h += rh + spacing_;
  }
  return std::max(1, h - (rows_.empty() ? 0 : spacing_));
}

void Figure::draw(render_detail::Context& context) const {
  cairo_t* cr = context.cr;
  if (!title_.empty())
    render_detail::drawLabel(cr, width() / 2.0, titleHeight() / 2.0, title_, 16.0, colors::kBlack,
                             render_detail::HAlign::Center, render_detail::VAlign::Middle, true);
  double y = titleHeight();
  for (const auto& row : rows_) {
    double x = 0.0;
    int rh = 0;
    for (const auto& item : row) {
      cairo_save(cr);
      cairo_translate(cr, x, y);
      cairo_rectangle(cr, 0, 0, item->width(), item->height());
      cairo_clip(cr);
      item->draw(context);
      cairo_restore(cr);
      x += item->width() + spacing_;
      rh = std::max(rh, item->height());
    }
    y += rh + spacing_;
  }
}

}  // namespace kinonav
