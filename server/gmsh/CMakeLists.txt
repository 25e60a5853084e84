# server/gmsh: the plugin that makes every call into gmsh (io/gmsh_calls.hpp says which), loaded
# by a program when it first needs gmsh, so that programs start without gmsh's ~80 libraries.
# Built into the build tree's lib/ (on every program's build runpath, CMakeLists.txt) and
# installed into LIBDIR/meshswap (cmake/Package.cmake).
add_library(meshswap_gmsh_calls MODULE
  gmsh_plugin.cpp
  gmsh_read.cpp
  gmsh_shapes.cpp
  ../io/text_format.cpp  # excerpt(), for gmsh's logged reasons; io/ compiles it too
)
# Headers only of io/ and swap/ (GmshModel, MeshData's parts, the huge-page allocator): the
# plugin links none of our libraries, so nothing of ours is in the process twice.
target_include_directories(meshswap_gmsh_calls PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
  ${PROJECT_SOURCE_DIR}/swap)
target_link_libraries(meshswap_gmsh_calls PRIVATE meshswap_gmsh meshswap_warnings)
set_target_properties(meshswap_gmsh_calls PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MESHSWAP_PLUGIN_DIR})
# Every symbol resolved when linked, not when loaded; a sanitizer's runtime is the program's
# (clang links it into the executable), so not there.
if(NOT MESHSWAP_SANITIZE)
  target_link_options(meshswap_gmsh_calls PRIVATE -Wl,--no-undefined)
endif()
