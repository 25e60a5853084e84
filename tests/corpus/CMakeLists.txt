# The corpus test: mesh files written by the field's own tools (meshio, gmsh, CGAL), made at
# test time, read, swapped, and read back by the tool each came from.

# CGAL's Mesh_3 makes a two-material mesh and writes it with its own Medit writer; the same
# program reads Medit files back with CGAL. CGAL's headers are not held to our warnings.
add_executable(make_cgal_medit make_cgal_medit.cpp)
target_link_libraries(make_cgal_medit PRIVATE CGAL::CGAL)
meshswap_uninstrumented(make_cgal_medit)

# MESHSWAP_PYTHON (cmake/Dependencies.cmake): Debian's python3, where python3-meshio is.
meshswap_test(test_corpus test_corpus.cpp)
target_include_directories(test_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests/client)
target_link_libraries(test_corpus PRIVATE meshswap_property_support meshswap_io meshswap_gmsh)
target_compile_definitions(test_corpus PRIVATE
  MESHSWAP_BINARY="$<TARGET_FILE:meshswap>"
  MAKE_CGAL_MEDIT="$<TARGET_FILE:make_cgal_medit>"
  MESHIO_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/meshio_corpus.py"
  MESHSWAP_PYTHON="${MESHSWAP_PYTHON}")
add_dependencies(test_corpus meshswap make_cgal_medit)
