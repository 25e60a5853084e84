# One test executable per layer, mirroring the tree; ctest lists each GoogleTest case.
include(GoogleTest)

# A test executable's sources compile as one unit (UNITY_BUILD): the headers they share are
# parsed once, which is most of the suite's build time. A source that must stay a unit of its
# own says so with SKIP_UNITY_BUILD_INCLUSION.
function(meshswap_test name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock meshswap_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 ENVIRONMENT "MESHSWAP_SHARED_DATA=${MESHSWAP_SHARED_DATA}")
endfunction()

# The paper's test meshes live beside the project, never in it; tests skip when absent.
get_filename_component(MESHSWAP_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_subdirectory(swap)
add_subdirectory(generated)
add_subdirectory(server)
# Under AddressSanitizer a process cannot run with a small RLIMIT_AS (its shadow memory is
# reserved up front), and test_server_io_limits runs every case under one: it is left out
# of the sanitized build, and its placeholder test excluded by the test preset `sanitize`.
if(MESHSWAP_SANITIZE MATCHES "address" AND TARGET test_server_io_limits)
  set_target_properties(test_server_io_limits PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
add_subdirectory(client)
if(TARGET meshswap_array_swap)
  add_subdirectory(python)
endif()
if(MESHSWAP_MPI)
  add_subdirectory(mpi)
endif()
if(MESHSWAP_BENCH)
  add_subdirectory(bench)   # runs the bench/ programs
endif()
add_subdirectory(property)
add_subdirectory(examples)
add_subdirectory(corpus)
add_subdirectory(package)
