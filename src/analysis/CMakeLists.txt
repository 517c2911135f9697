hoplab_layer(analysis
  SOURCES apex_map.cpp fixed_points.cpp periodic.cpp basin.cpp basin_search.cpp cell_codec.cpp checkpoint.cpp
          study_state.cpp cell_pool.cpp distributed_study.cpp cell_engine.cpp study_identity.cpp
          sweep.cpp sweep_cell.cpp stability_map.cpp periodic_scan.cpp stable_speed.cpp
          viability_grid.cpp state_action_map.cpp grid_rule.cpp viability_kernel.cpp
          viability_measure.cpp capture_sets.cpp terrain_robustness.cpp viability.cpp
          viability_trace.cpp viability_study.cpp
  DEPS hoplab_model hoplab_core Boost::headers Threads::Threads)
