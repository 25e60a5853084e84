# The Python module's C++ half (python/swap_arrays), where Python cannot look: where the
# points are read.
meshswap_test(test_swap_arrays test_swap_arrays.cpp)
target_link_libraries(test_swap_arrays PRIVATE meshswap_array_swap meshswap_gen)
