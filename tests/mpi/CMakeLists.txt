# meshswap-mpi under mpirun, as a user runs it: P = 1 is the serial run byte for byte; P = 2, 3,
# 4 give the threaded run's cells, one file for every P, the invariants kept; bad input, a
# killed rank.
meshswap_test(test_mpi_swap test_mpi_swap.cpp)
target_compile_definitions(test_mpi_swap PRIVATE MESHSWAP_BINARY="$<TARGET_FILE:meshswap>"
  MESHSWAP_MPI_BINARY="$<TARGET_FILE:meshswap-mpi>" MESHSWAP_MPIEXEC="${MESHSWAP_MPIEXEC}")
target_include_directories(test_mpi_swap PRIVATE ${PROJECT_SOURCE_DIR}/tests/client)
target_link_libraries(test_mpi_swap PRIVATE meshswap_io meshswap_property_support)
add_dependencies(test_mpi_swap meshswap meshswap-mpi)
