find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library; every case is registered with ctest.
function(isolux_test_binary name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  isolux_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "ISOLUX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

file(GLOB CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
isolux_test_binary(core_tests SOURCES ${CORE_TEST_SOURCES} LIBS isolux_core)

file(GLOB SAMPLING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sampling/*.cpp)
isolux_test_binary(sampling_tests SOURCES ${SAMPLING_TEST_SOURCES} LIBS isolux_sampling)
# The stress test's oracle instantiates the kernel in quadruple precision.
target_compile_options(sampling_tests PRIVATE -fext-numeric-literals)
target_link_libraries(sampling_tests PRIVATE quadmath)

file(GLOB SOLVER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp)
if(SOLVER_TEST_SOURCES)
  isolux_test_binary(solver_tests SOURCES ${SOLVER_TEST_SOURCES} LIBS isolux_solver)
endif()

file(GLOB IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
if(IO_TEST_SOURCES)
  # The image tests read files back with OpenEXR and libpng.
  isolux_test_binary(io_tests SOURCES ${IO_TEST_SOURCES} LIBS isolux_io OpenEXR::OpenEXR PNG::PNG)
endif()

file(GLOB PIPELINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pipeline/*.cpp)
if(PIPELINE_TEST_SOURCES)
  isolux_test_binary(pipeline_tests SOURCES ${PIPELINE_TEST_SOURCES} LIBS isolux_pipeline)
endif()

# Command-line tests run the real `isolux` executable, and read its field
# files back with io/field_vtk.h.
file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
if(APP_TEST_SOURCES)
  isolux_test_binary(app_tests SOURCES ${APP_TEST_SOURCES} LIBS isolux_io nlohmann_json::nlohmann_json PNG::PNG)
  # A flock() that fails as on a file system without locks, preloaded into
  # isolux by the batch lock tests.
  add_library(no_flock_preload MODULE support/no_flock_preload.cpp)
  add_dependencies(app_tests isolux no_flock_preload)
  target_compile_definitions(app_tests PRIVATE ISOLUX_EXECUTABLE="$<TARGET_FILE:isolux>"
                                               ISOLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               ISOLUX_NO_FLOCK_PRELOAD="$<TARGET_FILE:no_flock_preload>")
endif()

file(GLOB MESHING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/meshing/*.cpp)
if(MESHING_TEST_SOURCES)
  isolux_test_binary(meshing_tests SOURCES ${MESHING_TEST_SOURCES} LIBS isolux_meshing)
endif()

# The public facade through libisolux and include/isolux/ only, against the
# command line.
file(GLOB API_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
isolux_test_binary(api_tests SOURCES ${API_TEST_SOURCES} LIBS isolux_api)
add_dependencies(api_tests isolux)
target_include_directories(api_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(api_tests PRIVATE ISOLUX_EXECUTABLE="$<TARGET_FILE:isolux>"
                                             ISOLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The installed package and the Debian packages, used from outside the
# source tree (scripts/test_install.sh).
add_test(NAME install.package
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install.package PROPERTIES RUN_SERIAL TRUE TIMEOUT 600)
