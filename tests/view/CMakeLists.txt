hoplab_gtest(view_test
  SOURCES plot_test.cpp
  DEPS hoplab_view)
