hoplab_layer(core
  SOURCES errors.cpp interrupt.cpp trace.cpp units.cpp atomic_file.cpp signal_cleanup.cpp csv.cpp csv_format.cpp terrain.cpp raised_terrain.cpp
          polyline_terrain.cpp random_terrain.cpp terrain_csv.cpp
          grid_roots.cpp mpi.cpp
  DEPS nlohmann_json::nlohmann_json Boost::headers)
if(HOPLAB_MPI)
  set_source_files_properties(mpi.cpp PROPERTIES COMPILE_DEFINITIONS HOPLAB_WITH_MPI=1)
  target_link_libraries(hoplab_core PRIVATE MPI::MPI_CXX)
endif()
