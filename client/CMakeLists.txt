# client/: the meshswap command line, and the swap's views over the IDL's interfaces.
add_library(meshswap_views STATIC
  views/api_swap_view.cpp
  views/block_swap_view.cpp
  views/local_mesh.cpp
  views/mesh_mirror.cpp
)
target_include_directories(meshswap_views PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_views PUBLIC meshswap_idl meshswap_swap PRIVATE meshswap_warnings)

add_library(meshswap_cli STATIC
  cgal_run.cpp
  cli_args.cpp
  cmd_generate.cpp
  cmd_stats.cpp
  cmd_swap.cpp
  failure.cpp
  degrade.cpp
  json_writer.cpp
  linkage.cpp
  mesh_loading.cpp
  mesh_stats.cpp
  remote_run.cpp
  spawned_server.cpp
  swap_options.cpp
  swap_report.cpp
  swap_run.cpp
  terminal_steps.cpp
)
target_include_directories(meshswap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_cli
  PUBLIC meshswap_db meshswap_cgal meshswap_cgal_idl meshswap_io meshswap_gen meshswap_quality meshswap_swap meshswap_views meshswap_service
  PRIVATE meshswap_warnings)

add_executable(meshswap main.cpp)
target_link_libraries(meshswap PRIVATE meshswap_cli meshswap_warnings)
# meshswap swap --spawn-server runs the server found beside this binary.
add_dependencies(meshswap meshswap-server)
