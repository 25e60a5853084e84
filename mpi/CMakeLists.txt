# mpi/: meshswap-mpi, the swap on the ranks of an MPI job (Open MPI), the mesh cut and moved
# between them by Zoltan. Built where both are found (cmake/install-deps.sh installs them).
add_executable(meshswap-mpi
  main.cpp
  distributed_rounds.cpp
  mesh_soup.cpp
  mpi_swap.cpp
  zoltan_parts.cpp
  face_check.cpp
  mesh_rest.cpp
  part_input.cpp
  part_output.cpp
  rank_quality.cpp
)
target_link_libraries(meshswap-mpi PRIVATE meshswap_cli meshswap_zoltan meshswap_warnings)
