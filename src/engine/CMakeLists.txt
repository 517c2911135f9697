hoplab_layer(engine
  SOURCES byte_codec.cpp cell_codec.cpp messages.cpp checkpoint.cpp study_identity.cpp study_state.cpp cell_pool.cpp
          distributed_study.cpp cell_engine.cpp mpi.cpp
  DEPS hoplab_core nlohmann_json::nlohmann_json Boost::headers Threads::Threads)
if(HOPLAB_MPI)
  set_source_files_properties(mpi.cpp PROPERTIES COMPILE_DEFINITIONS HOPLAB_WITH_MPI=1)
  target_link_libraries(hoplab_engine PRIVATE MPI::MPI_CXX)
endif()
