#pragma once
// The HTML viewer's script and style (src/view/viewer.js, viewer.css), embedded at build time.
namespace hoplab::detail {
extern const char* const kViewerScript;
extern const char* const kViewerStyle;
}  // namespace hoplab::detail
