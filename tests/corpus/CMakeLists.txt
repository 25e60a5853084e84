# The corpus test: mesh files written by the field's own tools (meshio, gmsh, CGAL), made at
# test time, read, swapped, and read back by the tool each came from.

# CGAL's Mesh_3 makes a two-material mesh and writes it with its own Medit writer; the same
# program reads Medit files back with CGAL. CGAL's headers are not held to our warnings.
add_executable(make_cgal_medit make_cgal_medit.cpp)
target_link_libraries(make_cgal_medit PRIVATE CGAL::CGAL)
