add_library(isolux_core STATIC cancellation.cpp clip.cpp error.cpp polygon.cpp quadrature.cpp
                               triangulate.cpp)
target_include_directories(isolux_core PUBLIC ${PROJECT_SOURCE_DIR})
# core/parallel.h wraps TBB's algorithms for every library above.
find_package(TBB REQUIRED)
target_link_libraries(isolux_core PUBLIC TBB::tbb)
isolux_warnings(isolux_core)
