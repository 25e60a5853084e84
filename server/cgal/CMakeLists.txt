# meshswap_cgal: CGAL's C3T3 as a second mesh database (cgal_mesh_3.hpp) and the swap's
# view straight over it (cgal_view_3d.hpp). CGAL's headers are not held to our warnings.
add_library(meshswap_cgal STATIC cgal_mesh_3.cpp)
target_include_directories(meshswap_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_cgal PUBLIC CGAL::CGAL meshswap_io meshswap_swap PRIVATE meshswap_warnings)
