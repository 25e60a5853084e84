# Examples a user of meshswap's library copies from; built by the default build and run by
# tests/examples.
#   cgal_swap_c3t3: a CGAL Mesh_3 complex swapped in place, beside CGAL's exude_mesh_3.
add_executable(cgal_swap_c3t3 cgal_mesh_3/swap_c3t3.cpp)
target_link_libraries(cgal_swap_c3t3 PRIVATE meshswap_cgal meshswap_quality meshswap_warnings)
