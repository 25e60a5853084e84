# The installed package, used by an outside project (consumer/): cmake --install, then a
# project of its own finds it with find_package(meshswap) and builds and runs against it.
# Not in the sanitized build: its libraries need the sanitizer's runtime in every program.
if(NOT MESHSWAP_SANITIZE)
  set(with_python "")
  if(MESHSWAP_PYTHON_MODULE)
    set(with_python --python)
  endif()
  add_test(NAME Package.AnOutsideProjectBuildsAndRunsAgainstTheInstalledTree
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer
      ${with_python})
  set_tests_properties(Package.AnOutsideProjectBuildsAndRunsAgainstTheInstalledTree PROPERTIES TIMEOUT 600)
endif()
