meshswap_test(test_server_io
  io_test_support.cpp
  test_validate.cpp
  test_roundtrip.cpp
  test_infer.cpp
  test_rand1.cpp
  test_gmsh_files.cpp
  test_bad_structure.cpp
  test_bad_content.cpp
  test_write_errors.cpp
)
target_link_libraries(test_server_io PRIVATE meshswap_io meshswap_gmsh)
