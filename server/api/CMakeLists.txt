# meshswap_server_api: the IDL's Mesh, Model and Relations implemented on the database.
add_library(meshswap_server_api STATIC
  background_job.cpp
  cavity_lists.cpp
  db_mesh.cpp
  db_mesh_cavities.cpp
  db_mesh_edit.cpp
  db_mesh_files.cpp
  db_mesh_tags.cpp
  db_model.cpp
  idl_types.cpp
  mesh_file.cpp
)
target_include_directories(meshswap_server_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(meshswap_server_api PUBLIC meshswap_db meshswap_io meshswap_idl Threads::Threads PRIVATE meshswap_warnings)
