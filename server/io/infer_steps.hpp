#pragma once
// The steps of infer_boundary_classification (internal to io/).
#include <array>
#include <cstdint>
#include <vector>

#include "io/cell_facets.hpp"
#include "io/key_runs.hpp"

#include "io/mesh_data.hpp"

namespace meshswap::io::detail {

/// The "region" on the outer side of a boundary facet.
inline constexpr ModelRef kOutside{-1, -1};

/// Boundary and interface facets, each oriented outward from the cell of its sides[0].
struct InferredFacets {
  std::vector<std::uint32_t> vertices;         ///< dim per facet
  /// sides[0]: the region the facet is oriented out of (the smaller one of an interface);
  /// sides[1]: the other region, or kOutside.
  std::vector<std::array<ModelRef, 2>> sides;
  std::vector<int> face;                       ///< model face tag per facet, 1..face_count
  int face_count = 0;
};

/// Mesh ridges (3D edges, 2D vertices: key[1] = kNoVertex) where facets of different faces meet.
struct FeatureRidges {
  std::vector<std::array<std::uint32_t, 2>> keys;  ///< sorted by key
  std::vector<std::vector<int>> face_sets;         ///< sorted face tags around each ridge
};

/// Model edges (3D) and vertices made from the feature ridges.
struct InferredSkeleton {
  std::vector<std::uint32_t> model_vertices;  ///< mesh vertex of model vertex tag i+1, increasing
  std::vector<int> ridge_edge;                ///< 3D: model edge tag per feature ridge
  int edge_count = 0;
};

/// One (ridge, facet) incidence; ridges are 3D edges (sorted vertex pair) or 2D vertices.
struct RidgeEntry {
  std::array<std::uint32_t, 2> key;
  std::uint32_t facet;
};

/// Every ridge of every facet, sorted by key then facet.
std::vector<RidgeEntry> facet_ridges(const MeshData& mesh, const InferredFacets& facets);


/// Keeps the cells' regions if all are model entities of dimension dim, else puts every cell
/// on (dim, 1). Returns the region entities (with empty boundaries).
std::vector<ModelEntity> normalize_regions(MeshData& mesh);

/// infer_boundary_classification, given cell_facets_by_key(mesh) (the reader has it already:
/// inference reads the cells and leaves them as they are).
void infer_boundary_classification(MeshData& mesh, const CellFacets& cell_facets);

/// The facets on one cell, or on two cells of different regions, in order of (cell, local
/// facet); cell_facets is cell_facets_by_key(mesh).
InferredFacets collect_boundary_facets(const MeshData& mesh, const CellFacets& cell_facets);

/// Fills facets.face: components across ridges of facets with equal sides and normals within
/// kFlatnessToleranceDegrees.
void group_faces(const MeshData& mesh, InferredFacets& facets);

FeatureRidges find_feature_ridges(const MeshData& mesh, const InferredFacets& facets);

/// For every vertex, the sorted face tags of the facets touching it.
std::vector<std::vector<int>> faces_at_vertices(const MeshData& mesh, const InferredFacets& facets);

InferredSkeleton build_skeleton(const MeshData& mesh, const FeatureRidges& ridges,
                                const std::vector<std::vector<int>>& vertex_faces);

}  // namespace meshswap::io::detail
