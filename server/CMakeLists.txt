# server/: the mesh database (db/), mesh files (io/), mesh generation (gen/).
add_subdirectory(io)
add_subdirectory(gen)
add_subdirectory(db)
