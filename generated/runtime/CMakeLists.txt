# meshswap_glue_runtime: the hand-written support the generated glue calls (errors, waiting,
# serving, value copies, call statistics).
add_library(meshswap_glue_runtime STATIC
  serve.cpp
  stream_calls.cpp
  wait_scope.cpp
  wire_error.cpp
  wire_values.cpp
)
target_include_directories(meshswap_glue_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_glue_runtime
  PUBLIC CapnProto::capnp-rpc CapnProto::kj-async
  PRIVATE meshswap_warnings)
