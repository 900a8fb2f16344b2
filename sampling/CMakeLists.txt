find_package(TBB REQUIRED)

find_package(Boost 1.74 REQUIRED)

add_library(isolux_sampling STATIC irradiance.cpp disc_maximum.cpp line_function.cpp piecewise.cpp
                                   interpolant_bounds.cpp critical_points.cpp line_sampling.cpp face_reconstruction.cpp face_verification.cpp face_bounds.cpp
                                   gradient_field.cpp face_error.cpp face_comparison.cpp
                                   line_baselines.cpp photometry.cpp inverse_square_factor.cpp luminaire.cpp luminaire_ranges.cpp)
target_link_libraries(isolux_sampling PUBLIC isolux_core PRIVATE TBB::tbb Boost::headers)
isolux_warnings(isolux_sampling)
