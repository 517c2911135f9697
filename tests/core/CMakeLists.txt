hoplab_gtest(core_test
  SOURCES trace_test.cpp csv_test.cpp concurrent_writers_test.cpp csv_format_test.cpp signal_cleanup_test.cpp grid_roots_test.cpp terrain_test.cpp raised_terrain_test.cpp errors_test.cpp parameter_table_test.cpp suggestion_test.cpp
          polyline_terrain_test.cpp terrain_csv_test.cpp ground_kinds_test.cpp
  DEPS hoplab_core)
