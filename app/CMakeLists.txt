# The `isolux` command-line program: one file per subcommand in commands/.
# nlohmann/json (found GLOBAL by pipeline/) writes the JSON outputs.

add_executable(isolux main.cpp arguments.cpp batch_lock.cpp batch_summary.cpp child_process.cpp
                      launcher_environment.cpp output.cpp path_trace_cli.cpp progress.cpp reference_points.cpp reproduce_animation.cpp
                      reproduce_images.cpp reproduce_tables.cpp commands/batch.cpp
                      commands/compare.cpp commands/export.cpp commands/info.cpp commands/irradiance.cpp
                      commands/line.cpp commands/probe.cpp commands/reference.cpp commands/report.cpp
                      commands/render.cpp commands/reproduce.cpp commands/solve.cpp 
                      )
find_package(TBB REQUIRED)
# `isolux batch --mpi` (docs/cluster.md): MPI's headers and flags reach
# mpi_batch.cpp only, so that the rest of app/ stays MPI-free; the library
# is linked into the executable but initialised only with --mpi.
# The C API from C++: without Open MPI's deprecated C++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
add_library(isolux_mpi_batch OBJECT mpi_batch.cpp)
target_link_libraries(isolux_mpi_batch PRIVATE isolux_core nlohmann_json::nlohmann_json MPI::MPI_CXX)
isolux_warnings(isolux_mpi_batch)
target_link_libraries(isolux PRIVATE isolux_mpi_batch $<LINK_ONLY:MPI::MPI_CXX> isolux_pipeline isolux_io isolux_solver nlohmann_json::nlohmann_json TBB::tbb)
target_compile_definitions(isolux PRIVATE ISOLUX_VERSION="${PROJECT_VERSION}")
isolux_warnings(isolux)
