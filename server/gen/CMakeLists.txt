# server/gen: the test meshes, generated as io::MeshData (random cube, jittered grid cube; gmsh's hole and circle).
add_library(meshswap_gen STATIC
  cube_model.cpp
  face_sides.cpp
  hilbert.cpp
  insertion_order.cpp
  jittered_grid.cpp
  random_cube.cpp
  random_points.cpp
  shapes.cpp
  tet_split_mesh.cpp
)
target_include_directories(meshswap_gen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_gen PUBLIC meshswap_geometry meshswap_io PRIVATE meshswap_warnings)
# FaceSides' error bound (face_sides.hpp) needs every floating-point operation rounded on its own.
target_compile_options(meshswap_gen PRIVATE -ffp-contract=off)
