# meshswap_service: the Service and Swap interfaces a server offers; meshswap-server, the
# process that serves them (built beside the meshswap command, which can spawn it).
add_library(meshswap_service STATIC
  address.cpp
  mesh_service.cpp
  swap_service.cpp
)
target_include_directories(meshswap_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_service PUBLIC meshswap_server_api meshswap_swap PRIVATE meshswap_warnings)

add_executable(meshswap-server server_main.cpp)
target_link_libraries(meshswap-server PRIVATE meshswap_service meshswap_cgal_idl meshswap_warnings)
set_target_properties(meshswap-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
