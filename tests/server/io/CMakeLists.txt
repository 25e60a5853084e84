meshswap_test(test_server_io
  io_test_support.cpp
  test_validate.cpp
  test_roundtrip.cpp
  test_infer.cpp
  test_cell_facets.cpp
  test_rand1.cpp
  test_gmsh_files.cpp
  test_bad_structure.cpp
  test_bad_content.cpp
  test_write_errors.cpp
  test_truncation.cpp
  test_vtk_reader.cpp
  test_vtu_reader.cpp
  test_facet_copies.cpp
  test_msh41_collector.cpp
  test_read_hooks.cpp
  test_file_bytes.cpp
)
# zlib: vtu_test_writer.hpp compresses the .vtu files the reader is tested on.
find_package(ZLIB REQUIRED)
target_link_libraries(test_server_io PRIVATE meshswap_io meshswap_gmsh ZLIB::ZLIB)

# Counts that would allocate terabytes, read in a child process under a memory limit (and
# with operator new watched, which is why this is an executable of its own).
meshswap_test(test_server_io_limits io_test_support.cpp watched_new.cpp test_huge_counts.cpp)
target_link_libraries(test_server_io_limits PRIVATE meshswap_io meshswap_gmsh)
# The replaced operator new and delete pair malloc with free; in one unit with the tests,
# GCC would take them for the language's own and reject the pairing.
set_source_files_properties(watched_new.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
