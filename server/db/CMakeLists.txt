# meshswap_db: the mesh database (compact arrays, stable handles, sets, tags, classification).
add_library(meshswap_db STATIC
  convert.cpp
  entity_sets.cpp
  error.cpp
  cavity_check.cpp
  facet_index.cpp
  geom_model.cpp
  mesh_db.cpp
  mesh_db_query.cpp
  native_scope.cpp
  native_view_2d.cpp
  tag_store.cpp
  validate.cpp
)
target_include_directories(meshswap_db PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(meshswap_db PUBLIC meshswap_geometry meshswap_io meshswap_glue_runtime PRIVATE meshswap_warnings)  # io: MeshData and its facet sort
