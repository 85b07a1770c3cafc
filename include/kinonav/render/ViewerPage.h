#pragma once
/// \file
/// The self-contained HTML viewer of plans, runs and benchmarks: the page of viewer/view.html with
/// viewer.js and viewer.css inlined (embedded at build time) and the data as a JSON island
/// (<script type="application/json" id="kinonav-data">), so that view.html opens from disk with no
/// server and no network. The data's shape is documented in viewer/viewer.js.

#include <string>

namespace kinonav {

/// \p json with every '<', '>' and '&' written as a JSON \\u escape: the same JSON value, and no
/// "</script>" or "<!--" can end or change the island it is embedded in. (Outside strings valid
/// JSON has none of these characters.)
std::string escapeJsonForScript(const std::string& json);

/// The page with \p dataJson (a JSON object with at least "kind": "plan" | "run" | "benchmark")
/// embedded and \p title as the document's title (HTML-escaped).
std::string viewerPageHtml(const std::string& dataJson, const std::string& title);

/// Writes viewerPageHtml() to \p path whole or not at all.
void writeViewerPage(const std::string& path, const std::string& dataJson, const std::string& title);

}  // namespace kinonav
