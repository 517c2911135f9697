add_executable(hoplab main.cpp)
target_compile_options(hoplab PRIVATE ${HOPLAB_WARNINGS})
target_link_libraries(hoplab PRIVATE hoplab_lua CLI11::CLI11)
