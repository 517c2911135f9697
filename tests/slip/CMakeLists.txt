hoplab_gtest(slip_test
  SOURCES placeholder_test.cpp
  DEPS hoplab_slip)
