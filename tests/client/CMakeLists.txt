# The command line, run as a user runs it: a child process, its exit code, stdout and stderr.
meshswap_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_cli meshswap)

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
