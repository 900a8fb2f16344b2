# Discontinuity meshing and exact visibility: the only folder that includes
# CGAL (exact constructions). CGAL headers stay inside the .cpp files; the
# headers of this folder speak in core/ types only.
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)

add_library(isolux_meshing STATIC shaft.cpp separator.cpp bounds_tree.cpp occluders.cpp backprojection.cpp projection.cpp fragment_backprojection.cpp candidate_tiles.cpp segment_grid.cpp discontinuities.cpp discontinuity_mesh.cpp shadow_field.cpp)
target_link_libraries(isolux_meshing PUBLIC isolux_sampling PRIVATE CGAL::CGAL TBB::tbb)
isolux_warnings(isolux_meshing)

# Under UndefinedBehaviorSanitizer (the asan preset), CGAL's arrangement
# iterators report a bad downcast (Arrangement_2_iterators.h: Arr_face* to
# the DCEL's Face*, non-polymorphic types the vptr check cannot see
# through): a known false positive, CGAL issues #9140 and #9525. Only that
# check is turned off, only here; ASan and the rest of UBSan stay on.
if(CMAKE_CXX_FLAGS MATCHES "fsanitize=[^ ]*undefined")
  target_compile_options(isolux_meshing PRIVATE -fno-sanitize=vptr)
endif()
