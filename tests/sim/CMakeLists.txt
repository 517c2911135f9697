hoplab_gtest(sim_test
  SOURCES leg_world_test.cpp leg_sim_test.cpp physical_leg_test.cpp knee_torque_test.cpp legsim_step_model_test.cpp model_data_test.cpp
          terrain_contact_test.cpp slope_contact_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/leg_integrator.cpp
  DEPS hoplab_sim hoplab_analysis hoplab_plan Threads::Threads SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
