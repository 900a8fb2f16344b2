# The `isolux` command-line program: one file per subcommand in commands/.
# nlohmann/json (found GLOBAL by pipeline/) writes the JSON outputs.

add_executable(isolux main.cpp arguments.cpp batch_summary.cpp child_process.cpp
                      output.cpp path_trace_cli.cpp progress.cpp reference_points.cpp reproduce_animation.cpp
                      reproduce_images.cpp reproduce_tables.cpp commands/batch.cpp
                      commands/compare.cpp commands/export.cpp commands/info.cpp commands/irradiance.cpp
                      commands/line.cpp commands/probe.cpp commands/reference.cpp
                      commands/render.cpp commands/reproduce.cpp commands/solve.cpp 
                      )
find_package(TBB REQUIRED)
target_link_libraries(isolux PRIVATE isolux_pipeline isolux_io isolux_solver nlohmann_json::nlohmann_json TBB::tbb)
target_compile_definitions(isolux PRIVATE ISOLUX_VERSION="${PROJECT_VERSION}")
isolux_warnings(isolux)
