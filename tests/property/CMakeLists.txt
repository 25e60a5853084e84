# Property tests (seeded, bounded): random meshes of random sizes swapped every way; what a
# swap must keep is checked against the mesh before it (mesh_invariants.hpp).
add_library(meshswap_property_support STATIC random_meshes.cpp mesh_invariants.cpp)
target_include_directories(meshswap_property_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_property_support PUBLIC meshswap_gen meshswap_io meshswap_geometry
  PRIVATE meshswap_warnings)

meshswap_test(test_swap_properties test_swap_properties.cpp test_mesh_invariants.cpp)
target_link_libraries(test_swap_properties PRIVATE meshswap_property_support meshswap_cli)

# One or two cases through a spawned meshswap-server (the remote linkage).
meshswap_test(test_remote_properties test_remote_properties.cpp)
target_link_libraries(test_remote_properties PRIVATE meshswap_property_support meshswap_cli)
target_compile_definitions(test_remote_properties PRIVATE MESHSWAP_SERVER_BINARY="$<TARGET_FILE:meshswap-server>")
add_dependencies(test_remote_properties meshswap-server)

# The parallel swap: random cubes in many small patches, any number of threads, every way.
meshswap_test(test_patch_properties test_patch_properties.cpp)
target_link_libraries(test_patch_properties PRIVATE meshswap_property_support meshswap_cli)
