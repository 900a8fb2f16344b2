# The Python module `isolux` (docs/python.md): pybind11 bindings of the
# public facade (libisolux), numpy arrays in and out. Built against
# Debian's own Python (/usr/bin/python3, whose numpy, pytest and
# matplotlib come from Debian packages) unless Python_EXECUTABLE is given,
# so that a Python of a user's own earlier on PATH does not take its place.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
# The module is built for one Python minor version (its file name says
# which): the Debian package depends on that one.
math(EXPR next "${Python_VERSION_MINOR} + 1")
set(ISOLUX_PYTHON_NEXT_MINOR ${next} PARENT_SCOPE)
set(Python_VERSION_MAJOR ${Python_VERSION_MAJOR} PARENT_SCOPE)
set(Python_VERSION_MINOR ${Python_VERSION_MINOR} PARENT_SCOPE)

# NO_EXTRAS: no link-time optimization (the work is in libisolux) and no
# stripping (debuggable, like the rest).
pybind11_add_module(isolux_python MODULE NO_EXTRAS isolux_module.cpp)
target_link_libraries(isolux_python PRIVATE isolux_api)
# Importable from the build tree: build/<preset>/python/isolux*.so.
set_target_properties(isolux_python PROPERTIES OUTPUT_NAME isolux
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# Installed into PREFIX/lib/python3.X/dist-packages, which Debian's Python
# searches both under /usr/local (make install) and /usr (the package),
# finding libisolux in PREFIX/lib.
set(ISOLUX_PYTHON_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages CACHE STRING
    "Where `cmake --install` puts the Python module, relative to the prefix")
file(RELATIVE_PATH ISOLUX_PYTHON_RPATH ${CMAKE_INSTALL_PREFIX}/${ISOLUX_PYTHON_DIR}
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
set_target_properties(isolux_python PROPERTIES INSTALL_RPATH "$ORIGIN/${ISOLUX_PYTHON_RPATH}")
install(TARGETS isolux_python LIBRARY DESTINATION ${ISOLUX_PYTHON_DIR} COMPONENT python)
isolux_warnings(isolux_python)

if(ISOLUX_BUILD_TESTS)
  add_test(NAME python.pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISOLUX_SOURCE_DIR=${PROJECT_SOURCE_DIR};ISOLUX_EXECUTABLE=$<TARGET_FILE:isolux>")
endif()
