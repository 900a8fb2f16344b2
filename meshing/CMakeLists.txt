# Discontinuity meshing and exact visibility: the only folder that includes
# CGAL (exact constructions). CGAL headers stay inside the .cpp files; the
# headers of this folder speak in core/ types only.
find_package(CGAL REQUIRED)

add_library(isolux_meshing STATIC shaft.cpp occluders.cpp backprojection.cpp projection.cpp fragment_backprojection.cpp discontinuities.cpp discontinuity_mesh.cpp shadow_field.cpp)
target_link_libraries(isolux_meshing PUBLIC isolux_sampling PRIVATE CGAL::CGAL)
isolux_warnings(isolux_meshing)
