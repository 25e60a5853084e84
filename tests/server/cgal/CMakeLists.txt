# CGAL's C3T3 as a second mesh database: the same output cells as ours.
meshswap_test(test_cgal_database test_cgal_database.cpp)
target_link_libraries(test_cgal_database PRIVATE meshswap_cgal meshswap_cli meshswap_property_support)
