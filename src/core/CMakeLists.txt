hoplab_layer(core
  SOURCES errors.cpp interrupt.cpp trace.cpp units.cpp atomic_file.cpp csv.cpp terrain.cpp grid_roots.cpp
          progress_bar.cpp plot_script.cpp plot_render.cpp
  DEPS nlohmann_json::nlohmann_json Boost::headers)
