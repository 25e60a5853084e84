meshswap_test(test_db
  test_handles.cpp
  test_create_delete.cpp
  test_iterators_sets_tags.cpp
  test_convert.cpp
  test_facet_index.cpp
  test_cavity_check.cpp
)
target_link_libraries(test_db PRIVATE meshswap_db meshswap_gen)
