// fuzz_seeds OUT_DIR: writes the seed corpora of the fuzz targets into OUT_DIR/<target>/
// (tests/fuzz/corpus/ holds its committed output). Not a fuzz target; deterministic.
//   structure and read_mesh targets: small valid files (the fixtures' unit square and cube,
//     a 2x1x1 box of cubes) as our writers write them (.msh 4.1, .vtk, .mesh) and as gmsh
//     rewrites the .msh (4.1 binary, 2.2 ASCII and binary); for fuzz_vtk_structure also in
//     VTK's 5.1 layout, ASCII and BINARY (the tests' writer of it, vtk51_writer.hpp); our
//     .vtu (ascii), and for fuzz_vtu_structure also binary with zlib, appended raw and
//     appended base64 (the tests' writer of those, vtu_test_writer.hpp)
//   fuzz_mesh_checks: those meshes in its byte encoding
//   fuzz_mesh_dispatch, fuzz_rpc_wire: call sequences recorded against a fresh fixture mesh
//     (so the handles in them are the ones a fresh mesh hands out)
#include <capnp/message.h>
#include <capnp/rpc.capnp.h>
#include <capnp/serialize.h>
#include <gmsh.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <tuple>
#include <string>
#include <vector>

#include "db/convert.hpp"
#include "fuzz_mesh_fixture.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"
#include "../server/io/vtk51_writer.hpp"
#include "../server/io/vtu_test_writer.hpp"

namespace {
namespace fs = std::filesystem;
using namespace meshswap;
using idl::Mesh;

void write_bytes(const fs::path& file, const std::string& bytes) {
  fs::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << bytes;
}

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// ---- meshes ---------------------------------------------------------------------------------

io::MeshData box(int nx) {
  io::MeshData m;
  m.dim = 3;
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= nx; ++i) m.xyz.insert(m.xyz.end(), {double(i), double(j), double(k)});
  auto at = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (nx + 1) * (j + 2 * k)); };
  for (int i = 0; i < nx; ++i) {
    const std::uint32_t c[8] = {at(i, 0, 0), at(i + 1, 0, 0), at(i, 1, 0), at(i + 1, 1, 0),
                                at(i, 0, 1), at(i + 1, 0, 1), at(i, 1, 1), at(i + 1, 1, 1)};
    const int tets[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
    for (const auto& t : tets)
      for (int v : t) m.cells.push_back(c[v]);
  }
  m.vertex_class.assign(m.vertex_count(), {3, 1});
  m.cell_class.assign(m.cell_count(), {3, 1});
  m.model.push_back({{3, 1}, "", {}});
  return io::detail::checked_mesh_data(std::move(m), "box", nullptr);
}

io::MeshData square() {
  io::MeshData m;
  m.dim = 2;
  m.xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0};
  m.cells = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
  m.vertex_class.assign(m.vertex_count(), {2, 1});
  m.cell_class.assign(m.cell_count(), {2, 1});
  m.model.push_back({{2, 1}, "", {}});
  return io::detail::checked_mesh_data(std::move(m), "square", nullptr);
}

/// gmsh rewrites `from` (a .msh) as `to` in .msh version `version`, ASCII or binary.
void gmsh_rewrite(const fs::path& from, const fs::path& to, double version, bool binary) {
  const io::GmshSession session;
  io::GmshSession::clear_models();
  gmsh::open(from.string());
  gmsh::option::setNumber("Mesh.MshFileVersion", version);
  gmsh::option::setNumber("Mesh.Binary", binary ? 1 : 0);
  gmsh::option::setNumber("Mesh.SaveAll", 0);
  gmsh::write(to.string());
  gmsh::option::setNumber("Mesh.Binary", 0);
  io::GmshSession::clear_models();
}

/// fuzz_mesh_checks' encoding (see fuzz_mesh_checks.cpp) of a mesh with integer coordinates.
std::string checks_encoding(const io::MeshData& m, bool with_facets) {
  std::string out;
  out += static_cast<char>((m.dim == 3 ? 1 : 0) | (with_facets ? 2 : 0));
  out += static_cast<char>(0);  // exponent 0
  out += static_cast<char>(m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    for (int k = 0; k < (m.dim == 3 ? 3 : 2); ++k) out += static_cast<char>(static_cast<int>(m.xyz[3 * v + k]));
    out += static_cast<char>(0);
  }
  out += static_cast<char>(m.cell_count());
  for (std::size_t c = 0; c < m.cell_count(); ++c) {
    for (int k = 0; k <= m.dim; ++k) out += static_cast<char>(m.cells[(m.dim + 1) * c + k]);
    out += static_cast<char>(0);
  }
  if (with_facets) {
    out += static_cast<char>(m.facet_count());
    for (std::size_t f = 0; f < m.facet_count(); ++f) {
      for (int k = 0; k < m.dim; ++k) out += static_cast<char>(m.facets[m.dim * f + k]);
      out += static_cast<char>(m.facet_class[f].tag - 1);
    }
  }
  return out;
}

/// `mesh` in the 5.1 layout as VTK 9 writes it (OFFSETS and CONNECTIVITY of vtktypeint64,
/// METADATA blocks, the regions in a FIELD array), ASCII and BINARY.
void vtk51_seeds(const fs::path& out, const std::string& name, const io::MeshData& mesh) {
  io::test::Vtk51Content v = io::test::vtk51_of(mesh);
  v.cell_data.push_back(io::test::region_array("CellEntityIds", mesh));
  for (const bool binary : {false, true})
    write_bytes(out / "fuzz_vtk_structure" / (name + (binary ? "-51-binary.vtk" : "-51.vtk")),
                io::test::vtk51_text(v, {binary, "vtktypeint64", true}));
}

/// `mesh` in the encodings of .vtu that our writer does not write: binary with zlib (meshio's
/// default), appended raw with zlib (ParaView's), appended base64 with UInt64 headers.
void vtu_seeds(const fs::path& out, const std::string& name, const io::MeshData& mesh) {
  io::test::VtuTestContent c;
  c.points.values.assign(mesh.xyz.begin(), mesh.xyz.end());
  const auto per = static_cast<std::size_t>(mesh.dim + 1);
  for (std::size_t k = 0; k < mesh.cells.size(); ++k) c.connectivity.values.push_back(mesh.cells[k]);
  for (std::size_t cell = 1; cell <= mesh.cell_count(); ++cell) c.offsets.values.push_back(static_cast<double>(cell * per));
  c.types.values.assign(mesh.cell_count(), mesh.dim == 3 ? 10 : 5);
  io::test::VtuTestArray regions{"CellEntityIds", "Int32", 1, {}};
  for (const auto& r : mesh.cell_class) regions.values.push_back(r.tag);
  c.cell_data.push_back(regions);
  io::test::VtuTestLayout zlib, raw, base64;
  zlib.format = "binary", zlib.zlib = true;
  raw.format = "appended", raw.zlib = true;
  base64.format = "appended", base64.appended_base64 = true, base64.uint64_header = true;
  for (const auto& [variant, layout] : {std::pair{"-zlib", zlib}, std::pair{"-appended-raw", raw}, std::pair{"-appended-base64", base64}})
    write_bytes(out / "fuzz_vtu_structure" / (name + variant + ".vtu"), io::test::vtu_test_text(c, layout));
}

void file_seeds(const fs::path& out) {
  const fs::path tmp = out / ".tmp";
  fs::create_directories(tmp);
  const std::vector<std::pair<std::string, io::MeshData>> meshes = {
      {"square", square()}, {"cube", box(1)}, {"box2", box(2)}};
  for (const auto& [name, mesh] : meshes) {
    for (const char* ext : {".msh", ".vtk", ".vtu", ".mesh"}) {
      if (std::string(ext) == ".mesh" && mesh.dim == 2) continue;  // Medit 2D is refused
      const fs::path file = tmp / (name + ext);
      io::write_mesh(mesh, file);
      const std::string bytes = read_bytes(file);
      const std::string target = std::string(ext) == ".msh"   ? "fuzz_msh_structure"
                                 : std::string(ext) == ".vtk" ? "fuzz_vtk_structure"
                                 : std::string(ext) == ".vtu" ? "fuzz_vtu_structure"
                                                              : "fuzz_medit_structure";
      write_bytes(out / target / (name + ext), bytes);
      write_bytes(out / "fuzz_read_mesh" / (name + ext), bytes);
      if (std::string(ext) != ".msh") continue;
      for (const auto& [variant, version, binary] :
           {std::tuple{"-41-binary", 4.1, true}, std::tuple{"-22", 2.2, false}, std::tuple{"-22-binary", 2.2, true}}) {
        const fs::path rewritten = tmp / (name + variant + ".msh");
        gmsh_rewrite(file, rewritten, version, binary);
        const std::string b = read_bytes(rewritten);
        write_bytes(out / "fuzz_msh_structure" / (name + variant + ".msh"), b);
        if (name != "box2") write_bytes(out / "fuzz_read_mesh" / (name + variant + ".msh"), b);
      }
    }
    vtk51_seeds(out, name, mesh);
    vtu_seeds(out, name, mesh);
    write_bytes(out / "fuzz_mesh_checks" / name, checks_encoding(mesh, false));
    write_bytes(out / "fuzz_mesh_checks" / (name + "-facets"), checks_encoding(mesh, true));
  }
  fs::remove_all(tmp);
}

// ---- call sequences -------------------------------------------------------------------------

/// One recorded call: method ordinal and its params struct as a one-segment message.
struct Call {
  std::uint16_t method;
  std::vector<std::uint64_t> params;  ///< the words (capnp::word is not copyable)
};

template <class Params>
Call call(std::uint16_t method, const std::function<void(typename Params::Builder)>& fill) {
  capnp::MallocMessageBuilder message;
  fill(message.initRoot<Params>());
  const auto segments = message.getSegmentsForOutput();
  if (segments.size() != 1 || segments[0].size() > 64) throw std::runtime_error("params too large for a seed");
  std::vector<std::uint64_t> words(segments[0].size());
  std::memcpy(words.data(), segments[0].begin(), words.size() * sizeof(capnp::word));
  return {method, std::move(words)};
}

void set_list(capnp::List<std::uint64_t>::Builder list, const std::vector<std::uint64_t>& values) {
  for (unsigned i = 0; i < values.size(); ++i) list.set(i, values[i]);
}

/// Named sequences of calls on a fresh mesh of dimension `dim`. Each sequence is also run on
/// a fresh DbMesh as it is recorded, to learn the handles its calls hand out.
std::vector<std::pair<std::string, std::vector<Call>>> sequences(int dim) {
  using ET = idl::EntityType;
  using Topo = idl::EntityTopology;
  std::vector<std::pair<std::string, std::vector<Call>>> all;
  const Topo cell_topo = dim == 3 ? Topo::TETRAHEDRON : Topo::TRIANGLE;

  {  // queries
    fuzz::ServedMesh m(dim);
    auto& api = *m.impl;
    const auto root = api.getRootSet();
    std::vector<std::uint64_t> vertices, cells, facets;
    api.getEntities(root, ET::VERTEX, Topo::ALL_TOPOLOGIES, vertices);
    api.getEntities(root, dim == 3 ? ET::REGION : ET::FACE, Topo::ALL_TOPOLOGIES, cells);
    api.getEntities(root, dim == 3 ? ET::FACE : ET::EDGE, Topo::ALL_TOPOLOGIES, facets);
    std::vector<Call> c;
    c.push_back(call<Mesh::GetRootSetParams>(0, [](auto) {}));
    c.push_back(call<Mesh::GetGeometricDimensionParams>(1, [](auto) {}));
    c.push_back(call<Mesh::GetNumOfTypeParams>(4, [&](auto p) { p.setSet(root); p.setType(ET::VERTEX); }));
    c.push_back(call<Mesh::GetNumOfTopoParams>(5, [&](auto p) { p.setSet(root); p.setTopo(cell_topo); }));
    c.push_back(call<Mesh::GetEntitiesParams>(6, [&](auto p) { p.setSet(root); p.setType(ET::ALL_TYPES); p.setTopo(Topo::ALL_TOPOLOGIES); }));
    c.push_back(call<Mesh::GetEntTypeParams>(7, [&](auto p) { p.setEntity(cells[0]); }));
    c.push_back(call<Mesh::GetEntTopoParams>(8, [&](auto p) { p.setEntity(facets[0]); }));
    c.push_back(call<Mesh::GetEntArrTypeParams>(9, [&](auto p) { set_list(p.initEntities(3), {vertices[0], facets[0], cells[0]}); }));
    c.push_back(call<Mesh::GetEntAdjParams>(14, [&](auto p) { p.setEntity(cells[0]); p.setTypeRequested(ET::VERTEX); }));
    c.push_back(call<Mesh::GetEntAdjParams>(14, [&](auto p) { p.setEntity(vertices[0]); p.setTypeRequested(dim == 3 ? ET::REGION : ET::FACE); }));
    c.push_back(call<Mesh::GetEntArrAdjParams>(15, [&](auto p) {
      set_list(p.initEntities(2), {facets[0], cells[1]});
      p.setTypeRequested(dim == 3 ? ET::FACE : ET::EDGE);
    }));
    c.push_back(call<Mesh::GetVtxCoordParams>(16, [&](auto p) { p.setVertex(vertices[1]); }));
    c.push_back(call<Mesh::GetVtxArrCoordsParams>(17, [&](auto p) {
      set_list(p.initVertices(3), {vertices[0], vertices[2], vertices[1]});
      p.setOrder(idl::StorageOrder::BLOCKED);
    }));
    all.emplace_back("queries", std::move(c));
  }
  {  // iterators
    fuzz::ServedMesh m(dim);
    auto& api = *m.impl;
    const auto root = api.getRootSet();
    const auto it = api.initEntIter(root, ET::VERTEX, Topo::ALL_TOPOLOGIES);
    std::vector<Call> c;
    c.push_back(call<Mesh::InitEntIterParams>(10, [&](auto p) { p.setSet(root); p.setType(ET::VERTEX); p.setTopo(Topo::ALL_TOPOLOGIES); }));
    c.push_back(call<Mesh::GetNextEntIterParams>(11, [&](auto p) { p.setIterator(it); }));
    c.push_back(call<Mesh::GetNextEntIterParams>(11, [&](auto p) { p.setIterator(it); }));
    c.push_back(call<Mesh::ResetEntIterParams>(12, [&](auto p) { p.setIterator(it); }));
    c.push_back(call<Mesh::GetNextEntIterParams>(11, [&](auto p) { p.setIterator(it); }));
    c.push_back(call<Mesh::EndEntIterParams>(13, [&](auto p) { p.setIterator(it); }));
    all.emplace_back("iterators", std::move(c));
  }
  {  // creation and deletion: a new vertex inside, a cell on it, then both deleted
    fuzz::ServedMesh m(dim);
    auto& api = *m.impl;
    const auto root = api.getRootSet();
    std::vector<std::uint64_t> vertices, cells;
    api.getEntities(root, ET::VERTEX, Topo::ALL_TOPOLOGIES, vertices);
    api.getEntities(root, dim == 3 ? ET::REGION : ET::FACE, Topo::ALL_TOPOLOGIES, cells);
    std::vector<Call> c;
    c.push_back(call<Mesh::CreateVtxParams>(18, [&](auto p) { p.setX(2); p.setY(0); p.setZ(dim == 3 ? 0.5 : 0); }));
    const auto v = api.createVtx(2, 0, dim == 3 ? 0.5 : 0);
    c.push_back(call<Mesh::CreateVtxArrParams>(19, [&](auto p) {
      p.setOrder(idl::StorageOrder::INTERLEAVED);
      auto xyz = p.initCoords(6);
      const double values[6] = {3, 0, 0, 3, 1, 0};
      for (unsigned i = 0; i < 6; ++i) xyz.set(i, values[i]);
    }));
    // a cell outside, on the boundary facet of x = 1: 2D (1,0) (2,0) (1,1); 3D (1,0,0)
    // (2,0,.5) (1,1,0) (1,1,1)
    std::vector<std::uint64_t> cell = {vertices[1], v, vertices[dim == 3 ? 3 : 2]};
    if (dim == 3) cell.push_back(vertices[7]);
    std::uint64_t made = 0;
    idl::CreationStatus status{};
    try {
      api.createEnt(cell_topo, cell, made, status);
    } catch (const std::exception&) {
      std::swap(cell[0], cell[1]);
      api.createEnt(cell_topo, cell, made, status);
    }
    c.push_back(call<Mesh::CreateEntParams>(20, [&](auto p) { p.setTopo(cell_topo); set_list(p.initLowerOrderEntities(cell.size()), cell); }));
    c.push_back(call<Mesh::CreateEntArrParams>(21, [&](auto p) { p.setTopo(cell_topo); set_list(p.initLowerOrderEntities(cell.size()), cell); }));
    c.push_back(call<Mesh::DeleteEntParams>(22, [&](auto p) { p.setEntity(made); }));
    c.push_back(call<Mesh::DeleteEntArrParams>(23, [&](auto p) { set_list(p.initEntities(2), {cells[0], v}); }));
    all.emplace_back("edit", std::move(c));
  }
  {  // entity sets
    fuzz::ServedMesh m(dim);
    auto& api = *m.impl;
    const auto root = api.getRootSet();
    std::vector<std::uint64_t> vertices;
    api.getEntities(root, ET::VERTEX, Topo::ALL_TOPOLOGIES, vertices);
    const auto set = api.createEntSet(false);
    std::vector<Call> c;
    c.push_back(call<Mesh::CreateEntSetParams>(24, [&](auto p) { p.setIsList(false); }));
    c.push_back(call<Mesh::AddEntToSetParams>(26, [&](auto p) { p.setEntity(vertices[0]); p.setSet(set); }));
    c.push_back(call<Mesh::AddEntArrToSetParams>(27, [&](auto p) { set_list(p.initEntities(2), {vertices[1], vertices[2]}); p.setSet(set); }));
    c.push_back(call<Mesh::IsEntContainedParams>(30, [&](auto p) { p.setContainingSet(set); p.setEntity(vertices[1]); }));
    c.push_back(call<Mesh::IsEntArrContainedParams>(31, [&](auto p) { p.setContainingSet(set); set_list(p.initEntities(2), {vertices[0], vertices[3]}); }));
    c.push_back(call<Mesh::GetEntitiesParams>(6, [&](auto p) { p.setSet(set); p.setType(ET::VERTEX); p.setTopo(Topo::POINT); }));
    c.push_back(call<Mesh::RmvEntFromSetParams>(28, [&](auto p) { p.setEntity(vertices[0]); p.setSet(set); }));
    c.push_back(call<Mesh::RmvEntArrFromSetParams>(29, [&](auto p) { set_list(p.initEntities(1), {vertices[2]}); p.setSet(set); }));
    c.push_back(call<Mesh::DestroyEntSetParams>(25, [&](auto p) { p.setSet(set); }));
    all.emplace_back("sets", std::move(c));
  }
  {  // tags of each value type
    fuzz::ServedMesh m(dim);
    auto& api = *m.impl;
    const auto root = api.getRootSet();
    std::vector<std::uint64_t> vertices;
    api.getEntities(root, ET::VERTEX, Topo::ALL_TOPOLOGIES, vertices);
    const auto ti = api.createTag("i", 1, idl::TagValueType::INTEGER);
    const auto td = api.createTag("d", 1, idl::TagValueType::DOUBLE);
    const auto te = api.createTag("e", 1, idl::TagValueType::ENTITY_HANDLE);
    const auto tb = api.createTag("b", 4, idl::TagValueType::BYTES);
    std::vector<Call> c;
    c.push_back(call<Mesh::CreateTagParams>(32, [&](auto p) { p.setName("i"); p.setSize(1); p.setType(idl::TagValueType::INTEGER); }));
    c.push_back(call<Mesh::CreateTagParams>(32, [&](auto p) { p.setName("d"); p.setSize(1); p.setType(idl::TagValueType::DOUBLE); }));
    c.push_back(call<Mesh::CreateTagParams>(32, [&](auto p) { p.setName("e"); p.setSize(1); p.setType(idl::TagValueType::ENTITY_HANDLE); }));
    c.push_back(call<Mesh::CreateTagParams>(32, [&](auto p) { p.setName("b"); p.setSize(4); p.setType(idl::TagValueType::BYTES); }));
    c.push_back(call<Mesh::GetTagHandleParams>(34, [&](auto p) { p.setName("d"); }));
    c.push_back(call<Mesh::GetTagTypeParams>(35, [&](auto p) { p.setTag(te); }));
    c.push_back(call<Mesh::SetIntDataParams>(36, [&](auto p) { p.setEntity(vertices[0]); p.setTag(ti); p.setValue(7); }));
    c.push_back(call<Mesh::GetIntDataParams>(37, [&](auto p) { p.setEntity(vertices[0]); p.setTag(ti); }));
    c.push_back(call<Mesh::SetIntArrDataParams>(38, [&](auto p) {
      set_list(p.initEntities(2), {vertices[1], root});
      p.setTag(ti);
      auto values = p.initValues(2);
      values.set(0, 1);
      values.set(1, 2);
    }));
    c.push_back(call<Mesh::GetIntArrDataParams>(39, [&](auto p) { set_list(p.initEntities(2), {vertices[1], root}); p.setTag(ti); }));
    c.push_back(call<Mesh::SetDblDataParams>(40, [&](auto p) { p.setEntity(vertices[2]); p.setTag(td); p.setValue(0.25); }));
    c.push_back(call<Mesh::GetDblDataParams>(41, [&](auto p) { p.setEntity(vertices[2]); p.setTag(td); }));
    c.push_back(call<Mesh::SetEHDataParams>(42, [&](auto p) { p.setEntity(root); p.setTag(te); p.setValue(vertices[3]); }));
    c.push_back(call<Mesh::GetEHDataParams>(43, [&](auto p) { p.setEntity(root); p.setTag(te); }));
    c.push_back(call<Mesh::SetDataParams>(44, [&](auto p) {
      p.setEntity(vertices[0]);
      p.setTag(tb);
      const kj::byte bytes[4] = {1, 2, 3, 4};
      p.setValue(kj::arrayPtr(bytes, 4));
    }));
    c.push_back(call<Mesh::GetDataParams>(45, [&](auto p) { p.setEntity(vertices[0]); p.setTag(tb); }));
    c.push_back(call<Mesh::GetAllTagsParams>(47, [&](auto p) { p.setEntity(vertices[0]); }));
    c.push_back(call<Mesh::RmvTagParams>(46, [&](auto p) { p.setEntity(vertices[0]); p.setTag(ti); }));
    c.push_back(call<Mesh::DestroyTagParams>(33, [&](auto p) { p.setTag(tb); p.setForced(true); }));
    c.push_back(call<Mesh::DestroyTagParams>(33, [&](auto p) { p.setTag(td); p.setForced(false); }));
    all.emplace_back("tags", std::move(c));
  }
  return all;
}

std::string dispatch_encoding(int dim, const std::vector<Call>& calls) {
  std::string out(1, static_cast<char>(dim == 3 ? 1 : 0));
  for (const auto& c : calls) {
    out += static_cast<char>(c.method);
    out += static_cast<char>(c.params.size());
    out.append(reinterpret_cast<const char*>(c.params.data()), c.params.size() * sizeof(std::uint64_t));
  }
  return out;
}

std::string frame(capnp::MallocMessageBuilder& message) {
  const auto words = capnp::messageToFlatArray(message);
  return {reinterpret_cast<const char*>(words.begin()), words.size() * sizeof(capnp::word)};
}

/// Bootstrap (question 0), then each call on the bootstrap's promised answer (questions 1..),
/// each followed by its Finish.
std::string wire_encoding(const std::vector<Call>& calls) {
  std::string out;
  {
    capnp::MallocMessageBuilder m;
    m.initRoot<capnp::rpc::Message>().initBootstrap().setQuestionId(0);
    out += frame(m);
  }
  std::uint32_t question = 1;
  for (const auto& c : calls) {
    capnp::MallocMessageBuilder m;
    auto call = m.initRoot<capnp::rpc::Message>().initCall();
    call.setQuestionId(question);
    call.initTarget().initPromisedAnswer().setQuestionId(0);
    call.setInterfaceId(capnp::typeId<Mesh>());
    call.setMethodId(c.method);
    const kj::ArrayPtr<const capnp::word> segment(reinterpret_cast<const capnp::word*>(c.params.data()), c.params.size());
    capnp::SegmentArrayMessageReader params(kj::arrayPtr(&segment, 1));
    call.initParams().getContent().set(params.getRoot<capnp::AnyPointer>());
    out += frame(m);
    capnp::MallocMessageBuilder f;
    f.initRoot<capnp::rpc::Message>().initFinish().setQuestionId(question++);
    out += frame(f);
  }
  return out;
}

void call_seeds(const fs::path& out) {
  for (int dim : {2, 3}) {
    std::vector<Call> every;
    for (const auto& [name, calls] : sequences(dim)) {
      write_bytes(out / "fuzz_mesh_dispatch" / (name + "-" + std::to_string(dim) + "d"), dispatch_encoding(dim, calls));
      if (dim == 3) write_bytes(out / "fuzz_rpc_wire" / name, wire_encoding(calls));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seeds OUT_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  file_seeds(out);
  call_seeds(out);
  return 0;
}
