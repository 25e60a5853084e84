# CGAL's C3T3 as a second mesh database: the same output cells as ours.
meshswap_test(test_cgal_database test_cgal_database.cpp)
target_link_libraries(test_cgal_database PRIVATE meshswap_cgal meshswap_cli meshswap_property_support)
# The IDL's interfaces over CGAL: the same cells through bypass and glue, handles, refusals.
meshswap_test(test_cgal_idl test_cgal_idl.cpp)
target_link_libraries(test_cgal_idl PRIVATE meshswap_cgal_idl meshswap_cli meshswap_property_support)
