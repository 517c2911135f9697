hoplab_layer(model
  SOURCES step_model.cpp trajectory.cpp
  DEPS hoplab_core)
