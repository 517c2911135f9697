hoplab_gtest(engine_test
  SOURCES byte_codec_test.cpp cell_engine_test.cpp staged_study_test.cpp checkpoint_test.cpp cell_pool_test.cpp
  DEPS hoplab_engine)
target_include_directories(engine_test PRIVATE ${PROJECT_SOURCE_DIR}/src/engine)
