meshswap_test(test_swap
  test_coordinates.cpp
  test_fixed_vector.cpp
  test_flat_map.cpp
  test_huge_pages.cpp
  test_predicates.cpp
)
target_link_libraries(test_swap PRIVATE meshswap_geometry)

meshswap_test(test_quality
  test_quality_angles.cpp
  test_quality_delaunay.cpp
  test_quality_facets.cpp
  test_quality_rand.cpp
  test_quality_summary.cpp
  test_quality_table.cpp
)
target_link_libraries(test_quality PRIVATE meshswap_quality)

# The swap kernels on the database's native view.
meshswap_test(test_swap2d test_swap2d.cpp)
target_link_libraries(test_swap2d PRIVATE meshswap_swap meshswap_db CGAL::CGAL)

# The edge swap's choice of ring triangulation: table and dynamic programming.
meshswap_test(test_ring test_ring.cpp)
target_link_libraries(test_ring PRIVATE meshswap_swap)
# Multi-face removal's choice, against a brute force.
meshswap_test(test_face_removal test_face_removal.cpp)
target_link_libraries(test_face_removal PRIVATE meshswap_swap)

meshswap_test(test_swap3d test_swap3d.cpp test_swap3d_kinds.cpp test_swap3d_skipping.cpp test_worst_first_queue.cpp
  test_worst_first_blocks.cpp)
target_link_libraries(test_swap3d PRIVATE meshswap_swap meshswap_db meshswap_gen meshswap_io)

# malloc's settings are the process's: a test executable of their own.
meshswap_test(test_huge_page_heap test_huge_page_heap.cpp)
target_link_libraries(test_huge_page_heap PRIVATE meshswap_geometry)  # for its include directory

# The order of work from the mesh alone: a mesh listed otherwise swaps to the same cells.
meshswap_test(test_canonical_order test_canonical_order.cpp)
target_link_libraries(test_canonical_order PRIVATE meshswap_swap meshswap_db meshswap_gen meshswap_io meshswap_property_support CGAL::CGAL)

# The parallel swap's rounds, on their own (also the ThreadSanitizer build's test: preset thread).
meshswap_test(test_patch_rounds test_patch_rounds.cpp)
target_link_libraries(test_patch_rounds PRIVATE meshswap_swap meshswap_db meshswap_gen meshswap_io)
