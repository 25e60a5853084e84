# swap/: geometry, quality measures and (later) the swap kernels. Depends on nothing of ours.
add_library(meshswap_geometry
  geometry/predicates.cpp
)
target_include_directories(meshswap_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_geometry PUBLIC CGAL::CGAL PRIVATE meshswap_warnings)
