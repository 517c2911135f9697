hoplab_gtest(slipic_test
  SOURCES impact_compensation_test.cpp slipic_model_test.cpp analysis_test.cpp fig2_test.cpp
  DEPS hoplab_slipic hoplab_analysis)
