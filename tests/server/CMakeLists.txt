add_subdirectory(io)
add_subdirectory(gen)
add_subdirectory(db)
add_subdirectory(api)
