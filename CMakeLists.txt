cmake_minimum_required(VERSION 3.25)
project(isolux VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ISOLUX_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ISOLUX_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ISOLUX_BUILD_PYTHON "Build the Python module (pybind11)" ON)
# libFuzzer targets for the input readers (fuzz/, scripts/fuzz.sh). Needs
# clang; builds only the libraries and the targets, all instrumented.
option(ISOLUX_FUZZ "Build the libFuzzer targets (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# isolux never reads errno: without this flag every sqrt carries a branch to
# a libm call that sets it.
add_compile_options(-fno-math-errno)
# No contraction of a * b + c into fused multiply-adds: the x86-64-v3 clones
# of the hot kernels (core/target.h) then compute bit for bit what the
# baseline code does, so results do not depend on the CPU.
add_compile_options(-ffp-contract=off)
# core/simd.h's 32-byte vector types are used in inlined code only; GCC's
# note that their calling convention depends on AVX concerns ABI
# boundaries, which they never cross.
add_compile_options(-Wno-psabi)

if(ISOLUX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ISOLUX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  set(ISOLUX_BUILD_TESTS OFF)
  set(ISOLUX_BUILD_BENCHMARKS OFF)
endif()

# Position-independent code throughout: the internal static libraries are
# linked into the shared libisolux (api/) as well as into the executable.
# Without semantic interposition, which isolux never uses, -fPIC costs
# nothing over the -fPIE that Debian's compiler uses by default.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
include(GNUInstallDirs)

# Warnings are errors in isolux's own code only; third-party headers are
# included as SYSTEM by their imported targets. The warning gate is the g++
# build: clang's fuzz build keeps the warnings but not the errors.
function(isolux_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           -Wconversion -Wno-sign-conversion)
  if(NOT ISOLUX_FUZZ)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# Each folder is one static library; dependencies only point downwards:
# core <- sampling <- meshing <- solver, with io, pipeline (the scene-level
# solve) and app on top.
if(ISOLUX_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(core)
add_subdirectory(sampling)
add_subdirectory(meshing)
add_subdirectory(solver)
add_subdirectory(io)
if(ISOLUX_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(pipeline)
add_subdirectory(api)
add_subdirectory(app)
if(ISOLUX_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/install.cmake)

if(ISOLUX_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(ISOLUX_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
