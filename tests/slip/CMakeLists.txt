hoplab_gtest(slip_test
  SOURCES slip_model_test.cpp trajectory_test.cpp analysis_test.cpp
  DEPS hoplab_slip)
