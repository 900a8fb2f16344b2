# `cmake --install`: libisolux with its public headers and CMake package
# (component dev; the shared library itself in component lib), the isolux
# program (component cli) and the Python module (component python). CPack
# turns them into the Debian packages libisolux-dev and isolux (`make deb`).
include(CMakePackageConfigHelpers)

install(TARGETS isolux_api EXPORT isoluxTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT lib NAMELINK_COMPONENT dev)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/isolux DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT dev)
set(ISOLUX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/isolux)
install(EXPORT isoluxTargets NAMESPACE isolux:: DESTINATION ${ISOLUX_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/isoluxConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/isoluxConfig.cmake
                              INSTALL_DESTINATION ${ISOLUX_CMAKE_DIR}
                              PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR)
# 0.x: minor versions may break the interface, so 0.1 accepts 0.1.z only.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/isoluxConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/isoluxConfig.cmake
              ${PROJECT_BINARY_DIR}/isoluxConfigVersion.cmake
        DESTINATION ${ISOLUX_CMAKE_DIR} COMPONENT dev)

install(TARGETS isolux RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT cli)

# Debian packages (`make deb`, into build/<preset>/packages/): libisolux
# (the shared library), libisolux-dev (headers, CMake package), isolux (the
# program) and python3-isolux (the module). The run-time dependencies are
# found by dpkg-shlibdeps from the binaries themselves.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME isolux)
set(CPACK_PACKAGE_VENDOR "isolux")
set(CPACK_PACKAGE_CONTACT "isolux developers <isolux@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "error-bounded direct and reflected light on the surfaces of buildings")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/packages)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)
set(CPACK_COMPONENTS_ALL lib dev cli)
if(ISOLUX_BUILD_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
endif()
set(CPACK_DEBIAN_LIB_PACKAGE_NAME libisolux)
set(CPACK_DEBIAN_LIB_PACKAGE_SECTION libs)
set(CPACK_DEBIAN_DEV_PACKAGE_NAME libisolux-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_CLI_PACKAGE_NAME isolux)
set(CPACK_DEBIAN_CLI_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-isolux)
set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
# Its one shared library besides Python's is libisolux, which
# dpkg-shlibdeps cannot see in a sibling package: named by hand.
set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS OFF)
set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
    "python3 (>= ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}), python3 (<< ${Python_VERSION_MAJOR}.${ISOLUX_PYTHON_NEXT_MINOR}), python3-numpy, libc6, libstdc++6")
include(CPack)
cpack_add_component(lib DISPLAY_NAME "libisolux")
cpack_add_component(dev DISPLAY_NAME "libisolux headers and CMake package" DEPENDS lib)
cpack_add_component(cli DISPLAY_NAME "the isolux program")
if(ISOLUX_BUILD_PYTHON)
  cpack_add_component(python DISPLAY_NAME "the Python module" DEPENDS lib)
endif()
