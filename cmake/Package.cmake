# cmake --install <build> --prefix DIR: the programs, the swap kernels with their headers
# (meshswap::swap, over a mesh database of one's own: swap/swap2d/edge_swap_view.hpp and
# swap/swap3d/swap_view_3d.hpp say what a view must offer) and the IDL's generated glue
# (meshswap::glue, for clients of meshswap-server), with a CMake package:
#   find_package(meshswap CONFIG REQUIRED)
#   target_link_libraries(app PRIVATE meshswap::swap)
include(CMakePackageConfigHelpers)

install(TARGETS meshswap meshswap-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# gmsh's plugin (server/gmsh) in LIBDIR/meshswap, found from the programs by a runpath relative
# to them, so that the installed tree may be moved whole.
set(meshswap_plugin_install_dir ${CMAKE_INSTALL_LIBDIR}/meshswap)
install(TARGETS meshswap_gmsh_calls LIBRARY DESTINATION ${meshswap_plugin_install_dir})
file(RELATIVE_PATH meshswap_bin_to_plugins /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${meshswap_plugin_install_dir})
set_target_properties(meshswap meshswap-server PROPERTIES INSTALL_RPATH "$ORIGIN/${meshswap_bin_to_plugins}")
# meshswap_warnings rides along: our static libraries name it (link-only) in their interface.
install(TARGETS meshswap_geometry meshswap_quality meshswap_swap meshswap_glue_runtime meshswap_idl meshswap_warnings
  EXPORT meshswapTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(meshswap_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/meshswap)
install(EXPORT meshswapTargets NAMESPACE meshswap:: DESTINATION ${meshswap_package_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/meshswapConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/meshswapConfig.cmake INSTALL_DESTINATION ${meshswap_package_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/meshswapConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/meshswapConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/meshswapConfigVersion.cmake
  DESTINATION ${meshswap_package_dir})
