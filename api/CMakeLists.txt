# libisolux: the public facade (include/isolux/isolux.h, docs/api.md) as one
# shared library that contains the internal static libraries and exports
# only isolux::api (exports.map). Its dependencies (CGAL, Embree, VTK,
# OpenEXR, TBB) are linked privately: a program built against it needs
# only the public headers, which include the standard library alone.
find_package(TBB REQUIRED)
add_library(isolux_api SHARED isolux.cpp)
add_library(isolux::isolux ALIAS isolux_api)
target_include_directories(isolux_api PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(isolux_api PRIVATE isolux_pipeline isolux_io isolux_solver TBB::tbb)
target_compile_definitions(isolux_api PRIVATE ISOLUX_VERSION="${PROJECT_VERSION}")
target_link_options(isolux_api PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map"
                    "LINKER:--no-undefined")
set_target_properties(isolux_api PROPERTIES OUTPUT_NAME isolux EXPORT_NAME isolux
                      VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                      LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
isolux_warnings(isolux_api)
