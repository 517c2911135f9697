hoplab_layer(leg
  SOURCES params.cpp kinematics.cpp dynamics.cpp operational_space.cpp inverse_kinematics.cpp
          impact.cpp
  DEPS hoplab_core Eigen3::Eigen)
