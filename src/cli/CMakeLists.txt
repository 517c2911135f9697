# The command-line parser is a library of its own, so tests and the fuzzer call it without
# running scripts.
hoplab_layer(cli_args
  SOURCES command_line.cpp
  DEPS CLI11::CLI11)
# The interactive loop (libedit line editing, tab completion, printed values) on the Lua runtime;
# its headers are private to cli/ (no embedding program needs them), so it is not installed.
add_library(hoplab_cli_repl STATIC repl.cpp completion.cpp pretty.cpp)
target_include_directories(hoplab_cli_repl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(hoplab_cli_repl PRIVATE ${HOPLAB_WARNINGS})
target_link_libraries(hoplab_cli_repl PUBLIC hoplab_lua PRIVATE PkgConfig::EDIT)
add_executable(hoplab main.cpp)
target_compile_options(hoplab PRIVATE ${HOPLAB_WARNINGS})
target_link_libraries(hoplab PRIVATE hoplab_cli_repl hoplab_cli_args)
