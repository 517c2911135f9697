# The Python module's pytest suite, one ctest per test file (label unit): results equal to the
# Lua API's on the same inputs, errors, numpy memory sharing, threads, Ctrl-C; and the example
# notebook executed headless. Each runs /usr/bin/python3 (Python3_EXECUTABLE) on build/python.
# Not under the sanitizers: a sanitized extension loaded into an unsanitized python3 needs the
# ASan runtime preloaded (LD_PRELOAD), which would then also instrument python3 itself.
if(NOT HOPLAB_BUILD_PYTHON OR HOPLAB_SANITIZE)
  return()
endif()
set(python_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "HOPLAB_EXE=$<TARGET_FILE:hoplab>"
               "HOPLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg"
               "PYTHONDONTWRITEBYTECODE=1")
file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test_file ${python_tests})
  get_filename_component(name ${test_file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS unit
                                                 TIMEOUT 300)
endforeach()
# The two threads of test_threads time each other: not beside other tests.
set_tests_properties(python.test_threads PROPERTIES RUN_SERIAL TRUE)

# The notebook, run as CI runs it: nbconvert executes every cell with a kernel that is this
# build's /usr/bin/python3 on build/python (a kernelspec of our own in the build tree, so a
# python3 on PATH, e.g. pyenv's, is never the kernel) and fails on any error. It runs on a copy
# in build/example-out/notebooks/, where the files it writes land.
set(kernel_dir ${PROJECT_BINARY_DIR}/python/jupyter/kernels/hoplab-python3)
file(MAKE_DIRECTORY ${kernel_dir})
file(WRITE ${kernel_dir}/kernel.json
     "{\"argv\": [\"${Python3_EXECUTABLE}\", \"-m\", \"ipykernel_launcher\", \"-f\", "
     "\"{connection_file}\"], \"display_name\": \"hoplab (build tree)\", \"language\": \"python\", "
     "\"env\": {\"PYTHONPATH\": \"${PROJECT_BINARY_DIR}/python\"}}\n")
set(notebook_dir ${PROJECT_BINARY_DIR}/example-out/notebooks)
configure_file(${PROJECT_SOURCE_DIR}/examples/notebooks/first_hop.ipynb
               ${notebook_dir}/first_hop.ipynb COPYONLY)
add_test(NAME example.notebook_first_hop
         COMMAND ${Python3_EXECUTABLE} -m nbconvert --to notebook --execute
                 --ExecutePreprocessor.kernel_name=hoplab-python3
                 --ExecutePreprocessor.timeout=120 --output first_hop.executed.ipynb
                 ${notebook_dir}/first_hop.ipynb
         WORKING_DIRECTORY ${notebook_dir})
set_tests_properties(example.notebook_first_hop PROPERTIES
                     ENVIRONMENT "JUPYTER_PATH=${PROJECT_BINARY_DIR}/python/jupyter"
                     LABELS example TIMEOUT 300)
