# Writes OUT, a C++ file holding the viewer's script (JS) and style (CSS) as string literals,
# so the HTML viewer needs no file besides the executable.
file(READ ${JS} script)
file(READ ${CSS} style)
file(WRITE ${OUT}.tmp
  "// Generated from src/view/viewer.js and viewer.css by embed_assets.cmake.\n"
  "#include \"viewer_assets.hpp\"\n"
  "namespace hoplab::detail {\n"
  "const char* const kViewerScript = R\"hoplab_js(${script})hoplab_js\";\n"
  "const char* const kViewerStyle = R\"hoplab_css(${style})hoplab_css\";\n"
  "}  // namespace hoplab::detail\n")
file(RENAME ${OUT}.tmp ${OUT})
