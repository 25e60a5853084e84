meshswap_test(test_swap
  test_predicates.cpp
)
target_link_libraries(test_swap PRIVATE meshswap_geometry)
