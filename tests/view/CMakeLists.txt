hoplab_gtest(view_test
  SOURCES plot_test.cpp plot_compare_test.cpp plot_safety_test.cpp
  DEPS hoplab_view)
