hoplab_gtest(slip_test
  SOURCES slip_model_test.cpp terrain_rules_test.cpp ground_kinds_test.cpp
  DEPS hoplab_slip hoplab_plan)
