// The structure checks read_mesh runs on a file's bytes before gmsh sees them
// (io/file_structure.hpp), and our own VTK readers (io/vtk_reader.hpp, io/vtu_reader.hpp), on
// the input as the whole file. MESHSWAP_FUZZ_FORMAT picks the check: 0 .msh, 1 .vtk, 2 .mesh,
// 3 .vtu. A MeshFileError is the expected answer to a bad file;
// anything else escaping (another exception, a crash, a sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <map>
#include <string_view>

#include "io/file_structure.hpp"
#include "io/gmsh_model.hpp"
#include "io/gmsh_session.hpp"
#include "io/mesh_file_error.hpp"
#include "io/vtk_reader.hpp"
#include "io/vtu_reader.hpp"

namespace {
using namespace meshswap::io;

#if MESHSWAP_FUZZ_FORMAT == 0
/// gmsh's node counts, asked once per type as read_mesh does (it needs a session: held for
/// the whole run, so gmsh is initialized once).
int nodes_per_type(int type) {
  static const GmshSession session;
  static std::map<int, int> cache;
  const auto it = cache.find(type);
  return it != cache.end() ? it->second : cache[type] = detail::gmsh_nodes_per_type(type);
}
#endif

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
#if MESHSWAP_FUZZ_FORMAT == 0
    static const detail::NodesPerType nodes(&nodes_per_type);
    detail::check_msh_structure(bytes, "fuzz.msh", nodes);
#elif MESHSWAP_FUZZ_FORMAT == 1
    (void)detail::read_vtk(bytes, "fuzz.vtk");
#elif MESHSWAP_FUZZ_FORMAT == 3
    (void)detail::read_vtu(bytes, "fuzz.vtu");
#else
    detail::check_medit_structure(bytes, "fuzz.mesh");
#endif
  } catch (const MeshFileError&) {
  }
  return 0;
}
