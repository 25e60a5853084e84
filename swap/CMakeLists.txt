# swap/: geometry, quality measures and (later) the swap kernels. Depends on nothing of ours.
add_library(meshswap_geometry
  geometry/predicates.cpp
)
target_include_directories(meshswap_geometry PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshswap/swap>)
target_link_libraries(meshswap_geometry PUBLIC CGAL::CGAL PRIVATE meshswap_warnings)

# Cell quality measures and the quality summary of a flat-array mesh.
add_library(meshswap_quality STATIC
  quality/angles.cpp
  quality/delaunay.cpp
  quality/facets.cpp
  quality/flat_mesh.cpp
  quality/summary.cpp
  quality/table.cpp
)
target_include_directories(meshswap_quality PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshswap/swap>)
target_link_libraries(meshswap_quality PUBLIC meshswap_geometry PRIVATE meshswap_warnings)

# The swap kernels: criteria, decisions, and the swappers (templates over a mesh view).
add_library(meshswap_swap STATIC
  criteria/criterion.cpp
  swap2d/decide.cpp
  swap3d/face_shape.cpp
  swap3d/tet_measure.cpp
  swap3d/edge_ring.cpp
  swap3d/face_removal.cpp
  swap3d/ring_dp.cpp
  swap3d/ring_tables.cpp
  swap3d/ring_triangle.cpp
  parallel/patch_cut.cpp
  parallel/patch_rounds.cpp
  parallel/tet_patch.cpp
)
target_include_directories(meshswap_swap PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshswap/swap>)
target_link_libraries(meshswap_swap PUBLIC meshswap_quality Threads::Threads PRIVATE meshswap_warnings)

# Installed (cmake/Package.cmake): the kernels and their headers, for a database of one's own.
set_target_properties(meshswap_geometry PROPERTIES EXPORT_NAME geometry)
set_target_properties(meshswap_quality PROPERTIES EXPORT_NAME quality)
set_target_properties(meshswap_swap PROPERTIES EXPORT_NAME swap)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshswap/swap
  FILES_MATCHING PATTERN "*.hpp")
