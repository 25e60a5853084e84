#pragma once
// The plugin's calls (io/gmsh_calls.hpp says what each does); they may throw, and the table
// (gmsh_plugin.cpp) turns what they throw into a reason.
#include <string>

#include "io/gmsh_model.hpp"
#include "io/gmsh_shape.hpp"

namespace meshswap::gmsh_plugin {

using io::detail::GmshModel;

/// Every entity's nodes and elements, the physical groups and the element types' names.
GmshModel copy_current_model();
/// gmsh::open of `file` and its model copied out; std::runtime_error with gmsh's logged
/// reason if gmsh fails.
GmshModel open_file(const std::string& file);
int nodes_per_type(int type);
GmshModel mesh_shape(const io::GmshShape& shape);

}  // namespace meshswap::gmsh_plugin
