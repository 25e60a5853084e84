// meshswap-read-phases FILE [OUT [FORMAT]]: what a whole run spends outside the swap, phase by phase,
// on one mesh file: wall and CPU seconds of each step `meshswap swap` and `stats` take before
// and after the swap, with the file's MB/s for the reading and writing steps.
//   bytes      the file read into memory
//   parse      .msh: the structure check and (4.1) the model it keeps; .vtk/.vtu: the reader
//   gmsh       .msh 2.2 and .mesh: gmsh's reading (0 where the parse kept the model)
//   mesh data  the model as MeshData
//   checks     orientation, facet matching, inference, classification checks
//   stats      the quality table of the mesh read (compute_stats of its arrays; meshswap swap
//              runs it beside the database step)
//   database   MeshData -> MeshDb from the checks' facet sort (the points copied, as meshswap
//              swap does beside the stats)
//   db check   the database's own validation (MeshDb::problems; meshswap does not run it)
//   dump       MeshDb -> MeshData, as before a write
//   validate   the checks every write makes (validate_mesh_data)
//   write      OUT in its format or FORMAT (msh41-binary, ...), if given: the writer alone (write_mesh
//              runs validate's checks of the cells and facets beside this, the others before it)
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>

#include "db/convert.hpp"
#include "io/file_access.hpp"
#include "io/file_structure.hpp"
#include "io/gmsh_model.hpp"
#include "io/mesh_io.hpp"
#include "io/validate_steps.hpp"
#include "io/vtk_reader.hpp"
#include "io/vtu_reader.hpp"
#include "io/writers.hpp"
#include "mesh_stats.hpp"

namespace {
using namespace meshswap;

class Phase {
 public:
  explicit Phase(const char* name, double bytes = 0) : name_(name), bytes_(bytes) {}
  ~Phase() {
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_).count();
    const double cpu = static_cast<double>(std::clock() - cpu_) / CLOCKS_PER_SEC;
    std::printf("%-10s %8.3f s wall %8.3f s cpu", name_, wall, cpu);
    if (bytes_ > 0) std::printf(" %8.1f MB/s", bytes_ / wall / 1e6);
    std::printf("\n");
  }
  Phase(const Phase&) = delete;
  Phase& operator=(const Phase&) = delete;

 private:
  const char* name_;
  double bytes_;
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  std::clock_t cpu_ = std::clock();
};

io::MeshData parsed(const std::filesystem::path& file, std::string_view bytes) {
  using namespace io::detail;
  const auto size = static_cast<double>(bytes.size());
  const FileFormat format = format_of(file);
  if (format == FileFormat::Vtk || format == FileFormat::Vtu) {
    const Phase p("parse", size);
    return (format == FileFormat::Vtk ? read_vtk(bytes, file) : read_vtu(bytes, file)).mesh;
  }
  std::optional<GmshModel> model;
  {
    const Phase p("parse", size);
    if (format == FileFormat::Msh) model = read_msh_structure(bytes, file, gmsh_nodes_per_type);
    else check_medit_structure(bytes, file);
  }
  {
    const Phase p("gmsh", model ? 0 : size);
    if (!model) model = load_with_gmsh(file);
  }
  const Phase p("mesh data");
  return to_mesh_data(*model, format, file);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::fprintf(stderr, "usage: meshswap-read-phases FILE [OUT [FORMAT]]\n");
    return 2;
  }
  const auto format = argc == 4 ? io::parse_output_format(argv[3]) : io::OutputFormat::by_extension;
  if (!format) {
    std::fprintf(stderr, "meshswap-read-phases: unknown format '%s' (%s)\n", argv[3], io::output_format_names().c_str());
    return 2;
  }
  const std::filesystem::path file = argv[1];
  try {
    std::optional<io::detail::FileBytes> bytes;
    {
      const Phase p("bytes");
      bytes.emplace(io::detail::read_file_bytes(file));
    }
    io::MeshData data = parsed(file, bytes->view());
    io::ReadReport report;
    io::CellFacetSort sort;
    bytes.reset();
    {
      const Phase p("checks");
      const bool merge_copies = io::detail::format_of(file) == io::detail::FileFormat::Medit;  // as read_mesh does
      data = io::detail::checked_mesh_data(std::move(data), file, &report, merge_copies, {.sort = &sort});
    }
    {
      const Phase p("stats");
      cli::compute_stats(data, report.faces);
    }
    std::optional<db::MeshDb> mesh;
    {
      const Phase p("database");
      mesh.emplace(db::from_mesh_data(data, std::move(sort)));
    }
    {
      const Phase p("db check");
      if (const auto problems = mesh->problems(); !problems.empty()) throw std::runtime_error("invalid mesh: " + problems.front());
    }
    data = {};
    io::MeshData out;
    {
      const Phase p("dump");
      out = db::to_mesh_data(*mesh);
    }
    {
      const Phase p("validate");
      io::validate_mesh_data(out, file);
    }
    if (argc >= 3) {
      const Phase p("write");
      io::detail::write_valid_mesh(out, argv[2], *format);  // the validate step above is write_mesh's check
    }
    if (argc >= 3) std::printf("written    %.1f MB\n", static_cast<double>(std::filesystem::file_size(argv[2])) / 1e6);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "meshswap-read-phases: %s\n", e.what());
    return 3;
  }
  return 0;
}
