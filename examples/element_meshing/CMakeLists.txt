# A program of someone else's that uses isolux instead of its own element
# meshing, built against an installed isolux (docs/api.md):
#   cmake -S examples/element_meshing -B build-example -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.25)
project(element_meshing LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(isolux 0.1 REQUIRED)
add_executable(element_meshing main.cpp)
target_link_libraries(element_meshing PRIVATE isolux::isolux)
