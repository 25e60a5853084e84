#pragma once
// GmshCalls: every call meshswap makes into gmsh, made by a plugin of our own
// (libmeshswap_gmsh_calls.so, server/gmsh/) that is loaded on first use (internal to io/).
//
// gmsh's library pulls in ~80 more (OpenCASCADE, FLTK, X11, ...): loading them costs a
// program ~0.15 s at start. Linked to them, `meshswap --help` took 0.2 s; with the plugin,
// a program loads gmsh only when it reads a file our own readers do not take (.msh 2.2,
// .mesh, a .msh 4.1 file with what msh41_collector.hpp leaves to gmsh, an element type
// element_types.hpp does not list) or meshes a shape (gen/shapes.hpp).
//
// The plugin is found as a program's shared libraries are: by its name on the runpath (the
// build tree's lib/ while built, PREFIX/LIBDIR/meshswap once installed), or LD_LIBRARY_PATH;
// the environment variable MESHSWAP_GMSH_PLUGIN, if set, is its path instead.
// The table's calls never throw: a failure comes back as false with its reason, which the
// io side turns into the error of the call that needed it. The table and GmshModel are
// passed between two objects of one build (the loader refuses a table of another version).
#include <cstdint>
#include <string>

#include "io/gmsh_model.hpp"
#include "io/gmsh_shape.hpp"

namespace meshswap::io::detail {

/// Raised when the table changes shape; the loader refuses a plugin of another version.
inline constexpr int kGmshCallsVersion = 1;

struct GmshCalls {
  int version = 0;
  /// gmsh's one global state, started quietly (its messages go to its logger) and stopped.
  bool (*initialize)(std::string* reason) = nullptr;
  void (*finalize)() = nullptr;
  void (*clear_models)() = nullptr;
  /// gmsh::open of `file`, the model copied out into *model, and gmsh's models cleared
  /// before and after; false with gmsh's logged reason in *reason if gmsh fails.
  bool (*open_file)(const std::string& file, GmshModel* model, std::string* reason) = nullptr;
  /// gmsh's node count for an element type; 0 if gmsh knows no such type.
  int (*nodes_per_type)(int type) = nullptr;
  /// The shape meshed in a model of its own (removed after) and copied out into *model;
  /// the gmsh options it sets are restored.
  bool (*mesh_shape)(const GmshShape& shape, GmshModel* model, std::string* reason) = nullptr;
};

/// The plugin's table; loads the plugin on the first call (thread-safe). Throws
/// GmshUnavailable (gmsh_session.hpp) naming the plugin and the loader's reason if it cannot
/// be loaded.
const GmshCalls& gmsh_calls();

}  // namespace meshswap::io::detail

/// The plugin's one exported symbol (C linkage, so that dlsym finds it by this name).
extern "C" const meshswap::io::detail::GmshCalls* meshswap_gmsh_calls();
