hoplab_gtest(view_test
  SOURCES plot_test.cpp animation_test.cpp scene_test.cpp gif_test.cpp map_viewer_test.cpp
          view_support.cpp
  DEPS hoplab_view hoplab_sim hoplab_slip)

# The viewers in headless Chromium (Debian chromium), screenshots decoded with libpng; the
# screenshots stay in build/out/view/.
find_package(PNG REQUIRED)
hoplab_gtest(browser_test
  SOURCES browser_test.cpp headless_chromium.cpp view_support.cpp
  DEPS hoplab_view hoplab_sim hoplab_slip PNG::PNG)
target_compile_definitions(browser_test PRIVATE HOPLAB_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/out/view")
