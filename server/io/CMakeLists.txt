# server/io: mesh files <-> MeshData (reading with our own readers or, for the rest, gmsh through
# its plugin (gmsh_calls.hpp); writing with our own writers).
add_library(meshswap_io STATIC
  gmsh_calls.cpp
  gmsh_session.cpp
  mesh_file_error.cpp
  # reading
  file_access.cpp
  text_scanner.cpp
  msh_scanner.cpp
  msh_sections.cpp
  msh_model_sections.cpp
  msh41_collector.cpp
  vtk_input.cpp
  vtk_reader.cpp
  vtk_mesh.cpp
  vtk_cell_types.cpp
  vtu_xml.cpp
  vtu_bytes.cpp
  vtu_binary.cpp
  vtu_arrays.cpp
  vtu_content.cpp
  medit_structure.cpp
  gmsh_load.cpp
  gmsh_convert.cpp
  read_mesh.cpp
  msh_part_read.cpp
  # checks and classification
  cell_facets.cpp
  facet_copies.cpp
  cell_geometry.cpp
  validate_shape.cpp
  validate_cells.cpp
  validate_classification.cpp
  validate_mesh_data.cpp
  infer_facets.cpp
  infer_ridges.cpp
  infer_classification.cpp
  # writing
  text_format.cpp
  output_file.cpp
  write_msh_entities.cpp
  write_msh.cpp
  write_msh22.cpp
  write_vtk_medit.cpp
  write_vtu.cpp
  write_mesh.cpp
  msh_part_write.cpp
  text_file.cpp
)
target_include_directories(meshswap_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# expat: the .vtu reader's XML; zlib: its compressed arrays.
find_package(EXPAT REQUIRED)
find_package(ZLIB REQUIRED)
target_link_libraries(meshswap_io PUBLIC meshswap_geometry ${CMAKE_DL_LIBS} PRIVATE meshswap_warnings EXPAT::EXPAT ZLIB::ZLIB)
# gmsh is the plugin's (server/gmsh), loaded by its file name on the runpath.
target_compile_definitions(meshswap_io PRIVATE MESHSWAP_GMSH_CALLS_PLUGIN="$<TARGET_FILE_NAME:meshswap_gmsh_calls>")
add_dependencies(meshswap_io meshswap_gmsh_calls)
