# cmake --install: the hoplab executable, the layer libraries, their headers and a CMake package
# (find_package(hoplab) gives hoplab::<layer> and hoplab::hoplab); cpack -G DEB: a Debian
# package of the same files, its library dependencies found by dpkg-shlibdeps.
include(CMakePackageConfigHelpers)

install(TARGETS hoplab EXPORT hoplabTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hoplab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/hoplab/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hoplab/core)

set(HOPLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hoplab)
install(EXPORT hoplabTargets NAMESPACE hoplab:: DESTINATION ${HOPLAB_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hoplabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/hoplabConfig.cmake
                              INSTALL_DESTINATION ${HOPLAB_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hoplabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hoplabConfig.cmake
              ${PROJECT_BINARY_DIR}/hoplabConfigVersion.cmake
        DESTINATION ${HOPLAB_CMAKE_DIR})

set(CPACK_PACKAGE_NAME hoplab)
set(CPACK_PACKAGE_VENDOR "hoplab")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "Spring-mass (SLIP) running experiments: SLIP, SLIPic, an articulated leg in ODE, Lua")
set(CPACK_PACKAGE_CONTACT "hoplab developers <hoplab@localhost>")
set(CPACK_GENERATOR DEB)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # libode, liblua5.4, libsundials, libedit, ...
set(CPACK_DEBIAN_PACKAGE_DEPENDS "gnuplot-nox")  # hop.plot runs it
# What a program built against the installed package needs (find_package(hoplab)).
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
    "libeigen3-dev, libsundials-dev, libode-dev, liblua5.4-dev, nlohmann-json3-dev, libboost-dev, pkg-config")
if(HOPLAB_BUILD_PYTHON)  # the Python module (src/python/) imports numpy
  string(APPEND CPACK_DEBIAN_PACKAGE_RECOMMENDS ", python3, python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
include(CPack)
