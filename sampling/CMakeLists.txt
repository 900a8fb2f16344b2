find_package(TBB REQUIRED)

add_library(isolux_sampling STATIC irradiance.cpp disc_maximum.cpp)
target_link_libraries(isolux_sampling PUBLIC isolux_core PRIVATE TBB::tbb)
isolux_warnings(isolux_sampling)
