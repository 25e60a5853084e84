// meshswap swap IN OUT [--criterion C[,C...]] [--no-recursion] [--report FILE.json] [--linkage L] ...
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <future>
#include <iostream>
#include <optional>

#include "cgal_run.hpp"
#include "cli_args.hpp"
#include "commands.hpp"
#include "db/convert.hpp"
#include "io/mesh_file_error.hpp"
#include "linkage.hpp"
#include "mesh_loading.hpp"
#include "mesh_stats.hpp"
#include "quality/table.hpp"
#include "remote_run.hpp"
#include "swap_options.hpp"
#include "swap_report.hpp"
#include "terminal_steps.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {
namespace {

constexpr const char* kSwapHelp = R"(usage: meshswap swap IN OUT [--criterion C[,C...]] [--no-recursion] [--report FILE.json]
                            [--no-edge-swap] [--boundary-mutable] [--max-edge-ring N]
                            [--no-attack] [--only-worse-than DEG] [--time-limit SECONDS]
                            [--block-faces N] [--threads N|all] [--patch-cells N]
                            [--linkage native|bypass|glue|remote] [--call-pattern single|block]
                            [--connect ADDRESS | --spawn-server] [--format F] [--db ours|cgal]
                            [--stats basic|full]

Swaps the mesh IN until no swap improves it and writes the result to OUT. Vertices never
move; the boundary and the interfaces between model regions never change (in 3D, with
--boundary-mutable, coplanar boundary faces of one model face may be reconnected). 2D: edge
swaps. 3D: face swaps 2-3, 3-2, 2-2, 4-4 and edge swaps (N tets around an edge -> 2N-4);
with the quality criteria, once those find nothing, the bad tets (a dihedral under 23.6 or
over 156.4 degrees) are attacked worst first, each by the best of its six edges' swaps and
its four faces' multi-face removals (the M faces sandwiched between two vertices -> M + 2
tets around the edge joining them), and the face passes run again, until nothing improves.
Prints the quality before and after (min/max angle, dihedral in 3D, 10-degree bins).

  --criterion C[,C...]   delaunay (default), max-min-sine, min-max-angle; a list runs in order
  --no-recursion         plain passes over all edges until one swaps nothing, instead of
                         re-checking the four edges around each swap at once
  --no-edge-swap         3D: face swaps only
  --boundary-mutable     3D: allow 2-2 swaps of coplanar boundary faces on one model face
  --max-edge-ring N      3D: edge swaps of at most N tets around the edge (3..32, default 32)
  --no-attack            3D: the face passes only (the paper's swaps): no attack on the bad
                         tets, no multi-face removal
  --only-worse-than DEG  3D: work only around tets with a dihedral angle under DEG or over
                         180 - DEG degrees (0 < DEG < 90): a face is tried only if one of its
                         tets is such, and the attack takes such tets; the rest stays as it is
  --time-limit SECONDS   3D: stop swapping after SECONDS (from the swap's start), between two
                         swaps: the mesh written is whole and as improved as it got; the
                         output then says "stopped at the time limit" (and the report
                         time_limit_hit) and depends on the machine's speed. Each
                         quality-criterion swap improves the worst tet it replaces; a stop
                         inside a delaunay step may leave worse angles than the input had
  --block-faces N        3D quality criteria (not delaunay): work next to the worst tet of one
                         block of about N faces at a time, block after block, rather than of
                         the whole mesh (0: the whole mesh); default: blocks of 8192 faces in
                         meshes of 131,072 faces or more (~65,000 tets), which is faster
                         where the mesh outgrows the cache
  --threads N|all        3D: swap by rounds of patches on N threads (all: every core this
                         process may use). The mesh is cut into patches of about
                         --patch-cells tets by its box alone, each patch swapped on a thread
                         of its own, its seams moved from round to round: the output file is
                         the same for every N, and by every linkage and call pattern (the
                         patches' swaps are made on the mesh in one order). Meshes of less
                         than about 2 patches, and 2D, are swapped whole on one thread.
                         Without --threads: the whole mesh on one thread (the serial
                         kernel's order: other cells, of the same quality to within ~0.1%)
  --patch-cells N        with --threads: patches of about N tets (default 32768)
  --format F             OUT's format: msh41, msh41-binary, msh22 (OUT a .msh), vtk, vtu,
                         mesh; default: a .msh keeps a .msh input's version (2.x: msh22)
                         and encoding (a binary 4.1: msh41-binary), else the extension's
                         (.msh: msh41)
  --stats S              basic (default): the quality table's angles; full: also the
                         non-Delaunay facets before and after (about as long again as basic)
  --report FILE.json     also write a JSON report: dim, cells_before, cells_after, swaps,
                         steps (criterion, passes, swaps, by_kind, seconds), swap_seconds, db, linkage,
                         call_pattern, quality_before, quality_after
  --linkage L            how the swap reaches the mesh (the same output file every way):
                           native  the database's own view (default)
                           bypass  the IDL's interfaces, called directly
                           glue    the IDL's generated stubs and skeletons, in this process
                           remote  the generated stubs over a socket to meshswap-server, which
                                   reads IN and writes OUT
  --call-pattern P       for bypass, glue, remote: single (the paper's: one entity per call)
                         or block (block calls into a mirror of the mesh; the default)
  --connect ADDRESS      remote: the server's address, unix:PATH or tcp:[HOST:]PORT
  --spawn-server         remote: start a meshswap-server of our own on a private socket
  --db D                 the mesh database the file is loaded into and swapped in (the same
                         output cells either way):
                           ours  meshswap's own (default)
                           cgal  CGAL's, swapped in place through a view straight over it:
                                 3D a Mesh_complex_3_in_triangulation_3, 2D a
                                 Constrained_triangulation_2 (model edges constrained);
                                 every linkage (bypass, glue: the IDL's interfaces over
                                 CGAL; remote: with --spawn-server, a meshswap-server
                                 --db cgal)
  --count-calls          bypass, glue, remote: count the interface calls per method (the
                         report's "calls"; the counting adds its own time)

exit codes: 0 ok, 2 usage, 3 bad input, 4 the mesh server died or could not be reached
)";

/// Progress on stderr when it is a terminal and the run has lasted a second.
ProgressReport terminal_progress() {
  if (!isatty(STDERR_FILENO)) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start](swap::Criterion c, std::size_t passes, std::size_t swaps) {
    if (std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
    show_status(std::string(swap::criterion_name(c)) + ": pass " + std::to_string(passes + 1) + ", " + std::to_string(swaps) +
                " swaps");
  };
}

/// The result measured (`measure`) on a second thread while its file is validated and
/// written: both only read the mesh. The write's error is the one said (the measuring thread
/// is waited for either way).
template <typename Measure>
MeshStats measure_while_writing(const io::MeshData& swapped, const std::string& out, io::OutputFormat format,
                                Measure measure) {
  show_step("measuring the result and writing " + out);
  auto stats = std::async(std::launch::async, measure);
  io::write_mesh(swapped, out, format);
  return stats.get();
}

}  // namespace

int run_swap(int argc, char** argv) {
  std::vector<OptionSpec> options = swap_plan_options();
  options.insert(options.end(), {{"report", true},
                                 {"stats", true},
                                 {"linkage", true},
                                 {"call-pattern", true},
                                 {"connect", true},
                                 {"spawn-server", false},
                                 {"count-calls", false},
                                 {"format", true},
                                 {"db", true},
                                 {"help", false}});
  ParsedArgs args(argc, argv, 2, options);
  if (args.has("help")) {
    std::cout << kSwapHelp;
    return kOk;
  }
  args.expect_positional(2, "IN and OUT (see meshswap swap --help)");
  const std::string in = args.positional()[0], out = args.positional()[1];
  const SwapPlan plan = swap_plan_of(args);

  const auto linkage = parse_linkage(args.value("linkage").value_or("native"));
  if (!linkage) throw UsageError("unknown linkage '" + *args.value("linkage") + "' (native, bypass, glue, remote)");
  const auto pattern = parse_call_pattern(args.value("call-pattern").value_or("block"));
  if (!pattern) throw UsageError("unknown call pattern '" + *args.value("call-pattern") + "' (single, block)");
  const ApiCalls how{*pattern, args.has("count-calls")};
  if (how.counted && *linkage == Linkage::native) throw UsageError("--count-calls counts interface calls: not for native");
  RemoteTarget target{args.value("connect"), args.has("spawn-server"), ""};
  if (*linkage == Linkage::remote && target.connect.has_value() == target.spawn) {
    throw UsageError("--linkage remote needs one of --connect ADDRESS and --spawn-server");
  }
  if (*linkage != Linkage::remote && (target.connect || target.spawn)) {
    throw UsageError("--connect and --spawn-server are for --linkage remote");
  }

  const std::string db_name = args.value("db").value_or("ours");
  if (db_name != "ours" && db_name != "cgal") throw UsageError("unknown database '" + db_name + "' (ours, cgal)");
  const bool in_cgal = db_name == "cgal";
  if (in_cgal && *linkage == Linkage::remote && !target.spawn)
    throw UsageError("--db cgal --linkage remote needs --spawn-server (a server started on its own serves the "
                     "database of its own --db)");
  target.db = db_name;

  if (auto report = args.value("report")) check_report_path(*report);
  std::optional<io::OutputFormat> format;
  if (auto name = args.value("format")) {
    format = io::parse_output_format(*name);
    if (!format) throw UsageError("unknown format '" + *name + "' (" + io::output_format_names() + ")");
  }
  io::check_output_format(out, format.value_or(io::OutputFormat::by_extension));  // before any work
  const quality::Statistics statistics = statistics_option(args);
  show_step("reading " + in);
  MeasuredMesh loaded = load_and_measure(in, statistics);
  clear_step();
  std::cerr << describe_read_report(in, loaded.report);
  if (!format) format = default_output_format(out, loaded.report);
  target.dim = loaded.db.dim();
  if (*format != io::OutputFormat::by_extension) target.save_options = std::string("format=") + io::output_format_name(*format);
  const MeshStats before = std::move(loaded.stats);
  SwapRun run;
  MeshStats after;
  if (in_cgal && *linkage != Linkage::remote) {
    const io::MeshData data = db::to_mesh_data_borrowing_points(loaded.db);  // loaded.db outlives data
    CgalSwap swapped = *linkage == Linkage::native
                           ? swap_in_cgal(data, in, plan, terminal_progress())
                           : swap_in_cgal_through(data, in, *linkage, how, plan, terminal_progress());
    clear_step();
    run = std::move(swapped.run);
    after = measure_while_writing(swapped.swapped, out, *format,
                                  [&] { return compute_stats(db::from_mesh_data(swapped.swapped), swapped.swapped, statistics); });
  } else if (*linkage == Linkage::remote) {
    run = run_remote(in, out, target, how, plan, terminal_progress());
    clear_step();
    show_step("measuring " + out);
    io::ReadReport written;
    const io::MeshData result = io::read_mesh(out, &written);  // no database: the figures need none
    after = compute_stats(result, written.faces, statistics);
  } else {
    auto mesh = std::make_shared<api::MeshInstance>(std::move(loaded.db));
    run = run_in_process(mesh, *linkage, how, plan, terminal_progress());
    clear_step();
    const std::size_t facets = mesh->db().count(mesh->db().facet_type());
    const io::MeshData swapped = db::to_mesh_data(mesh->db());
    mesh.reset();  // the database's memory back before the write's validation sorts the facets
    after = measure_while_writing(swapped, out, *format, [&] { return compute_stats(swapped, facets, statistics); });
  }
  clear_step();
  if (auto report = args.value("report")) {
    const bool via_api = *linkage != Linkage::native;
    write_swap_report(*report, before, after, run, linkage_name(*linkage), via_api ? call_pattern_name(*pattern) : "",
                      db_name);
  }

  std::cout << swap_summary(in, out, run) << "\n" << quality::format_quality_table(before.quality, &after.quality);
  return kOk;
}

}  // namespace meshswap::cli
