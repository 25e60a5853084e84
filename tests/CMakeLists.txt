# One test executable per layer, mirroring the tree; ctest lists each GoogleTest case.
include(GoogleTest)

function(meshswap_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock meshswap_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 900 ENVIRONMENT "MESHSWAP_SHARED_DATA=${MESHSWAP_SHARED_DATA}")
endfunction()

# The paper's test meshes live beside the project, never in it; tests skip when absent.
get_filename_component(MESHSWAP_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

add_subdirectory(swap)
add_subdirectory(generated)
add_subdirectory(server)
add_subdirectory(client)
add_subdirectory(bench)
