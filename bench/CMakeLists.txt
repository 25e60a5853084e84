# bench/: measurements. Timing goals live here, never in tests. The programs are built into
# the build's client/ folder, beside meshswap-server, which they spawn for the remote linkage.
#   meshswap-linkage-times: every linkage and call pattern against native, side by side.
add_executable(meshswap-linkage-times linkage_times.cpp)
target_link_libraries(meshswap-linkage-times PRIVATE meshswap_cli meshswap_warnings)
# It spawns the meshswap-server found beside it.
set_target_properties(meshswap-linkage-times PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
add_dependencies(meshswap-linkage-times meshswap-server)

# Google Benchmark: whole swaps and the interface calls, per linkage.
add_executable(bench_swap bench_swap.cpp)
target_link_libraries(bench_swap PRIVATE meshswap_cli benchmark::benchmark meshswap_warnings)
set_target_properties(bench_swap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
add_executable(bench_calls bench_calls.cpp)
target_link_libraries(bench_calls PRIVATE meshswap_cli benchmark::benchmark meshswap_warnings)
set_target_properties(bench_calls PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
add_dependencies(bench_calls meshswap-server)

# Google Benchmark: our hand-written containers and algorithms beside the libraries' (Boost,
# KJ, std) that could replace them.
add_executable(bench_support bench_support.cpp)
target_link_libraries(bench_support PRIVATE meshswap_swap meshswap_io CapnProto::kj benchmark::benchmark meshswap_warnings)
set_target_properties(bench_support PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)

# The whole run outside the swap, phase by phase (read, check, database, stats, write).
add_executable(meshswap-read-phases read_phases.cpp)
target_link_libraries(meshswap-read-phases PRIVATE meshswap_cli meshswap_warnings)
set_target_properties(meshswap-read-phases PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)

# gmsh's own reader and writer, timed as meshswap-read-phases times ours (bench/io_throughput.sh).
add_executable(meshswap-gmsh-io-times gmsh_io_times.cpp)
target_link_libraries(meshswap-gmsh-io-times PRIVATE meshswap_gmsh meshswap_warnings)
set_target_properties(meshswap-gmsh-io-times PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/client)
