#pragma once
// MeshInstance: one mesh as the interfaces see it — the database, and the iterators its
// clients hold. DbMesh, DbModel and DbRelations share one instance (shared_ptr), so the
// mesh lives as long as any of its interfaces.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/mesh_db.hpp"

namespace meshswap::api {

/// A cavity stream's state (Mesh.openCavityStream): where it puts new entities, the cells made
/// since the last collect (their handles, and dim+1 facets each), and its failure, once it has
/// failed (then nothing more is applied).
struct CavityStream {
  std::uint64_t set = 0;
  std::uint64_t tag = 0;
  std::size_t batches = 0;  // streamCavities calls so far
  std::vector<std::uint64_t> cells, cell_facets;
  std::optional<std::pair<int, std::string>> failure;  // error code, message
};

struct MeshInstance {
  explicit MeshInstance(int dim) : db(dim) {}
  explicit MeshInstance(db::MeshDb mesh) : db(std::move(mesh)) {}

  db::MeshDb db;
  std::map<std::uint64_t, db::EntityIterator> iterators;  // by iterator handle
  std::uint64_t next_iterator = 1;                         // 0 is never an iterator
  std::map<std::uint64_t, CavityStream> cavity_streams;    // by stream handle
  std::uint64_t next_cavity_stream = 1;                    // 0 is never a stream
};

}  // namespace meshswap::api
