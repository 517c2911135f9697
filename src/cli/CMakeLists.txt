# The command-line parser is a library of its own, so tests and the fuzzer call it without
# running scripts.
hoplab_layer(cli_args
  SOURCES command_line.cpp
  DEPS CLI11::CLI11)
add_executable(hoplab main.cpp)
target_compile_options(hoplab PRIVATE ${HOPLAB_WARNINGS})
target_link_libraries(hoplab PRIVATE hoplab_lua hoplab_cli_args)
