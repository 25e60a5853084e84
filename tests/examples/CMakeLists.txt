# The examples (examples/) run as a user runs them.
meshswap_test(test_examples test_examples.cpp)
target_include_directories(test_examples PRIVATE ${PROJECT_SOURCE_DIR}/tests/client)  # run_cli.hpp
target_compile_definitions(test_examples PRIVATE CGAL_SWAP_C3T3="$<TARGET_FILE:cgal_swap_c3t3>"
  MESHSWAP_BINARY="$<TARGET_FILE:meshswap>")  # run_cli.hpp names it
add_dependencies(test_examples cgal_swap_c3t3)
