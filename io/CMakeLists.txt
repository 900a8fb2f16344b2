# File formats: scenes (JSON), receiver points and results (CSV), field files
# (VTK .vtu), images (OpenEXR, PNG), and the atomic writing of outputs.
# nlohmann/json, VTK, OpenEXR and libpng stay private to this folder; VTK
# only in field_vtk.cpp and the polydata writers (element_vtp.cpp,
# discontinuities_vtp.cpp, isolux_vtp.cpp, polydata_file.h), and only the
# modules they use; OpenEXR and libpng only in image.cpp;
# tinyobjloader (doubles) only in obj.cpp. GLOBAL for OpenEXR and PNG: the
# tests read images back.
find_package(nlohmann_json 3.10 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(OpenEXR 3.1 CONFIG REQUIRED GLOBAL)
find_package(PNG REQUIRED GLOBAL)
find_package(tinyobjloader REQUIRED)

add_library(isolux_io STATIC animation.cpp atomic_file.cpp option_values.cpp colour_map.cpp discontinuities_vtp.cpp
                             element_mesh.cpp element_vtp.cpp eulumdat.cpp field_lookup.cpp field_vtk.cpp html_report.cpp ies.cpp isolux_vtp.cpp
                             image.cpp json_input.cpp json_position.cpp manifest.cpp obj.cpp ply.cpp
                             points.cpp raster_text.cpp read_file.cpp receivers.cpp reference_csv.cpp scene.cpp scene_calculation.cpp scene_include.cpp scene_luminaires.cpp
                             scene_settings.cpp solve_options.cpp)
target_link_libraries(isolux_io PUBLIC isolux_core isolux_sampling
                                PRIVATE isolux_solver nlohmann_json::nlohmann_json VTK::CommonCore
                                        VTK::CommonDataModel VTK::IOXML OpenEXR::OpenEXR PNG::PNG
                                        tinyobjloader::tinyobjloader_double)
isolux_warnings(isolux_io)
