#include "mesh_rest.hpp"

#include "byte_pack.hpp"
#include "mpi_comm.hpp"

namespace meshswap::mpi {
namespace {

void pack(const io::MeshData& m, BytePack& out) {
  out.put(m.dim);
  out.put_span<double>(m.xyz);
  out.put_vector(m.vertex_class);
  out.put_vector(m.facets);
  out.put_vector(m.facet_class);
  out.put<std::uint64_t>(m.lower.size());
  for (const io::LowerElements& l : m.lower) out.put(l.dim), out.put_vector(l.vertices), out.put_vector(l.classes);
  out.put<std::uint64_t>(m.model.size());
  for (const io::ModelEntity& e : m.model) out.put(e.ref), out.put_string(e.name), out.put_vector(e.boundary_tags), out.put(e.inferred);
  out.put<std::uint64_t>(m.physicals.size());
  for (const io::PhysicalGroup& g : m.physicals)
    out.put(g.dim), out.put(g.tag), out.put_string(g.name), out.put_vector(g.entity_tags);
}

void unpack(ByteUnpack& in, io::MeshData& m) {
  m.dim = in.take<int>();
  m.xyz = in.take_vector<double, swap::HugePageAllocator<double>>();
  m.vertex_class = in.take_vector<io::ModelRef>();
  m.facets = in.take_vector<std::uint32_t>();
  m.facet_class = in.take_vector<io::ModelRef>();
  m.lower.resize(in.take<std::uint64_t>());
  for (io::LowerElements& l : m.lower) {
    l.dim = in.take<int>();
    l.vertices = in.take_vector<std::uint32_t>();
    l.classes = in.take_vector<io::ModelRef>();
  }
  m.model.resize(in.take<std::uint64_t>());
  for (io::ModelEntity& e : m.model) {
    e.ref = in.take<io::ModelRef>();
    e.name = in.take_string();
    e.boundary_tags = in.take_vector<int>();
    e.inferred = in.take<bool>();
  }
  m.physicals.resize(in.take<std::uint64_t>());
  for (io::PhysicalGroup& g : m.physicals) {
    g.dim = in.take<int>();
    g.tag = in.take<int>();
    g.name = in.take_string();
    g.entity_tags = in.take_vector<int>();
  }
}

}  // namespace

void broadcast_mesh_rest(io::MeshData& mesh, int root, MPI_Comm comm) {
  BytePack out;
  if (rank_of(comm) == root) pack(mesh, out);
  broadcast(out.bytes(), root, comm);
  if (rank_of(comm) == root) return;
  ByteUnpack in(out.bytes());
  unpack(in, mesh);
}

}  // namespace meshswap::mpi
