meshswap_test(test_gen
  mesh_checks.cpp
  test_cube_model.cpp
  test_face_sides.cpp
  test_hilbert.cpp
  test_insertion_order.cpp
  test_jittered_grid.cpp
  test_random_cube.cpp
  test_random_points.cpp
  test_shapes.cpp
  test_tet_split_mesh.cpp
)
# meshswap_db: test_jittered_grid.cpp checks that its mesh converts into a valid database.
target_link_libraries(test_gen PRIVATE meshswap_gen meshswap_db)
# test_face_sides.cpp includes gen/face_sides.hpp, whose error bound needs no fused multiply-add.
target_compile_options(test_gen PRIVATE -ffp-contract=off)
