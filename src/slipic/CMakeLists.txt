hoplab_layer(slipic
  SOURCES slipic_params.cpp impact_compensation.cpp slipic_model.cpp
  DEPS hoplab_slip hoplab_leg)
