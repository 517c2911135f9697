hoplab_gtest(plan_test
  SOURCES polyline_terrain_test.cpp terrain_csv_test.cpp commands_test.cpp deadbeat_test.cpp
          planned_leg_test.cpp
  DEPS hoplab_plan hoplab_sim hoplab_slip hoplab_slipic hoplab_analysis)
