hoplab_gtest(sim_test
  SOURCES leg_world_test.cpp leg_sim_test.cpp knee_torque_test.cpp legsim_step_model_test.cpp
  DEPS hoplab_sim hoplab_analysis)
