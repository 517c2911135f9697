cmake_minimum_required(VERSION 3.18)
project(hoplab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(HOPLAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# Tests need GoogleTest, benchmarks Google Benchmark; users who only build and install hoplab
# need neither.
option(HOPLAB_BUILD_TESTS "Build the test suite (GoogleTest)" ON)
option(HOPLAB_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" ON)
include(GNUInstallDirs)
if(HOPLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer build (scripts/fuzz, build-fuzz/): clang, every library instrumented for
# coverage and built under ASan+UBSan; the fuzz targets instead of the tests and benchmarks.
option(HOPLAB_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang++)" OFF)
if(HOPLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HOPLAB_FUZZ needs clang++ (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Libraries (Debian 12 packages; see scripts/setup)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
find_package(NLopt 2.7 REQUIRED CONFIG)
# MPI (Debian's Open MPI): studies across machines (engine/mpi.hpp). On by default when found; a
# build without it runs every study in one process.
set(MPI_CXX_SKIP_MPICXX TRUE)  # the C API only (no deprecated C++ bindings)
find_package(MPI QUIET COMPONENTS CXX)
option(HOPLAB_MPI "Distribute studies across MPI ranks (needs libopenmpi-dev)" ${MPI_CXX_FOUND})
if(HOPLAB_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)
pkg_check_modules(EDIT REQUIRED IMPORTED_TARGET libedit)
if(HOPLAB_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(HOPLAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
# The Python module `hoplab` (src/python/, docs/PYTHON.md): Debian's python3-dev, python3-numpy
# and pybind11-dev, for the system interpreter /usr/bin/python3 (whose dist-packages it installs
# into) unless Python3_EXECUTABLE says otherwise. On by default when all three are found. Not in
# the fuzz build.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
if(NOT HOPLAB_FUZZ)
  find_package(Python3 QUIET COMPONENTS Interpreter Development NumPy)
  find_package(pybind11 QUIET CONFIG)
endif()
if(Python3_FOUND AND Python3_NumPy_FOUND AND pybind11_FOUND)
  set(HOPLAB_PYTHON_FOUND ON)
else()
  set(HOPLAB_PYTHON_FOUND OFF)
endif()
option(HOPLAB_BUILD_PYTHON "Build the Python module hoplab (needs python3-dev, python3-numpy, pybind11-dev)"
       ${HOPLAB_PYTHON_FOUND})
if(HOPLAB_BUILD_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
  find_package(pybind11 REQUIRED CONFIG)
  # The extension is a shared object that links the layers' static libraries.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Our own code gets warnings; system headers are included as -isystem by the imported targets.
set(HOPLAB_WARNINGS -Wall -Wextra -Wpedantic)

configure_file(include/hoplab/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/hoplab/core/version.hpp @ONLY)

# One library per layer (docs/ARCHITECTURE.md); data flows top to bottom. Each is installed
# and exported as hoplab::<layer> (find_package(hoplab), cmake/hoplabConfig.cmake.in).
function(hoplab_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS" ${ARGN})
  add_library(hoplab_${name} STATIC ${L_SOURCES})
  add_library(hoplab::${name} ALIAS hoplab_${name})
  set_target_properties(hoplab_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(
    hoplab_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                          $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(hoplab_${name} PRIVATE ${HOPLAB_WARNINGS})
  target_link_libraries(hoplab_${name} PUBLIC ${L_DEPS})
  install(TARGETS hoplab_${name} EXPORT hoplabTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

enable_testing()
if(HOPLAB_BUILD_TESTS)
  include(GoogleTest)
endif()
function(hoplab_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_compile_options(${name} PRIVATE ${HOPLAB_WARNINGS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HOPLAB_VERSION="${PROJECT_VERSION}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "HOPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
                                  LABELS unit)
endfunction()
function(hoplab_bench name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE ${HOPLAB_WARNINGS})
  target_link_libraries(${name} PRIVATE benchmark::benchmark)
endfunction()

# Layers, bottom to top (each folder's CMakeLists.txt names its sources and tests).
set(HOPLAB_LAYERS core engine model slip leg slipic sim plan analysis fit view lua python cli)
foreach(layer ${HOPLAB_LAYERS})
  add_subdirectory(src/${layer})
endforeach()
add_subdirectory(fuzz)
if(HOPLAB_BUILD_TESTS AND NOT HOPLAB_FUZZ)
  foreach(layer ${HOPLAB_LAYERS})
    add_subdirectory(tests/${layer})
  endforeach()
  add_subdirectory(tests/package)
  # A lower layer never includes nor links a higher one (the order above); and the check
  # catches an upward include and an upward link made on a scratch copy.
  add_test(NAME layers.include_graph
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_layers ${HOPLAB_LAYERS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME layers.check_catches
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_check_layers ${HOPLAB_LAYERS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endif()
if(HOPLAB_BUILD_BENCHMARKS AND NOT HOPLAB_FUZZ)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
