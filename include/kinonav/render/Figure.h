#pragma once
/// \file
/// Several drawables stacked into one picture: rows from top to bottom, items in a row from left
/// to right (top-aligned), e.g. a map with the plan above speed and yaw-rate panels.

#include "kinonav/render/Drawable.h"

#include <memory>
#include <string>
#include <vector>

namespace kinonav {

class Figure : public Drawable {
public:
  explicit Figure(std::string title = "", int spacing = 12);

  /// Appends a row; the items are shared, so the figure stays valid however the caller's copies live.
  Figure& addRow(std::vector<std::shared_ptr<const Drawable>> items);
  std::size_t rows() const { return rows_.size(); }

  int width() const override;
  int height() const override;
  void draw(render_detail::Context& context) const override;

private:
  int titleHeight() const;
  std::string title_;
  int spacing_;
  std::vector<std::vector<std::shared_ptr<const Drawable>>> rows_;
};

}  // namespace kinonav
