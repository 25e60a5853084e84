// The whole reader, as a user's file gets it (api::read_database: io::read_mesh — structure
// check, gmsh, the checks and classification — then the database's own checks), on the
// input written to a temporary file. gmsh chooses its reader by extension, so the extension
// follows the content: "$MeshFormat..." is .msh, "# vtk..." .vtk, "<?xml" or "<VTKFile" .vtu,
// anything else .mesh.
// The file lives in $TMPDIR (else /dev/shm, else /tmp) and is rewritten in place for every
// input (one file per extension, truncated and written with write(2): no stdio buffer, no
// unlink and create per input; the reader's own work is all that is left per input).
// A MeshFileError is the expected answer to a bad file; anything else is a finding.
#include <fcntl.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>

#include "api/mesh_file.hpp"
#include "io/gmsh_session.hpp"

namespace {
namespace fs = std::filesystem;
using namespace meshswap;

fs::path scratch_dir() {
  const char* tmp = std::getenv("TMPDIR");
  fs::path base = tmp && *tmp ? fs::path(tmp) : fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::path("/tmp");
  fs::path dir = base / ("meshswap-fuzz-read-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

/// The scratch files, one per extension; the directory is removed at exit (libFuzzer leaves
/// by exit() on every normal end).
struct Scratch {
  fs::path dir = scratch_dir();
  fs::path msh = dir / "input.msh", vtk = dir / "input.vtk", vtu = dir / "input.vtu", medit = dir / "input.mesh";
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  /// The file for these bytes: the extension their first bytes call for.
  const fs::path& file_for(std::string_view bytes) const {
    if (bytes.starts_with("$MeshFormat")) return msh;
    if (bytes.starts_with("# vtk")) return vtk;
    if (bytes.starts_with("<?xml") || bytes.starts_with("<VTKFile")) return vtu;
    return medit;
  }
};

/// Replaces the content of file with these bytes.
void write_file(const fs::path& file, const std::uint8_t* data, std::size_t size) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) std::abort();
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = ::write(fd, data + done, size - done);
    if (n <= 0) std::abort();
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const io::GmshSession session;  // gmsh initialized once, not per input
  static const Scratch scratch;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const fs::path& file = scratch.file_for(bytes);
  write_file(file, data, size);
  try {
    io::ReadReport report;
    const db::MeshDb mesh = api::read_database(file, &report);
    (void)mesh;
  } catch (const io::MeshFileError&) {
  }
  return 0;
}
