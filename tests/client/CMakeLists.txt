# The command line, run as a user runs it: a child process, its exit code, stdout and stderr.
meshswap_test(test_cli test_cli.cpp)
target_compile_definitions(test_cli PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")
add_dependencies(test_cli meshswap)
