#include "swap_report.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>

#include "io/mesh_file_error.hpp"
#include "io/text_file.hpp"
#include "json_writer.hpp"

namespace meshswap::cli {

std::string swap_report_json(const MeshStats& before, const MeshStats& after, const SwapRun& run,
                             const std::string& linkage, const std::string& call_pattern, const std::string& db) {
  JsonWriter j;
  j.begin_object();
  j.key("dim").value(before.dim);
  j.key("cells_before").value(std::uint64_t{before.cells});
  j.key("cells_after").value(std::uint64_t{after.cells});
  j.key("swaps").value(std::uint64_t{run.swaps()});
  j.key("flips").value(std::uint64_t{run.flips()});
  j.key("steps").begin_array();
  for (const SwapStep& s : run.steps) {
    j.begin_object().key("criterion").value(swap::criterion_name(s.criterion));
    j.key("passes").value(std::uint64_t{s.passes}).key("swaps").value(std::uint64_t{s.swaps});
    j.key("flips").value(std::uint64_t{s.flips});
    j.key("by_kind").begin_object();
    for (const auto& [kind, n] : s.by_kind) j.key(kind).value(std::uint64_t{n});
    j.end_object();
    j.key("pass_limit_hit").value(s.pass_limit_hit);
    j.key("time_limit_hit").value(s.deadline_hit);
    j.key("seconds").value(s.seconds);
    j.end_object();
  }
  j.end_array();
  j.key("swap_seconds").value(run.seconds);
  if (!run.calls.empty()) {
    j.key("calls").begin_array();
    for (const MethodCalls& c : run.calls) {
      j.begin_object().key("method").value(c.method).key("calls").value(c.calls).key("seconds").value(c.seconds);
      j.end_object();
    }
    j.end_array();
  }
  j.key("db").value(db);
  j.key("linkage").value(linkage);
  if (!call_pattern.empty()) j.key("call_pattern").value(call_pattern);
  j.key("quality_before");
  write_quality_json(j, before.quality);
  j.key("quality_after");
  write_quality_json(j, after.quality);
  j.end_object();
  return j.str();
}

void write_swap_report(const std::string& file, const MeshStats& before, const MeshStats& after, const SwapRun& run,
                       const std::string& linkage, const std::string& call_pattern, const std::string& db) {
  io::write_text_file(file, swap_report_json(before, after, run, linkage, call_pattern, db));
}

std::string swap_summary(const std::string& in, const std::string& out, const SwapRun& run, const std::string& where,
                         const std::string& passes) {
  std::ostringstream line;
  line << in << " -> " << out << ": " << run.swaps() << " swaps";
  if (run.flips() != run.swaps()) line << " (" << run.flips() << " as face flips)";
  line << " in " << run.seconds << " s" << where;
  for (const SwapStep& s : run.steps) {
    line << "; " << swap::criterion_name(s.criterion) << " " << s.swaps << " in " << s.passes << " " << passes;
    for (const auto& [kind, n] : s.by_kind) line << " " << kind << ":" << n;
    if (s.pass_limit_hit) line << " (stopped at the pass limit)";
    if (s.deadline_hit) line << " (stopped at the time limit)";
  }
  return line.str();
}

void check_report_path(const std::filesystem::path& file) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw io::MeshFileError(file, "cannot write the report: it is a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw io::MeshFileError(file, "cannot create a file in directory '" + dir.string() + "': " + std::strerror(errno));
}

}  // namespace meshswap::cli
