# Scene-level solving on top of meshing/ and sampling/: one reconstruction
# per receiving surface (direct light, every emitter summed), exact direct
# light past occluders, diffuse interreflection (progressive refinement, and
# a dense Eigen solve that cross-checks it), the uniform element-meshing
# baseline's direct light at element vertices, the enclosure test that tells
# when no surface can block light, the cell mesh of a reconstruction, a
# Monte Carlo reference for direct light (shadow rays), and ray queries
# (Embree, only in ray_scene.cpp; private, so that Embree's headers reach no
# other folder). No io/: the solver takes plain geometry and returns plain
# results.
find_package(TBB REQUIRED)
find_package(embree 3.13 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(isolux_solver STATIC calculation_grid.cpp certified_minimum.cpp closed_shells.cpp direct.cpp direct_light.cpp element_direct.cpp
                                 element_footprints.cpp emitter_split.cpp enclosure.cpp face_mesh.cpp final_gather.cpp
                                 indirect_field.cpp indirect_gather.cpp isolines.cpp indirect_refinement.cpp luminaire_light.cpp monte_carlo.cpp path_tracer.cpp progressive_shooting.cpp radiosity.cpp
                                 radiosity_dense.cpp radiosity_elements.cpp
                                 radiosity_visibility.cpp ray_scene.cpp refined_mesh.cpp ray_visibility.cpp
                                 shadow_segment.cpp shadowed_direct.cpp shot_occluders.cpp zones.cpp)
# Eigen only inside radiosity_dense.cpp (the dense cross-check's LU solve).
target_link_libraries(isolux_solver PUBLIC isolux_meshing PRIVATE TBB::tbb embree Eigen3::Eigen)
isolux_warnings(isolux_solver)
