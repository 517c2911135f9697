hoplab_gtest(view_test
  SOURCES plot_test.cpp plot_image_test.cpp plot_compare_test.cpp plot_safety_test.cpp animation_test.cpp scene_test.cpp
          gif_test.cpp mp4_test.cpp map_viewer_test.cpp
          view_support.cpp
  DEPS hoplab_view hoplab_sim hoplab_slip)

# The viewers in headless Chromium (Debian chromium), screenshots decoded with libpng; the
# screenshots stay in build/out/view/. One ctest test runs the whole suite, so the browser
# starts once.
find_package(PNG REQUIRED)
add_executable(browser_test browser_test.cpp headless_chromium.cpp view_support.cpp)
target_compile_options(browser_test PRIVATE ${HOPLAB_WARNINGS})
target_include_directories(browser_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(browser_test PRIVATE hoplab_view hoplab_sim hoplab_slip PNG::PNG
                                           GTest::gtest_main)
target_compile_definitions(browser_test PRIVATE
                           HOPLAB_TEST_OUT_DIR="${PROJECT_BINARY_DIR}/out/view")
add_test(NAME view.browser COMMAND browser_test)
