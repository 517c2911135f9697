hoplab_layer(sim
  SOURCES sim_params.cpp ode_init.cpp terrain_contact.cpp leg_world.cpp stance_controller.cpp legsim_step_model.cpp
          flight_controller.cpp swing_trajectory.cpp actuators.cpp legsim_trace.cpp reference_track.cpp leg_sim.cpp knee_torque.cpp
  DEPS hoplab_slipic hoplab_leg hoplab_slip hoplab_model hoplab_core PkgConfig::ODE)
