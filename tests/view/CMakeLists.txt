hoplab_gtest(view_test
  SOURCES plot_test.cpp animation_test.cpp scene_test.cpp gif_test.cpp map_viewer_test.cpp
          view_support.cpp
  DEPS hoplab_view hoplab_sim hoplab_slip)
