hoplab_gtest(cli_test
  SOURCES cli_test.cpp batch_test.cpp repl_test.cpp repl_api_test.cpp interrupt_test.cpp
          command_line_test.cpp study_test.cpp process.cpp
  DEPS hoplab_core hoplab_cli_args)
target_compile_definitions(cli_test PRIVATE HOPLAB_EXE="$<TARGET_FILE:hoplab>"
                                            HOPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test hoplab)
if(HOPLAB_MPI AND MPIEXEC_EXECUTABLE)  # the MPI tests run hoplab under mpirun
  target_compile_definitions(cli_test PRIVATE HOPLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# Every example and every figure script runs as a test, the way a user (or scripts/reproduce)
# runs it; the figure scripts assert the paper's claims.
file(GLOB example_scripts CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.lua
                                           ${PROJECT_SOURCE_DIR}/scripts/*.lua)
foreach(script ${example_scripts})
  get_filename_component(name ${script} NAME_WE)
  get_filename_component(folder ${script} DIRECTORY)
  get_filename_component(folder ${folder} NAME)
  add_test(NAME ${folder}.${name}
           COMMAND hoplab run ${script} --out ${PROJECT_BINARY_DIR}/example-out/${name}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
