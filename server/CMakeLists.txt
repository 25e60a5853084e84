# server/: the mesh database (db/), mesh files (io/, and gmsh/: the plugin through which io/
# calls gmsh), mesh generation (gen/), the IDL's interfaces on the database (api/), and the
# server process (service/).
add_subdirectory(gmsh)
add_subdirectory(io)
add_subdirectory(gen)
add_subdirectory(db)
add_subdirectory(cgal)
add_subdirectory(api)
add_subdirectory(service)
