# File formats: scenes (JSON), receiver points and results (CSV), field files
# (VTK .vtu), and the atomic writing of outputs. nlohmann/json and VTK stay
# private to this folder; VTK only in field_vtk.cpp, and only the modules it uses.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)

add_library(isolux_io STATIC atomic_file.cpp field_vtk.cpp json_input.cpp points.cpp read_file.cpp
                             scene.cpp)
target_link_libraries(isolux_io PUBLIC isolux_core isolux_sampling
                                PRIVATE isolux_solver nlohmann_json::nlohmann_json VTK::CommonCore
                                        VTK::CommonDataModel VTK::IOXML)
isolux_warnings(isolux_io)
