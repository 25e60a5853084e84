# client/: the meshswap command line.
add_library(meshswap_cli STATIC
  cli_args.cpp
  cmd_generate.cpp
  cmd_stats.cpp
  cmd_swap.cpp
  degrade.cpp
  json_writer.cpp
  mesh_loading.cpp
  mesh_stats.cpp
  swap_report.cpp
  swap_run.cpp
)
target_include_directories(meshswap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(meshswap_cli
  PUBLIC meshswap_db meshswap_io meshswap_gen meshswap_quality meshswap_swap
  PRIVATE meshswap_warnings)

add_executable(meshswap main.cpp)
target_link_libraries(meshswap PRIVATE meshswap_cli meshswap_warnings)
