# A tiny program built against an installed hoplab (find_package), as a user's project would be.
cmake_minimum_required(VERSION 3.18)
project(hoplab_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hoplab 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hoplab::slip)
