hoplab_layer(analysis
  SOURCES apex_map.cpp fixed_points.cpp periodic.cpp basin.cpp basin_search.cpp model_identity.cpp
          sweep.cpp sweep_cell.cpp sweep_stages.cpp stability_map.cpp periodic_scan.cpp least_squares.cpp stable_speed.cpp
          leg_targets.cpp leg_readouts.cpp leg_coordinates.cpp leg_fit.cpp leg_fit_table.cpp
          viability_grid.cpp state_action_map.cpp grid_rule.cpp viability_kernel.cpp
          viability_measure.cpp capture_sets.cpp terrain_robustness.cpp viability.cpp
          viability_trace.cpp viability_study.cpp
  DEPS hoplab_plan hoplab_sim hoplab_slipic hoplab_leg hoplab_model hoplab_engine hoplab_core Boost::headers
       Threads::Threads NLopt::nlopt)
