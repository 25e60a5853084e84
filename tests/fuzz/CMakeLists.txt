# tests/fuzz: libFuzzer targets (clang only), built when MESHSWAP_FUZZ is ON. See README.md.
#   fuzz_msh_structure, fuzz_vtk_structure, fuzz_medit_structure   the structure checks on bytes
#   fuzz_vtu_structure  the .vtu reader on bytes
#   fuzz_read_mesh      the whole reader (structure check, gmsh, checks) on a temporary file
#   fuzz_mesh_checks    the checks and classification read_mesh runs on what gmsh produced
#   fuzz_mesh_dispatch  MeshSkeleton over DbMesh, fed calls built from the input
#   fuzz_rpc_wire       the same skeleton behind capnp's two-party RPC, fed raw framed messages
# fuzz_seeds writes the committed seed corpora (corpus/<target>/); run.sh runs the targets.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "MESHSWAP_FUZZ needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
endif()

# Coverage feedback from the code under test, not only from the targets: the libraries the
# targets exercise get libFuzzer's instrumentation (no runtime of its own: the sanitizer
# runtime, or libFuzzer's in a fuzz target, provides the callbacks).
set(meshswap_fuzz_instrumented
  meshswap_io meshswap_db meshswap_server_api meshswap_idl meshswap_glue_runtime meshswap_geometry)
foreach(lib IN LISTS meshswap_fuzz_instrumented)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()

function(meshswap_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE meshswap_warnings)
endfunction()

meshswap_fuzz_target(fuzz_msh_structure fuzz_structure.cpp)
target_compile_definitions(fuzz_msh_structure PRIVATE MESHSWAP_FUZZ_FORMAT=0)
meshswap_fuzz_target(fuzz_vtk_structure fuzz_structure.cpp)
target_compile_definitions(fuzz_vtk_structure PRIVATE MESHSWAP_FUZZ_FORMAT=1)
meshswap_fuzz_target(fuzz_medit_structure fuzz_structure.cpp)
target_compile_definitions(fuzz_medit_structure PRIVATE MESHSWAP_FUZZ_FORMAT=2)
meshswap_fuzz_target(fuzz_vtu_structure fuzz_structure.cpp)
target_compile_definitions(fuzz_vtu_structure PRIVATE MESHSWAP_FUZZ_FORMAT=3)
foreach(t fuzz_msh_structure fuzz_vtk_structure fuzz_medit_structure fuzz_vtu_structure)
  target_link_libraries(${t} PRIVATE meshswap_io meshswap_gmsh)
endforeach()

meshswap_fuzz_target(fuzz_read_mesh fuzz_read_mesh.cpp)
target_link_libraries(fuzz_read_mesh PRIVATE meshswap_server_api)

meshswap_fuzz_target(fuzz_mesh_checks fuzz_mesh_checks.cpp)
target_link_libraries(fuzz_mesh_checks PRIVATE meshswap_server_api)

# The fixture the dispatch targets and fuzz_seeds share, compiled once (no coverage
# instrumentation: it is set-up, not code under test).
add_library(meshswap_fuzz_fixture OBJECT fuzz_mesh_fixture.cpp)
target_link_libraries(meshswap_fuzz_fixture PUBLIC meshswap_server_api PRIVATE meshswap_warnings)

meshswap_fuzz_target(fuzz_mesh_dispatch fuzz_mesh_dispatch.cpp)
target_link_libraries(fuzz_mesh_dispatch PRIVATE meshswap_fuzz_fixture)

meshswap_fuzz_target(fuzz_rpc_wire fuzz_rpc_wire.cpp)
target_link_libraries(fuzz_rpc_wire PRIVATE meshswap_fuzz_fixture)

# Not a fuzz target: writes the seed corpora (run by hand; its output is committed).
add_executable(fuzz_seeds fuzz_seeds.cpp)
find_package(ZLIB REQUIRED)  # the .vtu seeds' zlib arrays (vtu_test_writer.hpp)
target_link_libraries(fuzz_seeds PRIVATE meshswap_fuzz_fixture meshswap_gmsh meshswap_warnings ZLIB::ZLIB)  # gmsh: it rewrites seeds with gmsh
