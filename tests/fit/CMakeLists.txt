hoplab_gtest(fit_test
  SOURCES least_squares_test.cpp leg_readouts_test.cpp leg_fit_test.cpp
  DEPS hoplab_fit hoplab_slip hoplab_slipic)
