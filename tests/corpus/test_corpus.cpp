// The corpus: mesh files written by the field's own tools, made here by the tools themselves
// (meshio through Debian's python3-meshio, gmsh through its API, CGAL's Mesh_3 through
// make_cgal_medit). Each must read, swap through the command line keeping every invariant of
// the property tests (tests/property/mesh_invariants.hpp), and the swapped file must read back
// in the tool it came from with the same cells and regions. A 2.2 .msh gives a 2.2 output,
// which meshio reads too; meshio's msh 4.1 files are rewritten from gmsh's and their outputs
// read back by gmsh: meshio 5 cannot read 4.1 files with physical groups on some entities
// only, as ours then are.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "mesh_invariants.hpp"
#include "random_meshes.hpp"
#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

std::string quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

/// The region tag of every cell, sorted: what another tool must read back.
std::vector<int> region_tags(const io::MeshData& mesh) {
  std::vector<int> tags;
  for (const auto& r : mesh.cell_class) tags.push_back(r.tag);
  std::sort(tags.begin(), tags.end());
  return tags;
}

/// What the corpus swaps with: Delaunay, then the quality criterion of the dimension.
std::string criteria_for(int dim) { return dim == 3 ? "delaunay,max-min-sine" : "delaunay,min-max-angle"; }

class Corpus : public ::testing::Test {
 protected:
  /// `in` swapped by the CLI into `out` (the format of out's extension), and returned. The
  /// invariants are held on the same swap written as .msh, which keeps every classification
  /// (.vtk keeps the regions only, .mesh no vertex classification); `out` must hold its cells.
  io::MeshData swapped(const std::filesystem::path& in, const std::filesystem::path& out) {
    const io::MeshData before = io::read_mesh(in);
    const std::string criteria = criteria_for(before.dim);
    // A .msh output is itself the full record; another one is made once more as .msh.
    const auto full = out.extension() == ".msh" ? out : std::filesystem::path(out).replace_extension(".full.msh");
    for (const auto& target : out == full ? std::vector{out} : std::vector{full, out}) {
      const CliResult r = run_cli("swap " + quoted(in) + " " + quoted(target) + " --criterion " + criteria);
      EXPECT_EQ(r.exit_code, 0) << in << ": " << r.err;
    }
    const io::MeshData after = io::read_mesh(full);
    const MeshInvariants kept = invariants_of(after);
    for (const auto& problem : kept.problems) ADD_FAILURE() << full << ": " << problem;
    for (const auto& broken : swap_broke(invariants_of(before), kept, true)) ADD_FAILURE() << in << " -> " << full << ": " << broken;
    const io::MeshData written = io::read_mesh(out);
    EXPECT_EQ(written.cells, after.cells) << out;
    EXPECT_EQ(written.cell_class, after.cell_class) << out;
    return written;
  }

  TempDir dir;
};

// ---- meshio

/// meshio's reading of `file`: points, cells per type, region tags of the mesh's own cells.
struct MeshioView {
  std::size_t points = 0;
  std::map<std::string, std::size_t> cells;
  std::vector<int> regions;
};

MeshioView meshio_read(const std::filesystem::path& file) {
  const CliResult r = run_shell(std::string(MESHSWAP_PYTHON) + " " + MESHIO_CORPUS + " read " + quoted(file));
  EXPECT_EQ(r.exit_code, 0) << "meshio could not read " << file << ": " << r.err;
  // {"points": N, "cells": {"tetra": N, ...}, "regions": [t, ...]}: read without a JSON library.
  MeshioView v;
  std::string text = r.out.substr(std::min(r.out.find('{'), r.out.size()));
  for (char& c : text)
    if (c == '{' || c == '}' || c == '[' || c == ']' || c == ',' || c == ':' || c == '"') c = ' ';
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word == "points") in >> v.points;
    else if (word == "regions") for (int t; in >> t;) v.regions.push_back(t);
    else if (word != "cells") in >> v.cells[word];
  }
  std::sort(v.regions.begin(), v.regions.end());
  return v;
}

TEST_F(Corpus, MeshioFilesReadSwapAndReadBackInMeshio) {
  // Two regions, coordinates that are doubles: written by our writer as .vtk, then by
  // meshio in each format and encoding of its own that we read.
  const io::MeshData source = random_cube_mesh(7, 2, 300);
  io::write_mesh(source, dir / "source.vtk");
  const io::MeshData read_source = io::read_mesh(dir / "source.vtk");
  const CliResult made = run_shell(std::string(MESHSWAP_PYTHON) + " " + MESHIO_CORPUS + " write " +
                                     quoted(dir / "source.vtk") + " " + quoted(dir.path()));
  ASSERT_EQ(made.exit_code, 0) << made.out << made.err;
  std::istringstream names(made.out);
  std::vector<std::string> files;
  for (std::string name; names >> name;)
    if (name.starts_with("meshio-")) files.push_back(name);
  ASSERT_EQ(files.size(), 10u) << made.out << made.err;

  const io::MeshData reference = swapped(dir / "source.vtk", dir / "reference.msh");
  for (const auto& name : files) {
    SCOPED_TRACE(name);
    const auto file = dir / name;
    io::ReadReport report;
    const io::MeshData read = io::read_mesh(file, &report);
    // meshio writes every point and cell as it read them, and the regions under its names;
    // but its ascii .vtu holds 12 significant digits of each coordinate ("{:.11e}").
    if (name == "meshio-ascii.vtu") {
      ASSERT_EQ(read.xyz.size(), read_source.xyz.size());
      for (std::size_t i = 0; i < read.xyz.size(); ++i) EXPECT_NEAR(read.xyz[i], read_source.xyz[i], 1e-11) << i;
    } else {
      EXPECT_EQ(read.xyz, read_source.xyz);
    }
    EXPECT_EQ(read.cells, read_source.cells);
    EXPECT_EQ(read.cell_class, read_source.cell_class);
    // So the swap gives the same cells as from our own file of the same points (for the ascii
    // .vtu, its rounded ones: the quality criteria's choices follow every digit); and meshio
    // reads its result.
    const std::string ext = file.extension().string();
    const io::MeshData after = swapped(file, dir / ("out-" + name));
    io::MeshData same_points;
    if (name == "meshio-ascii.vtu") {
      io::write_mesh(read, dir / "rounded.vtk");
      same_points = swapped(dir / "rounded.vtk", dir / "rounded-out.msh");
    }
    const io::MeshData& expected = name == "meshio-ascii.vtu" ? same_points : reference;
    EXPECT_EQ(after.cells, expected.cells);
    EXPECT_EQ(after.cell_class, expected.cell_class);
    MeshioView back = meshio_read(dir / ("out-" + name));
    EXPECT_EQ(back.points, after.vertex_count());
    EXPECT_EQ(back.cells["tetra"], after.cell_count());
    EXPECT_EQ(back.regions, region_tags(after));
  }
}

TEST_F(Corpus, Rand1ThroughMeshioVtk51SwapsToTheShippedFilesOutput) {
  const char* data = std::getenv("MESHSWAP_SHARED_DATA");
  const auto shipped = std::filesystem::path(data ? data : "") / "rand1.vtk";
  if (!data || !std::filesystem::exists(shipped)) GTEST_SKIP() << "rand1.vtk not found in MESHSWAP_SHARED_DATA";
  // The shipped file declares its points "float" but holds decimals no float can: meshio
  // would round them to float32. Our writer gives meshio the same mesh as doubles.
  io::write_mesh(io::read_mesh(shipped), dir / "rand1-double.vtk");
  const CliResult made = run_shell(std::string(MESHSWAP_PYTHON) + " " + MESHIO_CORPUS + " write " +
                                     quoted(dir / "rand1-double.vtk") + " " + quoted(dir.path()));
  ASSERT_EQ(made.exit_code, 0) << made.out << made.err;
  const std::string options = " --criterion delaunay,max-min-sine --boundary-mutable";
  ASSERT_EQ(run_cli("swap " + quoted(shipped) + " " + quoted(dir / "shipped-out.msh") + options).exit_code, 0);
  const std::string expected = slurp(dir / "shipped-out.msh");
  for (const char* name : {"meshio-51-ascii.vtk", "meshio-51-binary.vtk"}) {
    const CliResult stats = run_cli("stats " + quoted(dir / name));
    EXPECT_EQ(stats.exit_code, 0) << stats.err;
    EXPECT_NE(stats.out.find("5104 tetrahedra"), std::string::npos) << stats.out;
    const auto out = dir / ("out-" + std::string(name) + ".msh");
    ASSERT_EQ(run_cli("swap " + quoted(dir / name) + " " + quoted(out) + options).exit_code, 0) << name;
    EXPECT_TRUE(slurp(out) == expected) << name << ": not the shipped file's output, byte for byte";
  }
}

// ---- gmsh

/// gmsh's reading of `file`: the tets of each volume entity.
std::map<int, std::size_t> gmsh_tets_per_volume(const std::filesystem::path& file) {
  const io::GmshSession session;
  io::GmshSession::clear_models();
  gmsh::open(file.string());
  std::map<int, std::size_t> tets;
  gmsh::vectorpair volumes;
  gmsh::model::getEntities(volumes, 3);
  for (const auto& [dim, tag] : volumes) {
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(4, tags, nodes, tag);
    if (!tags.empty()) tets[tag] = tags.size();
  }
  io::GmshSession::clear_models();
  return tets;
}

std::map<int, std::size_t> cells_per_region(const io::MeshData& mesh) {
  std::map<int, std::size_t> out;
  for (const auto& r : mesh.cell_class) ++out[r.tag];
  return out;
}

/// Two boxes side by side, fragmented so they share their interface, volumes in physical
/// groups (the usual way: a group per material), meshed; saved in each version and encoding,
/// with and without Mesh.SaveAll.
std::vector<std::filesystem::path> make_gmsh_files(const TempDir& dir) {
  const io::GmshSession session;
  io::GmshSession::clear_models();
  gmsh::model::occ::addBox(0, 0, 0, 1, 1, 1, 1);
  gmsh::model::occ::addBox(1, 0, 0, 1, 1, 1, 2);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::fragment({{3, 1}}, {{3, 2}}, out, map);
  gmsh::model::occ::synchronize();
  gmsh::model::addPhysicalGroup(3, {1}, 11);
  gmsh::model::addPhysicalGroup(3, {2}, 12);
  gmsh::option::setNumber("Mesh.MeshSizeMax", 0.3);
  gmsh::model::mesh::generate(3);
  std::vector<std::filesystem::path> files;
  for (const double version : {2.2, 4.1})
    for (const int binary : {0, 1})
      for (const int save_all : {0, 1}) {
        gmsh::option::setNumber("Mesh.MshFileVersion", version);
        gmsh::option::setNumber("Mesh.Binary", binary);
        gmsh::option::setNumber("Mesh.SaveAll", save_all);
        files.push_back(dir / ("gmsh-" + std::string(version == 2.2 ? "22" : "41") + (binary ? "-binary" : "-ascii") +
                               (save_all ? "-saveall" : "") + ".msh"));
        gmsh::write(files.back().string());
      }
  io::GmshSession::clear_models();
  return files;
}

/// meshio's msh 4.1 files, ASCII and binary, rewritten from gmsh's `source` (meshio writes
/// 4.1 with its $Entities only from a mesh it read from a .msh).
std::vector<std::filesystem::path> meshio_msh41_from(const std::filesystem::path& source, const TempDir& dir) {
  const CliResult made = run_shell(std::string(MESHSWAP_PYTHON) + " " + MESHIO_CORPUS + " write-msh41 " + quoted(source) +
                                     " " + quoted(dir.path()));
  EXPECT_EQ(made.exit_code, 0) << made.out << made.err;
  std::vector<std::filesystem::path> files;
  std::istringstream names(made.out);
  for (std::string name; names >> name;)
    if (name.starts_with("meshio-")) files.push_back(dir / name);
  EXPECT_EQ(files.size(), 2u) << made.out << made.err;
  return files;
}

TEST_F(Corpus, GmshFilesReadSwapAndReadBackInGmsh) {
  auto files = make_gmsh_files(dir);
  for (const auto& file : meshio_msh41_from(dir / "gmsh-41-ascii.msh", dir)) files.push_back(file);
  const io::MeshData gmsh_41 = io::read_mesh(dir / "gmsh-41-ascii.msh");
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::map<int, std::size_t> written = gmsh_tets_per_volume(file);
    ASSERT_EQ(written.size(), 2u);
    const io::MeshData read = io::read_mesh(file);
    EXPECT_EQ(cells_per_region(read), written);
    if (file.filename().string().starts_with("meshio-")) {  // meshio rewrote gmsh's file: the same mesh
      EXPECT_EQ(read.xyz, gmsh_41.xyz);
      EXPECT_EQ(read.cells, gmsh_41.cells);
      EXPECT_EQ(read.cell_class, gmsh_41.cell_class);
    }
    const auto out = dir / ("out-" + file.filename().string());
    const io::MeshData after = swapped(file, out);
    EXPECT_EQ(gmsh_tets_per_volume(out), cells_per_region(after));
    // meshio 5 reads a .msh 4.1 file only if all its element blocks or none are on entities of
    // a group. Our 4.1 outputs hold to that as gmsh's own do (Mesh.SaveAll = 0): facets that
    // we inferred, on entities of no group, are left out and inferred again on reading. Where
    // the input listed them beside grouped cells (Mesh.SaveAll = 1) we keep them, and meshio
    // refuses the output as it does the input. 2.2 files (2.2 in, 2.2 out) always read.
    const std::string name = file.filename().string();
    if (name.starts_with("gmsh-41") && name.ends_with("-saveall.msh")) continue;
    MeshioView back = meshio_read(out);
    EXPECT_EQ(back.points, after.vertex_count());
    EXPECT_EQ(back.cells["tetra"], after.cell_count());
    EXPECT_EQ(back.regions, region_tags(after));
  }
}

// ---- every format we write, read back by meshio and by gmsh

/// gmsh's reading of `file`: the cells of the mesh's dimension per entity (legacy .vtk: all on
/// one entity, for gmsh reads no cell data).
std::map<int, std::size_t> gmsh_cells_per_entity(const std::filesystem::path& file, int dim) {
  const io::GmshSession session;
  io::GmshSession::clear_models();
  gmsh::open(file.string());
  std::map<int, std::size_t> cells;
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, dim);
  for (const auto& [d, tag] : entities) {
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(dim == 3 ? 4 : 2, tags, nodes, tag);
    if (!tags.empty()) cells[tag] = tags.size();
  }
  io::GmshSession::clear_models();
  return cells;
}

std::size_t total(const std::map<int, std::size_t>& counts) {
  std::size_t n = 0;
  for (const auto& [tag, c] : counts) n += c;
  return n;
}

TEST_F(Corpus, EveryOutputFormatReadsBackInMeshioAndGmsh) {
  // A 2D and a 3D mesh of two regions each (no physical groups, as a generated mesh has none).
  for (const io::MeshData& source : {random_square_mesh(3, 2), random_cube_mesh(3, 2, 300)}) {
    const std::string d = source.dim == 3 ? "3d" : "2d";
    const auto source_file = dir / ("source-" + d + ".msh");
    io::write_mesh(source, source_file);
    const io::MeshData after = swapped(source_file, dir / ("ref-" + d + ".msh"));
    for (const char* format : {"msh41", "msh41-binary", "msh22", "vtk", "vtu", "mesh"}) {
      const std::string ext = std::string(format).starts_with("msh") ? "msh" : format;
      const auto out = dir / ("out-" + d + "-" + format + "." + ext);
      SCOPED_TRACE(out.filename().string());
      const CliResult r = run_cli("swap " + quoted(source_file) + " " + quoted(out) + " --format " + format +
                                  " --criterion " + criteria_for(source.dim));
      ASSERT_EQ(r.exit_code, 0) << r.err;
      MeshioView back = meshio_read(out);
      EXPECT_EQ(back.points, after.vertex_count());
      EXPECT_EQ(back.cells[source.dim == 3 ? "tetra" : "triangle"], after.cell_count());
      EXPECT_EQ(back.regions, region_tags(after));
      if (ext == "vtu") {  // gmsh 4.8 reads no .vtu; we do
        EXPECT_EQ(io::read_mesh(out).cells, after.cells);
        continue;
      }
      const auto by_gmsh = gmsh_cells_per_entity(out, source.dim);
      if (ext == "vtk") EXPECT_EQ(total(by_gmsh), after.cell_count());
      else EXPECT_EQ(by_gmsh, cells_per_region(after));
    }
  }
}

TEST_F(Corpus, OurMsh41OfAMeshWithPhysicalGroupsReadsBackInMeshio) {
  // `meshswap generate hole` groups its curves and its surface, not its corner points, whose
  // elements our 4.1 files then leave out (gmsh's rule): meshio 5 reads a file only when
  // every element block has a group. The generated file and its swap both read.
  const auto hole = dir / "hole.msh", out = dir / "hole-swapped.msh";
  ASSERT_EQ(run_cli("generate hole " + quoted(hole)).exit_code, 0);
  const io::MeshData after = swapped(hole, out);
  ASSERT_FALSE(after.physicals.empty());
  for (const auto& file : {hole, out}) {
    SCOPED_TRACE(file.filename().string());
    MeshioView back = meshio_read(file);
    EXPECT_EQ(back.points, after.vertex_count());
    EXPECT_EQ(back.cells["triangle"], after.cell_count());
    EXPECT_EQ(back.regions, region_tags(after));
  }
}

// ---- CGAL

TEST_F(Corpus, CgalTwoMaterialMeditReadsSwapsAndReadsBackInCgal) {
  const auto file = dir / "cgal.mesh";
  const CliResult made = run_shell(std::string(MAKE_CGAL_MEDIT) + " " + quoted(file) + " --size 0.15");
  ASSERT_EQ(made.exit_code, 0) << made.out << made.err;
  // "cells N facets F": the complex's cells and surface facets, as CGAL counts them.
  std::istringstream counts(made.out.substr(made.out.find("cells ")));
  std::string word;
  std::size_t cells = 0, facets = 0;
  counts >> word >> cells >> word >> facets;
  ASSERT_GT(facets, 0u) << made.out << made.err;

  io::ReadReport report;
  const io::MeshData read = io::read_mesh(file, &report);
  EXPECT_EQ(read.cell_count(), cells);
  EXPECT_EQ(read.facet_count(), facets) << "each facet once";
  EXPECT_EQ(report.merged_facet_copies, facets) << "CGAL writes each facet twice";
  EXPECT_EQ(report.interface_faces_from_pairs, 1u) << "one interface, between subdomains 1 and 2";
  const auto regions = cells_per_region(read);
  ASSERT_EQ(regions.size(), 2u);

  const auto out = dir / "cgal-swapped.mesh";
  const io::MeshData after = swapped(file, out);
  EXPECT_EQ(cells_per_region(after).size(), 2u);
  const CliResult back = run_shell(std::string(MAKE_CGAL_MEDIT) + " --check " + quoted(out));
  ASSERT_EQ(back.exit_code, 0) << back.out << back.err;
  EXPECT_NE(back.out.find("cells " + std::to_string(after.cell_count()) + " subdomains 1,2"), std::string::npos) << back.out << back.err;
}

}  // namespace
}  // namespace meshswap::testing
