// read_mesh: extension -> bytes -> structure check (.msh 4.1: and its content) -> gmsh where
// needed -> MeshData -> checks, orientation,
// classification -> validate (.vtk, .vtu: bytes -> our own reader -> MeshData -> the same checks).
// Every failure is a MeshFileError; nothing partial is returned.
#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <tuple>
#include <utility>

#include "io/beside.hpp"
#include "io/cell_geometry.hpp"
#include "io/facet_copies.hpp"
#include "io/file_access.hpp"
#include "io/file_structure.hpp"
#include "io/gmsh_model.hpp"
#include "io/infer_steps.hpp"
#include "io/mesh_io.hpp"
#include "io/text_scanner.hpp"
#include "io/validate_steps.hpp"
#include "io/vtk_reader.hpp"
#include "io/vtu_reader.hpp"

namespace meshswap::io {
namespace {
using namespace detail;

/// Checks the file's structure; returns a .msh 4.1 file's model when we can take it from the
/// check (msh41_collector.hpp), nullopt when gmsh is to read the file. A part of a partitioned
/// mesh is an error that says where such files are read.
std::optional<GmshModel> check_structure(FileFormat format, std::string_view bytes, const std::filesystem::path& file) {
  std::map<int, int> cache;
  const NodesPerType nodes_per_type = [&cache](int type) {
    const auto it = cache.find(type);
    return it != cache.end() ? it->second : cache[type] = gmsh_nodes_per_type(type);
  };
  switch (format) {
    case FileFormat::Msh: {
      std::optional<MshPartitions> partitions;
      auto model = read_msh_structure(bytes, file, nodes_per_type, &partitions);
      if (partitions)
        throw MeshFileError(file, "a partitioned mesh ($PartitionedEntities): meshswap reads unpartitioned files, and "
                                  "meshswap-mpi the parts of one that gmsh split (NAME_1.msh ... NAME_N.msh, named NAME.msh)");
      return model;
    }
    case FileFormat::Vtk:
    case FileFormat::Vtu: return std::nullopt;  // read_vtk and read_vtu check as they read
    case FileFormat::Medit: check_medit_structure(bytes, file); return std::nullopt;
  }
  return std::nullopt;
}

/// Flips every inverted cell; returns how many were flipped. Requires finite coordinates.
std::size_t reorient_cells(MeshData& mesh) {
  std::size_t flipped = 0;
  for (std::size_t c = 0; c < mesh.cell_count(); ++c)
    if (cell_orientation(mesh, c) < 0) flip_cell(mesh, c), ++flipped;
  return flipped;
}

std::size_t count_dimension(const MeshData& mesh, int dim) {
  return static_cast<std::size_t>(std::count_if(mesh.model.begin(), mesh.model.end(),
                                                [&](const ModelEntity& e) { return e.ref.dim == dim; }));
}

/// The version a .msh file's $MeshFormat names ("2.2", "4.1") and whether its file type is
/// binary (1); the structure check has held the file to them.
std::pair<std::string, bool> msh_format(std::string_view bytes) {
  const auto at = bytes.find("$MeshFormat");
  if (at == std::string_view::npos) return {};
  TextScanner in(bytes.substr(at + 11));
  std::string version(in.token());
  return {std::move(version), in.token() == "1"};
}

/// A .vtk or .vtu file, read by our own readers (gmsh reads no VTK 5.x, no CELL_DATA and no
/// .vtu), its bytes let go before the checks.
MeshData read_vtk_mesh(FileFormat format, std::optional<FileBytes> bytes, const std::filesystem::path& file,
                       ReadReport* report, const ReadHooks& hooks) {
  VtkMesh vtk = format == FileFormat::Vtu ? read_vtu(*bytes, file) : read_vtk(*bytes, file);
  bytes.reset();
  ReadReport r;
  MeshData mesh = checked_mesh_data(std::move(vtk.mesh), file, &r, false, hooks);
  r.regions_from = std::move(vtk.regions_from);
  r.regions_section = std::move(vtk.regions_section);
  r.regions_ignored = std::move(vtk.regions_ignored);
  if (report) *report = std::move(r);
  return mesh;
}

}  // namespace

MeshData detail::checked_mesh_data(MeshData mesh, const std::filesystem::path& file, ReadReport* report,
                                   bool merge_copies, const ReadHooks& hooks) {
  check_arrays(mesh, file);
  ReadReport r;
  r.reoriented_cells = reorient_cells(mesh);
  r.all_reoriented = r.reoriented_cells == mesh.cell_count();
  // From here on the cells and points stay as they are: a caller may measure them meanwhile.
  Beside beside(hooks.beside_checks ? std::function<void()>([&] { hooks.beside_checks(mesh); }) : nullptr);
  auto cell_facets = cell_facets_by_key(mesh);  // for every facet check and inference
  r.faces = check_cell_structure(mesh, cell_facets, file);
  if (merge_copies) {
    const FacetCopies copies = merge_facet_copies(mesh, cell_facets, file);
    r.merged_facet_copies = copies.dropped;
    r.interface_faces_from_pairs = copies.interface_faces;
  }
  if (mesh.facets.empty()) {
    infer_boundary_classification(mesh, cell_facets);
    r.classification_inferred = true;
    r.inferred_model_faces = count_dimension(mesh, mesh.dim - 1);
  }
  // The cell checks read only cells and vertices, which inference leaves alone; the arrays
  // are checked again for what it added (facets, classes, the model).
  check_arrays(mesh, file);
  check_facets_and_classification(mesh, cell_facets, file);
  r.regions = count_dimension(mesh, mesh.dim);
  beside.wait();
  if (report) *report = r;
  if (hooks.sort) hooks.sort->by_key = std::move(cell_facets);  // the cells are as sorted: nothing above changes them
  return mesh;
}

MeshData read_mesh(const std::filesystem::path& file, ReadReport* report, const ReadHooks& hooks) {
  const FileFormat format = format_of(file);
  // The bytes are let go once parsed: the mesh data owns what it holds, and the checks read
  // only it (at 10^7 tets the bytes are half a gigabyte).
  std::optional<FileBytes> bytes(read_file_bytes(file));
  if (format == FileFormat::Vtk || format == FileFormat::Vtu) {
    return read_vtk_mesh(format, std::move(bytes), file, report, hooks);
  }
  auto model = check_structure(format, *bytes, file);
  const bool reports_version = report && format == FileFormat::Msh;
  const auto version = reports_version ? msh_format(*bytes) : std::pair<std::string, bool>{};
  MeshData mesh = to_mesh_data(model ? std::move(*model) : load_with_gmsh(file), format, file);
  bytes.reset();
  mesh = checked_mesh_data(std::move(mesh), file, report, format == FileFormat::Medit, hooks);
  if (reports_version) std::tie(report->msh_version, report->msh_binary) = version;
  return mesh;
}

MeshData checked_mesh(MeshData mesh, const std::string& label, ReadReport* report, const ReadHooks& hooks) {
  return checked_mesh_data(std::move(mesh), label, report, false, hooks);
}

}  // namespace meshswap::io
