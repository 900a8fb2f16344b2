find_package(TBB REQUIRED)

find_package(Boost 1.74 REQUIRED)

add_library(isolux_sampling STATIC irradiance.cpp disc_maximum.cpp line_function.cpp piecewise.cpp
                                   interpolant_bounds.cpp critical_points.cpp line_sampling.cpp face_reconstruction.cpp
                                   gradient_field.cpp face_error.cpp face_comparison.cpp
                                   line_baselines.cpp)
target_link_libraries(isolux_sampling PUBLIC isolux_core PRIVATE TBB::tbb Boost::headers)
isolux_warnings(isolux_sampling)
# The batch's lane kernel (polygon_lanes.h) uses 32-byte vector types inside
# inlined code only; GCC's note that their calling convention depends on AVX
# concerns ABI boundaries, which they never cross.
target_compile_options(isolux_sampling PRIVATE -Wno-psabi)
