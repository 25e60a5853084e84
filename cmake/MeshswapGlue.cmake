# meshswap_add_glue(<target> SCHEMAS <a.capnp>... [SRC_PREFIX <dir>])
#
# Compiles the schemas with capnpc-c++ and capnpc-meshswap (one capnp run for all of them, so
# that imports among them are seen) into ${CMAKE_CURRENT_BINARY_DIR}/<target>/, and builds a
# STATIC library <target> of the generated code. Code linking it includes "a.capnp.h" and
# "a.glue.hpp". Editing a schema or the plugin regenerates.
#
# SRC_PREFIX (default: the current source dir) is stripped from the schema paths to name the
# generated files (a schema at <prefix>/sub/a.capnp gives sub/a.capnp.h, sub/a.glue.hpp).
function(meshswap_add_glue target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "SRC_PREFIX" "SCHEMAS")
  if(NOT arg_SCHEMAS)
    message(FATAL_ERROR "meshswap_add_glue(${target}): no SCHEMAS")
  endif()
  if(NOT arg_SRC_PREFIX)
    set(arg_SRC_PREFIX ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  get_filename_component(prefix "${arg_SRC_PREFIX}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/${target})

  set(schemas)
  set(headers)
  set(sources)
  foreach(schema IN LISTS arg_SCHEMAS)
    get_filename_component(schema "${schema}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    file(RELATIVE_PATH relative ${prefix} ${schema})
    if(relative MATCHES "^\\.\\./")
      message(FATAL_ERROR "meshswap_add_glue(${target}): ${schema} is not under ${prefix}")
    endif()
    string(REGEX REPLACE "\\.capnp$" "" stem ${relative})
    list(APPEND schemas ${schema})
    list(APPEND headers ${out_dir}/${relative}.h ${out_dir}/${stem}.glue.hpp)
    list(APPEND sources ${out_dir}/${relative}.c++ ${out_dir}/${stem}.glue.cpp)
  endforeach()

  add_custom_command(
    OUTPUT ${headers} ${sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${out_dir}
    COMMAND ${CAPNP_EXECUTABLE} compile
      --src-prefix=${prefix}
      -I${CAPNP_INCLUDE_DIRECTORY}
      -o${CAPNPC_CXX_EXECUTABLE}:${out_dir}
      -o$<TARGET_FILE:capnpc-meshswap>:${out_dir}
      ${schemas}
    DEPENDS ${schemas} capnpc-meshswap
    WORKING_DIRECTORY ${prefix}
    COMMENT "Generating Cap'n Proto code and glue for ${target}"
    VERBATIM)

  add_library(${target} STATIC ${sources} ${headers})
  # SYSTEM: capnpc-c++'s headers are not held to our warnings where they are included.
  target_include_directories(${target} SYSTEM PUBLIC $<BUILD_INTERFACE:${out_dir}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/meshswap/glue>)
  set_target_properties(${target} PROPERTIES MESHSWAP_GLUE_HEADERS "${headers}")
  target_link_libraries(${target}
    PUBLIC CapnProto::capnp-rpc meshswap_glue_runtime
    PRIVATE meshswap_warnings)
endfunction()
