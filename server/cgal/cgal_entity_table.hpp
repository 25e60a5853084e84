#pragma once
// CgalEntityTable: what the IDL's handles over a mesh in CGAL's database share in 2D
// (cgal_entities_2.hpp) and 3D (cgal_entities_3.hpp): the mesh and its model, the vertices
// by input place, the cells by serial, the facets by number (FacetTable), and the handles of
// the model entities CGAL numbers (cgal_handles.hpp).
//
// A cell's serial is given when one first asks of it (only of cells of the mesh) and
// forgotten when the cell goes (only the cavity calls delete cells): a serial names a live
// cell exactly while its entry is not Cell().
#include <cstdint>
#include <memory>
#include <vector>

#include "cgal_facet_table.hpp"
#include "cgal_handles.hpp"
#include "db/convert.hpp"
#include "db/geom_model.hpp"
#include "io/mesh_data.hpp"

namespace meshswap::cgal {

template <typename Mesh, typename Cell, typename Face>
class CgalEntityTable {
 public:
  using Vertex = typename decltype(Mesh::vertices)::value_type;

  Mesh& mesh() { return *mesh_; }
  const Mesh& mesh() const { return *mesh_; }
  const db::GeomModel& model() const { return model_; }

  Id facet_id(const Face& f) { return tagged(Kind::facet, facets_.number(f)); }
  /// The live entity of the handle, or a DbError(invalid_entity_handle) naming `call`.
  Vertex vertex(Id h, const char* call) const {
    if (kind_of(h) != Kind::vertex || number_of(h) >= mesh_->vertices.size()) no_such("vertex", h, call);
    return mesh_->vertices[number_of(h)];
  }
  Cell cell(Id h, const char* call) const {
    if (kind_of(h) != Kind::cell || !live_cell(number_of(h))) no_such("cell", h, call);
    return cell_of_serial_[number_of(h)];
  }
  Face facet(Id h, const char* call) const {
    const auto at = kind_of(h) == Kind::facet ? facets_.live(number_of(h)) : std::nullopt;
    if (!at) no_such("facet", h, call);
    return *at;
  }
  bool is_live(Id h) const {
    switch (kind_of(h)) {
      case Kind::vertex: return number_of(h) < mesh_->vertices.size();
      case Kind::cell: return live_cell(number_of(h));
      case Kind::facet: return facets_.live(number_of(h)).has_value();
      default: return false;
    }
  }
  /// Every vertex, in the input's order (a vertex's handle is its place).
  std::vector<Id> vertices() const {
    std::vector<Id> out;
    out.reserve(mesh_->vertices.size());
    for (std::size_t v = 0; v < mesh_->vertices.size(); ++v) out.push_back(tagged(Kind::vertex, v));
    return out;
  }

 protected:
  /// Throws std::invalid_argument when CGAL refuses the data (cgal::load).
  explicit CgalEntityTable(const io::MeshData& data)
      : mesh_(loaded(data)), model_(db::model_of(mesh_->rest)), cell_of_serial_(1) {}

  /// The model handle of the vertex at input place `place` (0 for none).
  Id vertex_model(std::size_t place) const {
    const auto m = model_.find(mesh_->rest.vertex_class[place]);
    return m ? static_cast<Id>(*m) + 1 : 0;
  }
  /// The handles of the model entities `refs` names, in its order (CGAL's numbers - 1).
  std::vector<Id> handles_of(const std::vector<io::ModelRef>& refs) const {
    std::vector<Id> out;
    for (const io::ModelRef& r : refs) out.push_back(static_cast<Id>(model_.at(r, "CGAL's model numbers")) + 1);
    return out;
  }
  std::uint64_t give_serial(Cell c) {
    cell_of_serial_.push_back(c);
    return cell_of_serial_.size() - 1;
  }
  void forget_serial(std::uint64_t serial) { cell_of_serial_[serial] = Cell(); }  // [0] stays Cell()

  std::unique_ptr<Mesh> mesh_;
  db::GeomModel model_;
  FacetTable<Face> facets_;

 private:
  static std::unique_ptr<Mesh> loaded(const io::MeshData& data) {
    auto mesh = std::make_unique<Mesh>();
    load(*mesh, data);
    return mesh;
  }
  bool live_cell(std::uint64_t serial) const {
    return serial != 0 && serial < cell_of_serial_.size() && cell_of_serial_[serial] != Cell();
  }

  std::vector<Cell> cell_of_serial_;  // [0] unused
};

}  // namespace meshswap::cgal
