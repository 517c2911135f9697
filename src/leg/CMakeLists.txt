hoplab_layer(leg
  SOURCES params.cpp kinematics.cpp dynamics.cpp operational_space.cpp inverse_kinematics.cpp
          impact.cpp integrator.cpp presets.cpp
  DEPS hoplab_core Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
       SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
