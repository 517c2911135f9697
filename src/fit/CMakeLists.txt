# The leg fit: bounded least squares (NLopt), the paper's targets and their read-outs for a leg
# (SLIPic, the planner, the ODE leg and the fixed points of analysis/).
hoplab_layer(fit
  SOURCES least_squares.cpp leg_targets.cpp leg_readouts.cpp leg_coordinates.cpp leg_fit.cpp
          leg_fit_table.cpp
  DEPS hoplab_analysis hoplab_plan hoplab_sim hoplab_slipic hoplab_leg hoplab_model hoplab_core
       NLopt::nlopt)
