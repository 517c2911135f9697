# The CMake package and the Debian package, tested as a user meets them. (Not under the
# sanitizers: a consumer built without them cannot link their instrumented libraries.)
if(NOT HOPLAB_SANITIZE)
  add_test(NAME package.install_and_consume
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/test_package ${PROJECT_BINARY_DIR}
                   ${PROJECT_SOURCE_DIR}/tests/package/consumer)
  set_tests_properties(package.install_and_consume PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
endif()
