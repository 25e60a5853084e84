# capnpc-meshswap: the Cap'n Proto compiler plugin that writes the glue (see README.md).
add_executable(capnpc-meshswap
  code_writer.cpp
  emit_api.cpp
  emit_common.cpp
  emit_counting.cpp
  emit_files.cpp
  emit_forwarding.cpp
  emit_skeleton.cpp
  emit_stub.cpp
  main.cpp
  naming.cpp
  schema_reader.cpp
  type_mapping.cpp
)
target_link_libraries(capnpc-meshswap PRIVATE CapnProto::capnp meshswap_warnings)
