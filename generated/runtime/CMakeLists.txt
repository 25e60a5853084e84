# meshswap_glue_runtime: the hand-written support the generated glue calls (errors, waiting,
# serving, value copies, call statistics).
add_library(meshswap_glue_runtime STATIC
  serve.cpp
  stream_calls.cpp
  wait_scope.cpp
  wire_error.cpp
  wire_values.cpp
)
target_include_directories(meshswap_glue_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshswap/glue>)
target_link_libraries(meshswap_glue_runtime
  PUBLIC CapnProto::capnp-rpc CapnProto::kj-async
  PRIVATE meshswap_warnings)

set_target_properties(meshswap_glue_runtime PROPERTIES EXPORT_NAME glue_runtime)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshswap/glue/runtime
  FILES_MATCHING PATTERN "*.hpp")
