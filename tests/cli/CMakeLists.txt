hoplab_gtest(cli_test
  SOURCES cli_test.cpp batch_test.cpp repl_test.cpp repl_api_test.cpp interrupt_test.cpp
          readme_test.cpp command_line_test.cpp study_test.cpp child_signal_test.cpp sandbox_test.cpp
          memory_limit_test.cpp
          process.cpp
  DEPS hoplab_core hoplab_cli_args)
target_compile_definitions(cli_test PRIVATE HOPLAB_EXE="$<TARGET_FILE:hoplab>"
                                            HOPLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test hoplab)
# The REPL's parts in-process: tab completion and the printed form of values.
hoplab_gtest(repl_parts_test
  SOURCES completion_test.cpp pretty_test.cpp
  DEPS hoplab_cli_repl)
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
  # The figure scripts assert the paper's claims on legs fitted to the paper's read-outs
  # (scripts/fit_leg.lua): regression checks that the fit still reproduces them, not an
  # independent validation (the unit tests compare with analytic limits, conservation laws,
  # finite differences and a second integrator).
  if(name MATCHES "^(fig[0-9]|fit_leg|rough_terrain|viability|legsim_numerics)")
    set_tests_properties(${folder}.${name} PROPERTIES LABELS "paper-regression")
  else()
    set_tests_properties(${folder}.${name} PROPERTIES LABELS "example")
  endif()
endforeach()

# Fig. 3a on the ODE leg off its default cell: a k sweep over two alphas writes one panel per
# alpha (coarse basins, so that it stays quick), and a grid without a stable cell runs through
# and says why it draws no plot.
add_test(NAME scripts.fig3_legsim_panels
         COMMAND hoplab run scripts/fig3_legsim.lua --out ${PROJECT_BINARY_DIR}/example-out/fig3_legsim_panels
                 --set alphas=13,15 --set n_k=3 --set n_y=8 --set max_iterations=15
                 --set basin_tolerance=0.01
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.fig3_legsim_panels PROPERTIES
                     PASS_REGULAR_EXPRESSION "fig3_legsim_alpha13.png, fig3_legsim_alpha15.png\\)"
                     FAIL_REGULAR_EXPRESSION "FAILED")
add_test(NAME scripts.fig3_legsim_no_stable_cell
         COMMAND hoplab run scripts/fig3_legsim.lua --out ${PROJECT_BINARY_DIR}/example-out/fig3_legsim_unstable
                 --set alphas=15 --set k=1000
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts.fig3_legsim_no_stable_cell PROPERTIES
                     PASS_REGULAR_EXPRESSION "fig3_legsim.png not drawn: no cell has a stable fixed point"
                     FAIL_REGULAR_EXPRESSION "FAILED")

# The committed API reference equals the one the specs generate.
add_test(NAME docs.api_reference
         COMMAND ${CMAKE_COMMAND} -DHOPLAB=$<TARGET_FILE:hoplab>
                 -DEXPECTED=${PROJECT_SOURCE_DIR}/docs/API.md
                 -DOUT=${PROJECT_BINARY_DIR}/API.generated.md
                 -P ${PROJECT_SOURCE_DIR}/tests/cli/compare_api.cmake)

# The signal campaign of scripts/signal_campaign at a reduced size (CI time): SIGINT, SIGTERM and
# SIGKILL into plots and checkpointed studies, 3 rounds each; the release check runs 50 rounds of
# each workload (plots, animations, studies, mpirun -n 2).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME scripts.signal_campaign.quick
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/signal_campaign
                   --hoplab $<TARGET_FILE:hoplab> --rounds 3 --workloads plot,study)
  set_tests_properties(scripts.signal_campaign.quick PROPERTIES TIMEOUT 300)
endif()
