hoplab_layer(core
  SOURCES errors.cpp interrupt.cpp trace.cpp units.cpp atomic_file.cpp signal_cleanup.cpp csv.cpp csv_format.cpp terrain.cpp raised_terrain.cpp
          polyline_terrain.cpp random_terrain.cpp terrain_csv.cpp gapped_terrain.cpp
          shaped_terrain.cpp mixed_terrain.cpp
          grid_roots.cpp memory.cpp rule.cpp quantity_rules.cpp suggestion.cpp
  DEPS nlohmann_json::nlohmann_json Boost::headers)
