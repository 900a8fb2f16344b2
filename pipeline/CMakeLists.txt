# The scene-level solve: a Scene (io/) in, the final field out. Everything
# `isolux solve` computes between reading the scene and writing its files,
# so that tests and benchmarks call exactly what users run: the scene's
# zones (solver/zones.h), the direct light of each zone's receivers, their
# shadows on discontinuity meshes, the interreflection, the element
# baseline; the files a solve writes (solve_files, solve_report, the
# calculation surfaces' outputs); one validation of a solve's options
# (solve_request); and the camera render of a solved field (render_view).
# Depends on io/ (the scene, receivers) and solver/; app/ only parses and
# prints. nlohmann/json builds the reports; GLOBAL: app/ and tests/ use it
# too.
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED GLOBAL)
add_library(isolux_pipeline STATIC calculation.cpp calculation_output.cpp calculation_plan.cpp element_solve.cpp interreflection.cpp occlusion.cpp
                                   render_view.cpp scene_solve.cpp shadows.cpp solve_files.cpp solve_report.cpp solve_request.cpp)
target_link_libraries(isolux_pipeline PUBLIC isolux_io isolux_solver nlohmann_json::nlohmann_json PRIVATE TBB::tbb)
isolux_warnings(isolux_pipeline)
