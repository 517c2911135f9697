hoplab_gtest(plan_test
  SOURCES commands_test.cpp deadbeat_test.cpp horizon_test.cpp terrain_knowledge_test.cpp
          planned_leg_test.cpp
  DEPS hoplab_plan hoplab_sim hoplab_slip hoplab_slipic hoplab_analysis)
