# meshswap_cgal: CGAL as a second mesh database, 3D (a C3T3: cgal_mesh_3.hpp) and 2D (a
# constrained triangulation: cgal_mesh_2.hpp), and the swap's views straight over them
# (cgal_view_3d.hpp, cgal_view_2d.hpp). CGAL's headers are not held to our warnings.
add_library(meshswap_cgal STATIC cgal_mesh_2.cpp cgal_mesh_3.cpp cgal_view_2d.cpp)
target_include_directories(meshswap_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_cgal PUBLIC CGAL::CGAL meshswap_io meshswap_swap PRIVATE meshswap_warnings)

# meshswap_cgal_idl: the IDL's Mesh, Model and Relations over CGAL's database, 2D and 3D
# (cgal_idl.hpp), for the bypass, glue and remote linkages.
add_library(meshswap_cgal_idl STATIC
  cgal_cavity_check_3.cpp
  cgal_entities_2.cpp
  cgal_entities_3.cpp
  cgal_idl.cpp
  cgal_mesh_api.cpp
)
target_include_directories(meshswap_cgal_idl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_cgal_idl PUBLIC meshswap_cgal meshswap_server_api meshswap_idl PRIVATE meshswap_warnings)
