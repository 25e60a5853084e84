# Every third-party dependency, found once. All come from Debian 12 packages
# (cmake/install-deps.sh installs the missing ones).

find_package(PkgConfig REQUIRED)            # Debian's CapnProto config needs it
find_package(CapnProto CONFIG REQUIRED)
# CapnProto::capnp_tool names a path that does not exist on Debian; find the tool itself.
find_program(CAPNP_EXECUTABLE capnp REQUIRED)
find_program(CAPNPC_CXX_EXECUTABLE capnpc-c++ REQUIRED)

find_package(CGAL CONFIG REQUIRED)
find_package(GTest CONFIG REQUIRED)
find_package(benchmark CONFIG REQUIRED)
find_package(Threads REQUIRED)               # the parallel swap's std::jthread

# gmsh ships no CMake config: wrap the library and header in an imported target.
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR NAMES gmsh.h REQUIRED)
add_library(meshswap_gmsh INTERFACE IMPORTED)
target_link_libraries(meshswap_gmsh INTERFACE ${GMSH_LIBRARY})
target_include_directories(meshswap_gmsh SYSTEM INTERFACE ${GMSH_INCLUDE_DIR})

# Debian's python3: where Debian's numpy, meshio, pytest and pybind11 are (another python3,
# e.g. a user's own, may come first on PATH without them).
find_program(MESHSWAP_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)

# meshswap-mpi (mpi/): Open MPI and Zoltan (Trilinos' Debian package puts its header under
# trilinos/ and names its library trilinos_zoltan). The sanitized builds leave it out.
option(MESHSWAP_MPI "Build meshswap-mpi (mpi/): Open MPI and Zoltan" ON)
if(MESHSWAP_MPI)
  find_package(MPI COMPONENTS CXX REQUIRED)
  find_path(ZOLTAN_INCLUDE_DIR NAMES zoltan.h PATH_SUFFIXES trilinos REQUIRED)
  find_library(ZOLTAN_LIBRARY NAMES trilinos_zoltan zoltan REQUIRED)
  add_library(meshswap_zoltan INTERFACE IMPORTED)
  target_link_libraries(meshswap_zoltan INTERFACE ${ZOLTAN_LIBRARY} MPI::MPI_CXX)
  target_include_directories(meshswap_zoltan SYSTEM INTERFACE ${ZOLTAN_INCLUDE_DIR})
  find_program(MESHSWAP_MPIEXEC NAMES mpirun mpiexec REQUIRED)
endif()
