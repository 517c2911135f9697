# Fuzz targets (README "Fuzzing"). With HOPLAB_FUZZ=ON (clang) each is a libFuzzer executable
# under ASan+UBSan: fuzz_lua, fuzz_callbacks, fuzz_terrain_csv, fuzz_cli, fuzz_journal (scripts/fuzz
# runs them). In every other build the same entry points get a small driver, and ctest replays the
# seeds and the inputs of fixed crashes through them (fuzz.*.replay).
set(HOPLAB_FUZZ_TARGETS lua callbacks terrain_csv cli journal)
set(fuzz_lua_DEPS hoplab_lua)
set(fuzz_lua_SOURCES lua_sandbox.cpp)
set(fuzz_callbacks_DEPS hoplab_lua)
set(fuzz_callbacks_SOURCES lua_sandbox.cpp)
set(fuzz_terrain_csv_DEPS hoplab_core)
set(fuzz_cli_DEPS hoplab_cli_args)
set(fuzz_journal_DEPS hoplab_engine)

foreach(target ${HOPLAB_FUZZ_TARGETS})
  if(HOPLAB_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp ${fuzz_${target}_SOURCES})
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp ${fuzz_${target}_SOURCES} replay_main.cpp)
    add_test(NAME fuzz.${target}.replay
             COMMAND fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${target}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  endif()
  target_compile_options(fuzz_${target} PRIVATE ${HOPLAB_WARNINGS})
  target_link_libraries(fuzz_${target} PRIVATE ${fuzz_${target}_DEPS})
endforeach()
