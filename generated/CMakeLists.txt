# generated/: the glue, produced from idl/ by the build and never edited by hand.
#   plugin/   capnpc-meshswap, the capnp compiler plugin that writes it
#   runtime/  meshswap_glue_runtime, the hand-written support it calls
#   meshswap_idl: capnp's code and the glue of the project's schemas
add_subdirectory(plugin)
add_subdirectory(runtime)

set(MESHSWAP_IDL_DIR ${PROJECT_SOURCE_DIR}/idl)
set(meshswap_schemas)
foreach(name mesh geom rel swap service)
  if(EXISTS ${MESHSWAP_IDL_DIR}/${name}.capnp)
    list(APPEND meshswap_schemas ${MESHSWAP_IDL_DIR}/${name}.capnp)
  endif()
endforeach()
if(meshswap_schemas)
  meshswap_add_glue(meshswap_idl SRC_PREFIX ${MESHSWAP_IDL_DIR} SCHEMAS ${meshswap_schemas})
  # Installed (cmake/Package.cmake): the glue of the project's schemas, for clients of the server.
  set_target_properties(meshswap_idl PROPERTIES EXPORT_NAME glue)
  get_target_property(glue_headers meshswap_idl MESHSWAP_GLUE_HEADERS)
  install(FILES ${glue_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshswap/glue)
  install(FILES ${meshswap_schemas} DESTINATION ${CMAKE_INSTALL_DATADIR}/meshswap/idl)
endif()
