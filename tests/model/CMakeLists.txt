hoplab_gtest(model_test
  SOURCES trajectory_test.cpp foothold_test.cpp
  DEPS hoplab_model hoplab_slip)
