# The command line, run as a user runs it: a child process, its exit code, stdout and stderr.
meshswap_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_cli meshswap)
target_link_libraries(test_cli PRIVATE meshswap_io meshswap_property_support)

# The block pattern's view over the database's Apis: the copy's reused ids, named right.
meshswap_test(test_block_swap_view test_block_swap_view.cpp)
target_link_libraries(test_block_swap_view PRIVATE meshswap_cli)

# A database without the optional cavity calls: the paper's pattern swaps it by createEnt and
# deleteEnt; the block pattern stops with the error.
meshswap_test(test_plain_calls test_plain_calls.cpp)
target_link_libraries(test_plain_calls PRIVATE meshswap_cli meshswap_gen)

# The block pattern's handle -> place table, against a std::unordered_map.
meshswap_test(test_handle_index test_handle_index.cpp)
target_link_libraries(test_handle_index PRIVATE meshswap_views)

# Every linkage gives the same output file (remote: a real server process).
meshswap_test(test_linkages test_linkages.cpp)
target_compile_definitions(test_linkages PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_linkages meshswap meshswap-server)

# The remote linkage under stress: processes killed mid-run, bad calls, a measure in another process.
meshswap_test(test_remote test_remote.cpp)
target_link_libraries(test_remote PRIVATE meshswap_cli)
target_compile_definitions(test_remote PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>"
  MESHSWAP_SERVER_BINARY="$<TARGET_FILE:meshswap-server>")
add_dependencies(test_remote meshswap meshswap-server)

# Bad mesh files through the command line, one table: exit code 3, a message naming the
# file, no output file; each run under a memory limit.
meshswap_test(test_bad_input_cli test_bad_input_cli.cpp)
target_compile_definitions(test_bad_input_cli PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_bad_input_cli meshswap)

# The server against garbage bytes, a hundred clients in a row (memory), and its sockets.
meshswap_test(test_faults test_faults.cpp)
target_link_libraries(test_faults PRIVATE meshswap_cli)
target_compile_definitions(test_faults PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>"
  MESHSWAP_SERVER_BINARY="$<TARGET_FILE:meshswap-server>")
add_dependencies(test_faults meshswap meshswap-server)

# OUT's format (--format, a .msh input's version kept), every linkage writing the same file.
meshswap_test(test_output_format test_output_format.cpp)
target_link_libraries(test_output_format PRIVATE meshswap_io)
target_compile_definitions(test_output_format PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_output_format meshswap meshswap-server)

# gmsh loaded only by the runs that need it, and a clear error when its plugin is missing.
meshswap_test(test_gmsh_loading test_gmsh_loading.cpp)
target_compile_definitions(test_gmsh_loading PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_gmsh_loading meshswap meshswap-server)
