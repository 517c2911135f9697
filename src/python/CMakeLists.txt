# The Python module hoplab (docs/PYTHON.md): the extension hoplab._hoplab and the package around
# it, laid out in build/python/hoplab/ (PYTHONPATH=build/python imports it from the build tree)
# and installed into the system Python's site directory (Python3_SITEARCH).
if(NOT HOPLAB_BUILD_PYTHON)
  return()
endif()
pybind11_add_module(hoplab_python MODULE module.cpp session.cpp convert.cpp specs.cpp
                    trace_columns.cpp python_errors.cpp sigint.cpp)
target_compile_options(hoplab_python PRIVATE ${HOPLAB_WARNINGS})
target_link_libraries(hoplab_python PRIVATE hoplab_lua Python3::NumPy)
set(HOPLAB_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/hoplab CACHE INTERNAL "")
set_target_properties(hoplab_python PROPERTIES OUTPUT_NAME _hoplab
                      LIBRARY_OUTPUT_DIRECTORY ${HOPLAB_PYTHON_PACKAGE_DIR})
# The package's Python files, copied next to the extension whenever they change.
set(package_files __init__.py _generate.py _values.py _errors.py _trace.py)
foreach(file ${package_files})
  list(APPEND package_sources ${CMAKE_CURRENT_SOURCE_DIR}/hoplab/${file})
  list(APPEND package_copies ${HOPLAB_PYTHON_PACKAGE_DIR}/${file})
  add_custom_command(OUTPUT ${HOPLAB_PYTHON_PACKAGE_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/hoplab/${file}
                             ${HOPLAB_PYTHON_PACKAGE_DIR}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hoplab/${file})
endforeach()
add_custom_target(hoplab_python_package ALL DEPENDS ${package_copies} SOURCES ${package_sources})
add_dependencies(hoplab_python hoplab_python_package)

# Installed where the system's python3 looks: Debian's dist-packages for packaged modules
# (/usr/lib/python3/dist-packages) when the prefix is /usr, as in the .deb, and the interpreter's
# site directory for local installs otherwise (/usr/local/lib/python3.11/dist-packages). Chosen
# at install time, because CPack installs the same build under /usr.
set(python_version ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR})
install(CODE "
  if(CMAKE_INSTALL_PREFIX MATCHES \"(^|/)usr$\")
    set(hoplab_python_dir \"\${CMAKE_INSTALL_PREFIX}/lib/python3/dist-packages/hoplab\")
  else()
    set(hoplab_python_dir \"\${CMAKE_INSTALL_PREFIX}/lib/python${python_version}/dist-packages/hoplab\")
  endif()
  file(INSTALL \"$<TARGET_FILE:hoplab_python>\" ${package_sources}
       DESTINATION \"\${hoplab_python_dir}\")
")
