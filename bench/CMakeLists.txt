find_package(benchmark REQUIRED)
find_package(TBB REQUIRED)

# Benchmarks are programs, not tests: ctest does not run them. Figures go to
# BENCHMARKS.md with the command and the machine.
add_executable(isolux_bench_kernel kernel_bench.cpp)
target_link_libraries(isolux_bench_kernel PRIVATE isolux_sampling benchmark::benchmark TBB::tbb)
isolux_warnings(isolux_bench_kernel)

add_executable(isolux_bench_line line_bench.cpp)
target_link_libraries(isolux_bench_line PRIVATE isolux_sampling benchmark::benchmark)
isolux_warnings(isolux_bench_line)

add_executable(isolux_bench_table1 table1_bench.cpp)
target_link_libraries(isolux_bench_table1 PRIVATE isolux_io isolux_sampling)
isolux_warnings(isolux_bench_table1)

add_executable(isolux_bench_error_vs_time error_vs_time_bench.cpp)
target_link_libraries(isolux_bench_error_vs_time PRIVATE isolux_io isolux_sampling)
isolux_warnings(isolux_bench_error_vs_time)

add_executable(isolux_bench_render render_bench.cpp)
target_link_libraries(isolux_bench_render PRIVATE isolux_pipeline benchmark::benchmark TBB::tbb)
isolux_warnings(isolux_bench_render)

# Discontinuity meshing against the number of occluders;
# `--table` writes docs/figures/meshing_scale.csv.
add_executable(isolux_bench_meshing meshing_bench.cpp)
target_link_libraries(isolux_bench_meshing PRIVATE isolux_meshing benchmark::benchmark)
isolux_warnings(isolux_bench_meshing)

# Progressive refinement radiosity on closed rooms and the shipped Cornell
# box and office, each visibility strategy.
add_executable(isolux_bench_radiosity radiosity_bench.cpp)
target_compile_definitions(isolux_bench_radiosity PRIVATE ISOLUX_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(isolux_bench_radiosity PRIVATE isolux_io isolux_solver benchmark::benchmark
                                                     TBB::tbb)
isolux_warnings(isolux_bench_radiosity)

# Shadowed receivers against uniform element meshing at equal evaluations;
# a harness writing docs/figures/shadow_vs_uniform.csv.
add_executable(isolux_bench_shadow_comparison shadow_comparison.cpp)
target_link_libraries(isolux_bench_shadow_comparison PRIVATE isolux_solver)
isolux_warnings(isolux_bench_shadow_comparison)

# Per-receiver phases of a shadowed solve: which receiver and
# which phase the time goes to.
add_executable(isolux_bench_shadow_profile shadow_profile.cpp)
target_link_libraries(isolux_bench_shadow_profile PRIVATE isolux_pipeline)
isolux_warnings(isolux_bench_shadow_profile)

# Many emitters: separate, merged and dominant-plus-merged on one scene.
add_executable(isolux_bench_emitter_split emitter_split_bench.cpp)
target_link_libraries(isolux_bench_emitter_split PRIVATE isolux_io isolux_solver isolux_sampling)
isolux_warnings(isolux_bench_emitter_split)

# The reflected light alone against a reference's indirect part, per
# surface and for the worst points: a
# diagnostic of the final gather that runs only the interreflection.
add_executable(isolux_bench_indirect_accuracy indirect_accuracy.cpp)
target_link_libraries(isolux_bench_indirect_accuracy PRIVATE isolux_io isolux_solver TBB::tbb)
isolux_warnings(isolux_bench_indirect_accuracy)

# A luminaire's bounded near field against distance and tolerance, and the
# far-field point model's error.
add_executable(isolux_bench_luminaire luminaire_bench.cpp)
target_link_libraries(isolux_bench_luminaire PRIVATE isolux_sampling)
isolux_warnings(isolux_bench_luminaire)

# A luminaire's shadow: the bounded light of a half-covered opening against
# the unoccluded one, cells and time.
add_executable(isolux_bench_luminaire_shadow luminaire_shadow_bench.cpp)
target_link_libraries(isolux_bench_luminaire_shadow PRIVATE isolux_solver)
isolux_warnings(isolux_bench_luminaire_shadow)

# Cell bounds against the true error, and the tolerance on the raster, on
# the Table 1 suites.
find_package(nlohmann_json 3.10 REQUIRED)
add_executable(isolux_bench_face_bounds face_bounds_bench.cpp)
target_link_libraries(isolux_bench_face_bounds PRIVATE isolux_sampling nlohmann_json::nlohmann_json)
isolux_warnings(isolux_bench_face_bounds)
