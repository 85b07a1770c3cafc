#include "kinonav/render/ViewerPage.h"

#include "kinonav/common/AtomicFile.h"

#include <stdexcept>

namespace kinonav {

// viewer/view.html, viewer.js and viewer.css, embedded by cmake/EmbedViewer.cmake.
namespace viewer_asset {
extern const std::string view_html;
extern const std::string viewer_js;
extern const std::string viewer_css;
}  // namespace viewer_asset

namespace {

std::string htmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Replaces the one placeholder \p key of the template; a template without it is a build error
/// of the viewer's files, reported as such.
void fill(std::string& page, const std::string& key, const std::string& value) {
  const auto at = page.find(key);
  if (at == std::string::npos) throw std::logic_error("viewer/view.html has no placeholder " + key);
  page.replace(at, key.size(), value);
}

/// Inline script and style must not contain their own end tag.
std::string guardEndTag(const std::string& text, const std::string& endTag) {
  if (text.find(endTag) != std::string::npos)
    throw std::logic_error("viewer asset contains '" + endTag + "', which would end its element");
  return text;
}

}  // namespace

std::string escapeJsonForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    switch (c) {
      case '<': out += "\\u003c"; break;
      case '>': out += "\\u003e"; break;
      case '&': out += "\\u0026"; break;
      default: out += c;
    }
  }
  return out;
}

std::string viewerPageHtml(const std::string& dataJson, const std::string& title) {
  std::string page = viewer_asset::view_html;
  // Data last: the placeholders are found in the template before any data could contain them.
  fill(page, "{{TITLE}}", htmlEscape(title));
  fill(page, "{{STYLE}}", guardEndTag(viewer_asset::viewer_css, "</style"));
  const auto dataAt = page.find("{{DATA}}");
  const auto scriptAt = page.find("{{SCRIPT}}");
  if (dataAt == std::string::npos || scriptAt == std::string::npos || scriptAt < dataAt)
    throw std::logic_error("viewer/view.html needs {{DATA}} before {{SCRIPT}}");
  page.replace(scriptAt, 10, guardEndTag(viewer_asset::viewer_js, "</script"));
  page.replace(dataAt, 8, escapeJsonForScript(dataJson));
  return page;
}

void writeViewerPage(const std::string& path, const std::string& dataJson, const std::string& title) {
  writeFileAtomically(path, viewerPageHtml(dataJson, title));
}

}  // namespace kinonav
