cmake_minimum_required(VERSION 3.25)
# C is needed by Debian's CapnProto package (its libatomic check compiles C).
project(meshswap VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
option(MESHSWAP_PYTHON_MODULE "Build the Python module (python/)" ON)
# The module is a shared object that takes in our static libraries: they must be PIC.
if(MESHSWAP_PYTHON_MODULE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
# CTest before the dependencies: CGAL's config declares BUILD_TESTING OFF otherwise.
include(CTest)
include(GNUInstallDirs)
include(Warnings)
include(Sanitizers)
include(Dependencies)
include(MeshswapGlue)

# The plugins (server/gmsh) are found as shared libraries are, on each program's runpath: the
# build tree's lib/ while built, PREFIX/LIBDIR/meshswap once installed (cmake/Package.cmake).
set(MESHSWAP_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib)
list(APPEND CMAKE_BUILD_RPATH ${MESHSWAP_PLUGIN_DIR})

# One-way layering (see DESIGN.md): swap <- server <- client; tests and bench tie them.
add_subdirectory(swap)
add_subdirectory(generated)
add_subdirectory(server)
add_subdirectory(client)
if(MESHSWAP_MPI)
  add_subdirectory(mpi)
endif()
add_subdirectory(examples)
# The Python module (python/); not in the sanitized build (an instrumented module would need
# the sanitizer's runtime preloaded into the interpreter).
if(MESHSWAP_PYTHON_MODULE)
  add_subdirectory(python)
endif()
# Benchmarks and the paper reproduction; the sanitized build leaves them out.
option(MESHSWAP_BENCH "Build the benchmarks (bench/)" ON)
if(MESHSWAP_BENCH)
  add_subdirectory(bench)
endif()

include(Package)  # cmake --install: the programs, the kernels, the glue, a CMake package

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

option(MESHSWAP_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(MESHSWAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
