foreach(part ${MESHSWAP_DEV_PARTS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)  # TEMP while parts are written
    add_subdirectory(${part})
  endif()
endforeach()
