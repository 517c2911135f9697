hoplab_layer(analysis
  SOURCES apex_map.cpp fixed_points.cpp periodic.cpp basin.cpp basin_search.cpp model_identity.cpp
          sweep.cpp sweep_cell.cpp sweep_stages.cpp stability_map.cpp periodic_scan.cpp stable_speed.cpp
          viability_grid.cpp state_action_map.cpp grid_rule.cpp viability_kernel.cpp
          viability_measure.cpp capture_sets.cpp terrain_robustness.cpp viability.cpp
          viability_trace.cpp viability_study.cpp
  DEPS hoplab_model hoplab_engine hoplab_core Boost::headers Threads::Threads)
