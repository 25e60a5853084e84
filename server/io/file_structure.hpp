#pragma once
// Structure checks run on a file's bytes before gmsh reads it (internal to io/). gmsh 4.8
// accepts many truncated or miscounted files silently and returns a shorter mesh (a msh file
// without its closing $End line, a msh 2.2 $Elements count below the real one, a msh 4.1
// header whose counts disagree with its blocks, any truncated Medit file); these checks make
// every such case an error ("truncated ..." / "... declares ... holds ..."). They also catch
// the faults on which gmsh 4.8 crashes (segmentation fault) instead of reporting them: an
// element on an undefined node (msh 2.2: node N+1 of 1..N; msh 4.1: node -1), a msh 4.1 node
// tag below 0 or above INT_MAX, out-of-range
// dimensions and tags (e.g. a $PhysicalNames dimension beyond int). Beyond that gmsh parses
// the content. (.vtk files are not read by gmsh: vtk_reader.hpp checks them as it reads.)
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>

#include "io/gmsh_model.hpp"

namespace meshswap::io::detail {

/// Nodes of an element of a gmsh type, or <= 0 if the type is unknown.
using NodesPerType = std::function<int(int)>;

/// .msh 2.x or 4.1, ASCII or binary (either byte order).
void check_msh_structure(std::string_view bytes, const std::filesystem::path& file, const NodesPerType& nodes_per_type);
/// What a 4.1 file's $PartitionedEntities opens with (a part of a partitioned mesh).
struct MshPartitions {
  std::uint64_t parts = 0;   ///< how many parts the whole mesh has
  std::uint64_t ghosts = 0;  ///< ghost entities listed
};

/// check_msh_structure, keeping what it reads: a 4.1 file's model as gmsh would give it, or
/// nullopt where gmsh is to read the file (msh41_collector.hpp); and, in *partitions, the
/// counts of its $PartitionedEntities (nullopt: the file has none).
std::optional<GmshModel> read_msh_structure(std::string_view bytes, const std::filesystem::path& file,
                                            const NodesPerType& nodes_per_type,
                                            std::optional<MshPartitions>* partitions = nullptr);
/// Medit .mesh (ASCII); rejects "Dimension 2", which gmsh 4.8 misreads.
void check_medit_structure(std::string_view bytes, const std::filesystem::path& file);

}  // namespace meshswap::io::detail
