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
