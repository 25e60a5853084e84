# An outside project that uses an installed meshswap (tests/package/CMakeLists.txt builds it
# against `cmake --install`'s tree and runs it).
cmake_minimum_required(VERSION 3.25)
project(meshswap_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(meshswap CONFIG REQUIRED)

# The 2D swap on a triangle mesh kept in this program's own arrays (a database of its own).
add_executable(own_mesh_delaunay own_mesh_delaunay.cpp)
target_link_libraries(own_mesh_delaunay PRIVATE meshswap::swap)

# A client of meshswap-server through the generated glue.
add_executable(glue_client glue_client.cpp)
target_link_libraries(glue_client PRIVATE meshswap::glue)
