#include "fuzz_mesh_fixture.hpp"

#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"
#include "mesh.glue.hpp"

namespace meshswap::fuzz {
namespace {

/// Unit square (0 1 2), (0 2 3), or the unit cube as the 6 tets around its diagonal 0-7
/// (vertex i = (i&1, i>>1&1, i>>2&1)); classified as read_mesh classifies a file without.
io::MeshData fixture_data(int dim) {
  io::MeshData m;
  m.dim = dim;
  if (dim == 2) {
    m.xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    m.cells = {0, 1, 2, 0, 2, 3};
  } else {
    for (int i = 0; i < 8; ++i) m.xyz.insert(m.xyz.end(), {double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
    m.cells = {0, 1, 3, 7, 0, 1, 5, 7, 0, 2, 3, 7, 0, 2, 6, 7, 0, 4, 5, 7, 0, 4, 6, 7};
  }
  m.vertex_class.assign(m.vertex_count(), {dim, 1});
  m.cell_class.assign(m.cell_count(), {dim, 1});
  m.model.push_back({{dim, 1}, "", {}});
  return io::detail::checked_mesh_data(std::move(m), "fixture", nullptr);  // orients, classifies
}

/// The run's instance of each dimension (never destroyed: a skeleton of the last input may
/// outlive static destruction order).
const std::shared_ptr<api::MeshInstance>& instance(int dim) {
  static const auto* square = new std::shared_ptr<api::MeshInstance>(std::make_shared<api::MeshInstance>(pristine(2)));
  static const auto* cube = new std::shared_ptr<api::MeshInstance>(std::make_shared<api::MeshInstance>(pristine(3)));
  return dim == 2 ? *square : *cube;
}

/// The instance of this dimension, as a fresh from_mesh_data(fixture) would make it.
std::shared_ptr<api::MeshInstance> reset_instance(int dim) {
  const auto& mesh = instance(dim);
  mesh->db() = pristine(dim);  // copy-assignment: reuses the storage of the last input's mesh
  mesh->iterators().clear();
  mesh->next_iterator = 1;
  return mesh;
}

}  // namespace

const db::MeshDb& pristine(int dim) {
  static const auto* square = new db::MeshDb(db::from_mesh_data(fixture_data(2)));
  static const auto* cube = new db::MeshDb(db::from_mesh_data(fixture_data(3)));
  return dim == 2 ? *square : *cube;
}

std::vector<std::string> structural_problems(const db::MeshDb& db) {
  std::vector<std::string> out;
  for (auto& p : db.problems())
    if (p.find("classified") == std::string::npos && p.find("model entity") == std::string::npos) out.push_back(std::move(p));
  return out;
}

kj::WaitScope& wait_scope() {
  static auto* loop = new kj::EventLoop;
  static auto* scope = new kj::WaitScope(*loop);
  return *scope;
}

ServedMesh::ServedMesh(int dim)
    : impl(std::make_shared<api::DbMesh>(reset_instance(dim))),
      client(kj::heap<idl::glue::MeshSkeleton>(impl, &wait_scope())) {}

}  // namespace meshswap::fuzz
