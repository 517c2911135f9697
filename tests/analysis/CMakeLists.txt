hoplab_gtest(analysis_test
  SOURCES return_map_test.cpp sweep_test.cpp
          stable_speed_test.cpp
          grid_rule_test.cpp viability_kernel_test.cpp viability_sets_test.cpp
          viability_study_test.cpp
  DEPS hoplab_analysis hoplab_slip hoplab_slipic)
