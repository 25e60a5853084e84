// meshswap-linkage-times MESH [--criterion C,...] [--boundary-mutable] [--runs N] [--no-remote]
//                             [--single-remote] [--cgal] [--json FILE]
//
// The swap time of every linkage and call pattern relative to native, measured side by side:
// each round runs every way once, in the same order, on a fresh copy of the mesh, so machine
// drift hits every way alike; the figures are medians over the rounds. Remote runs against one
// meshswap-server spawned for the whole measurement. The paper's call pattern over the remote
// linkage is slow (a socket round trip per entity), so it runs only with --single-remote.
// --json FILE also writes every round's figures: mesh, cells, swaps, passes per step, and per
// way its seconds in every round, median and ratio to native (in process also the CPU time's:
// cpu_median, cpu_ratio). --cgal adds "cgal native": the swap in CGAL's C3T3 through the
// view straight over it (server/cgal/; 2D or 3D), its load into CGAL not timed, as ours is not;
// and "cgal bypass" and "cgal glue" (single and block): the swap through the IDL's interfaces
// over CGAL (server/cgal/cgal_idl.hpp).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "cgal/cgal_idl.hpp"
#include "cgal_run.hpp"
#include "cli_args.hpp"
#include "io/text_file.hpp"
#include "json_writer.hpp"
#include "db/convert.hpp"
#include "io/mesh_io.hpp"
#include "linkage.hpp"
#include "remote_run.hpp"
#include "spawned_server.hpp"
#include "support/huge_page_heap.hpp"
#include "swap_run.hpp"

namespace {

using namespace meshswap;
using namespace meshswap::cli;

struct Way {
  Linkage linkage;
  views::CallPattern pattern;
  bool in_cgal = false;  // on CGAL's database
  std::string name() const {
    const std::string way =
        linkage == Linkage::native ? "native" : std::string(linkage_name(linkage)) + " " + call_pattern_name(pattern);
    return in_cgal ? "cgal " + way : way;
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

/// cgal: native on CGAL; cgal_idl: bypass and glue through the interfaces over CGAL too.
std::vector<Way> ways(bool remote, bool single_remote, bool block_only, bool cgal, bool cgal_idl) {
  using views::CallPattern;
  std::vector<Way> out{{Linkage::native, CallPattern::block}};
  if (cgal) out.push_back({Linkage::native, CallPattern::block, true});
  for (Linkage l : {Linkage::bypass, Linkage::glue}) {
    if (!cgal_idl) break;
    if (!block_only) out.push_back({l, CallPattern::single, true});
    out.push_back({l, CallPattern::block, true});
  }
  for (Linkage l : {Linkage::bypass, Linkage::glue, Linkage::remote}) {
    for (CallPattern p : {CallPattern::single, CallPattern::block}) {
      if (p == CallPattern::single && block_only) continue;
      if (l == Linkage::remote && (!remote || (p == CallPattern::single && !single_remote))) continue;
      out.push_back({l, p});
    }
  }
  return out;
}

struct Timings {
  std::vector<Way> ways;
  std::map<std::string, std::vector<double>> seconds;  // by way name, one per round
  // In-process ways only, per round: the process's CPU seconds over the run, the database's
  // thread (which applies the block pattern's batches while the swap goes on) included.
  std::map<std::string, std::vector<double>> cpu;
  SwapRun last;                                        // native's, for swaps and passes
  // Remote ways only, per round: the whole run (the server's load and save too), its wall
  // seconds and the CPU seconds of client and server together.
  std::map<std::string, std::vector<double>> whole_wall, whole_cpu;
};

double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The plan in CGAL's database (2D or 3D), its load not timed: the swap's run, and its CPU
/// seconds in `cpu`.
template <typename Mesh>
SwapRun run_in_cgal(const io::MeshData& data, const SwapPlan& plan, double& cpu) {
  Mesh mesh;
  cgal::load(mesh, data);
  const double start = process_cpu_seconds();
  SwapRun r = run_swaps(mesh, plan);
  cpu = process_cpu_seconds() - start;
  return r;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void write_json(const std::string& file, const std::string& mesh, std::size_t cells, const Timings& t) {
  JsonWriter j;
  j.begin_object().key("mesh").value(mesh).key("cells").value(std::uint64_t{cells});
  j.key("swaps").value(std::uint64_t{t.last.swaps()}).key("flips").value(std::uint64_t{t.last.flips()});
  j.key("steps").begin_array();
  for (const SwapStep& s : t.last.steps) {
    j.begin_object().key("criterion").value(swap::criterion_name(s.criterion));
    j.key("passes").value(std::uint64_t{s.passes}).key("swaps").value(std::uint64_t{s.swaps}).end_object();
  }
  j.end_array();
  const double native = median(t.seconds.at("native"));
  const double native_cpu = median(t.cpu.at("native"));
  j.key("ways").begin_array();
  for (const Way& w : t.ways) {
    const auto& all = t.seconds.at(w.name());
    j.begin_object().key("way").value(w.name()).key("seconds").begin_array();
    for (double x : all) j.value(x);
    j.end_array().key("median").value(median(all)).key("ratio").value(median(all) / native);
    if (const auto c = t.cpu.find(w.name()); c != t.cpu.end()) {
      j.key("cpu_median").value(median(c->second)).key("cpu_ratio").value(median(c->second) / native_cpu);
    }
    j.end_object();
  }
  j.end_array().end_object();
  io::write_text_file(file, j.str() + "\n");
}

int run(int argc, char** argv) {
  ParsedArgs args(argc, argv, 1,
                  {{"criterion", true}, {"boundary-mutable", false}, {"runs", true}, {"no-remote", false},
                   {"single-remote", false}, {"block-only", false}, {"cgal", false}, {"json", true}});
  args.expect_positional(1, "MESH");
  const std::string mesh = args.positional()[0];
  SwapPlan plan;
  plan.criteria = parse_criteria(args.value("criterion").value_or("delaunay"));
  plan.boundary_mutable = args.has("boundary-mutable");
  const int runs = static_cast<int>(args.number("runs", 5, 1, 1000));
  const io::MeshData data = io::read_mesh(mesh);
  const auto all = ways(!args.has("no-remote"), args.has("single-remote"), args.has("block-only"), args.has("cgal"),
                        args.has("cgal"));
  std::unique_ptr<SpawnedServer> server;
  if (!args.has("no-remote")) server = std::make_unique<SpawnedServer>(server_beside_this_program());
  const auto out = std::filesystem::temp_directory_path() / "meshswap-linkage-times.msh";

  Timings t{all, {}, {}, {}, {}, {}};
  auto& seconds = t.seconds;
  for (int round = 0; round < runs; ++round) {
    for (const Way& w : all) {
      SwapRun r;
      if (w.linkage == Linkage::remote) {
        const double wall = wall_seconds(), cpu = process_cpu_seconds() + server->cpu_seconds();
        r = run_remote(mesh, out.string(), RemoteTarget{server->address(), false, "", "ours", data.dim}, ApiCalls{w.pattern, false}, plan);
        t.whole_wall[w.name()].push_back(wall_seconds() - wall);
        t.whole_cpu[w.name()].push_back(process_cpu_seconds() + server->cpu_seconds() - cpu);
      } else if (w.in_cgal && w.linkage != Linkage::native) {
        const cgal::CgalIdl idl = cgal::new_cgal_idl(data);
        const double cpu = process_cpu_seconds();
        r = run_through(idl, w.linkage, ApiCalls{w.pattern, false}, plan);
        t.cpu[w.name()].push_back(process_cpu_seconds() - cpu);
      } else if (w.in_cgal) {
        double cpu = 0;
        r = data.dim == 2 ? run_in_cgal<cgal::CgalMesh2>(data, plan, cpu) : run_in_cgal<cgal::CgalMesh3>(data, plan, cpu);
        t.cpu[w.name()].push_back(cpu);
      } else {
        auto instance = std::make_shared<api::MeshInstance>(db::from_mesh_data(data));
        const double cpu = process_cpu_seconds();
        r = run_in_process(instance, w.linkage, ApiCalls{w.pattern, false}, plan);
        t.cpu[w.name()].push_back(process_cpu_seconds() - cpu);
      }
      seconds[w.name()].push_back(r.seconds);
      if (w.linkage == Linkage::native && !w.in_cgal) t.last = r;
    }
    std::cerr << "round " << round + 1 << "/" << runs << " done\n";
  }
  std::filesystem::remove(out);
  if (auto json = args.value("json")) write_json(*json, mesh, data.cell_count(), t);
  const double native = median(seconds["native"]), native_cpu = median(t.cpu["native"]);
  std::printf("%s, %d rounds, medians of the swap time (transfers included)\n", mesh.c_str(), runs);
  std::printf("%-20s %12s %10s %12s %10s\n", "way", "seconds", "/ native", "CPU seconds", "/ native");
  for (const Way& w : all) {
    const double m = median(seconds[w.name()]);
    std::printf("%-20s %12.4f %10.2f", w.name().c_str(), m, m / native);
    if (const auto c = t.cpu.find(w.name()); c != t.cpu.end()) {
      std::printf(" %12.4f %10.2f", median(c->second), median(c->second) / native_cpu);
    }
    std::printf("\n");
  }
  // The database applies the block pattern's batches on a thread of its own while the swap goes
  // on (in process; over a socket, in the server), so their swap time is shorter than the CPU
  // time spent: in process the table shows both, and for the remote ways this does.
  for (const auto& [name, walls] : t.whole_wall) {
    std::printf("%s, the whole run (the server's load and save too): %.4f s wall, %.4f s CPU of client and server\n",
                name.c_str(), median(walls), median(t.whole_cpu.at(name)));
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  meshswap::swap::use_huge_page_heap();  // as the meshswap command does
  try {
    return run(argc, argv);
  } catch (const meshswap::cli::UsageError& e) {
    std::cerr << "meshswap-linkage-times: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "meshswap-linkage-times: " << e.what() << "\n";
    return 1;
  }
}
