# bench/: measurements. Timing goals live here, never in tests.
#   meshswap-linkage-times: every linkage and call pattern against native, side by side.
add_executable(meshswap-linkage-times linkage_times.cpp)
target_link_libraries(meshswap-linkage-times PRIVATE meshswap_cli meshswap_warnings)
# It spawns the meshswap-server found beside it.
set_target_properties(meshswap-linkage-times PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
add_dependencies(meshswap-linkage-times meshswap-server)
