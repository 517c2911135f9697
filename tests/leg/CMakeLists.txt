hoplab_gtest(leg_test
  SOURCES params_test.cpp kinematics_test.cpp dynamics_test.cpp operational_space_test.cpp
          inverse_kinematics_test.cpp impact_test.cpp integrator_test.cpp
          input_bounds_test.cpp
          ${PROJECT_SOURCE_DIR}/tests/support/leg_integrator.cpp
  DEPS hoplab_leg SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
