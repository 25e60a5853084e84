# The generated glue, through every layer, on a probe schema that uses every supported shape
# (glue_probe.capnp, which imports glue_probe_base.capnp).
meshswap_add_glue(glue_probe_idl SCHEMAS glue_probe_base.capnp glue_probe.capnp)

meshswap_test(test_generated
  probe_connection.cpp
  test_api_shapes.cpp
  test_capabilities.cpp
  test_counting.cpp
  test_errors.cpp
  test_round_trip.cpp
  test_streaming.cpp
)
target_link_libraries(test_generated PRIVATE glue_probe_idl)

# The plugin refuses what the glue does not support, naming file, interface, method and field.
set(rejected_dir ${CMAKE_CURRENT_SOURCE_DIR}/rejected)
set(rejected_out ${CMAKE_CURRENT_BINARY_DIR}/rejected)
file(MAKE_DIRECTORY ${rejected_out})
function(glue_rejection_test schema expected)
  add_test(NAME glue_rejects_${schema}
    COMMAND ${CAPNP_EXECUTABLE} compile --src-prefix=${rejected_dir} -I${CAPNP_INCLUDE_DIRECTORY}
      -o$<TARGET_FILE:capnpc-meshswap>:${rejected_out} ${rejected_dir}/${schema}.capnp)
  set_tests_properties(glue_rejects_${schema} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
endfunction()
set(bad_method "interface Bad, method take")
glue_rejection_test(struct_param "struct_param.capnp: ${bad_method}, param 'point': struct Point is not supported")
glue_rejection_test(list_of_bool "list_of_bool.capnp: ${bad_method}, result 'flags': List\\(Bool\\) is not supported")
glue_rejection_test(list_of_text "list_of_text.capnp: ${bad_method}, param 'names': List\\(Text\\) is not supported")
glue_rejection_test(list_of_lists "list_of_lists.capnp: ${bad_method}, param 'rows': List\\(List\\(Int32\\)\\) is not supported")
glue_rejection_test(any_pointer "any_pointer.capnp: ${bad_method}, param 'thing': AnyPointer is not supported")
glue_rejection_test(generic_method "generic_method.capnp: ${bad_method}: generic methods are not supported")
glue_rejection_test(generic_interface "generic_interface.capnp: interface Bad: generic interfaces are not supported")
glue_rejection_test(union_result "union_result.capnp: ${bad_method}, results: unions are not supported")
glue_rejection_test(reserved_name "reserved_name.capnp: interface Bad, method reset: the name is taken")
