#include "mesh_soup.hpp"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <utility>

#include "cell_faces.hpp"
#include "support/vertex_tuple_order.hpp"

namespace meshswap::mpi {

namespace {

using Key = FaceKey;

// The mesh's listed facets by their lowest vertex (a vertex has few): facet k's other two
// vertices, rising, in entries[first[v] .. first[v + 1]).
class FacetsByVertex {
 public:
  explicit FacetsByVertex(const io::MeshData& mesh) : first_(mesh.vertex_count() + 1, 0) {
    const std::size_t n = mesh.facet_count();
    std::vector<Key> keys(n);
    for (std::size_t k = 0; k < n; ++k) {
      keys[k] = swap::rising<3>({mesh.facets[3 * k], mesh.facets[3 * k + 1], mesh.facets[3 * k + 2]});
      ++first_[keys[k][0] + 1];
    }
    for (std::size_t v = 1; v < first_.size(); ++v) first_[v] += first_[v - 1];
    entries_.resize(n);
    std::vector<std::size_t> next(first_.begin(), first_.end() - 1);
    for (std::size_t k = 0; k < n; ++k) entries_[next[keys[k][0]]++] = {keys[k][1], keys[k][2], k};
  }

  /// The listed facet with these vertices (rising), or npos.
  std::size_t find(const Key& key) const {
    for (std::size_t e = first_[key[0]]; e < first_[key[0] + 1]; ++e) {
      if (entries_[e].b == key[1] && entries_[e].c == key[2]) return entries_[e].facet;
    }
    return npos;
  }
  static constexpr std::size_t npos = ~std::size_t{0};

 private:
  struct Entry {
    std::uint32_t b, c;
    std::size_t facet;
  };
  std::vector<std::size_t> first_;
  std::vector<Entry> entries_;
};

}  // namespace

std::vector<io::ModelRef> soup_models(const io::MeshData& rest) {
  std::vector<io::ModelRef> models;
  for (const io::ModelEntity& e : rest.model)
    if (e.ref.dim == 2 || e.ref.dim == 3) models.push_back(e.ref);
  return models;
}

swap::TetSoup soup_of_cells(const io::MeshData& rest, const std::vector<std::uint32_t>& cells,
                            const std::vector<io::ModelRef>& classes, const std::vector<std::uint64_t>* ids,
                            const std::vector<io::ModelRef>& models) {
  std::map<io::ModelRef, std::int32_t> number;
  for (std::size_t m = 0; m < models.size(); ++m) number[models[m]] = static_cast<std::int32_t>(m);
  std::vector<std::int32_t> facet_model(rest.facet_count());
  for (std::size_t k = 0; k < facet_model.size(); ++k) facet_model[k] = number.at(rest.facet_class[k]);
  const FacetsByVertex facets(rest);
  swap::TetSoup soup;
  for (const io::ModelRef& m : models) soup.model_dims.push_back(m.dim);
  const std::size_t count = classes.size();
  soup.reserve(count);
  for (std::size_t c = 0; c < count; ++c) {
    const std::array<std::uint32_t, 4> v{cells[4 * c], cells[4 * c + 1], cells[4 * c + 2], cells[4 * c + 3]};
    const std::int32_t region = number.at(classes[c]);
    std::array<std::int32_t, 4> faces{};
    for (int i = 0; i < 4; ++i) {
      const std::size_t k = facets.find(face_key(v, i));
      faces[static_cast<std::size_t>(i)] = k == FacetsByVertex::npos ? region : facet_model[k];
    }
    soup.push_back(v, region, faces, ids ? (*ids)[c] : c);
  }
  return soup;
}

io::MeshData mesh_with_cells(io::MeshData mesh, std::vector<CellRecord> cells, const std::vector<io::ModelRef>& models) {
  std::sort(cells.begin(), cells.end(), [](const CellRecord& a, const CellRecord& b) {
    return swap::rising<4>(a.vertices) < swap::rising<4>(b.vertices);
  });
  mesh.cells.clear();
  mesh.cells.reserve(4 * cells.size());
  mesh.cell_class.clear();
  mesh.cell_class.reserve(cells.size());
  const FacetsByVertex listed(mesh);
  std::vector<std::int32_t> listed_model(mesh.facet_count(), -1);  // the listed facets still there
  std::vector<std::uint32_t> new_facets;
  std::vector<io::ModelRef> new_classes;
  std::unordered_map<Key, std::size_t, FaceKeyHash> new_seen;
  for (const CellRecord& cell : cells) {
    mesh.cells.insert(mesh.cells.end(), cell.vertices.begin(), cell.vertices.end());
    mesh.cell_class.push_back(models.at(static_cast<std::size_t>(cell.region)));
    for (int i = 0; i < 4; ++i) {
      const io::ModelRef& model = models.at(static_cast<std::size_t>(cell.face_models[static_cast<std::size_t>(i)]));
      if (model.dim != 2) continue;
      const Key key = face_key(cell.vertices, i);
      if (const std::size_t k = listed.find(key); k != FacetsByVertex::npos) {
        listed_model[k] = cell.face_models[static_cast<std::size_t>(i)];
      } else if (new_seen.emplace(key, new_classes.size()).second) {
        const auto face = outward_face(cell.vertices, i);
        new_facets.insert(new_facets.end(), face.begin(), face.end());
        new_classes.push_back(model);
      }
    }
  }
  std::vector<std::uint32_t> facets;
  std::vector<io::ModelRef> classes;
  for (std::size_t k = 0; k < listed_model.size(); ++k) {
    if (listed_model[k] < 0) continue;
    facets.insert(facets.end(), mesh.facets.begin() + static_cast<std::ptrdiff_t>(3 * k),
                  mesh.facets.begin() + static_cast<std::ptrdiff_t>(3 * k + 3));
    classes.push_back(models.at(static_cast<std::size_t>(listed_model[k])));
  }
  facets.insert(facets.end(), new_facets.begin(), new_facets.end());
  classes.insert(classes.end(), new_classes.begin(), new_classes.end());
  mesh.facets = std::move(facets);
  mesh.facet_class = std::move(classes);
  return mesh;
}

}  // namespace meshswap::mpi
