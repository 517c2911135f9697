hoplab_layer(model
  SOURCES step_model.cpp foothold.cpp trajectory.cpp
  DEPS hoplab_core)
