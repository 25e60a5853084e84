// meshswap-gmsh-io-times IN [OUT FORMAT]: gmsh's own reader and writer on one file, timed in
// process as meshswap-read-phases times ours (bench/io_throughput.sh puts them side by side).
//   read    gmsh::open(IN): gmsh's parse and its mesh in memory
//   write   gmsh::write(OUT) in FORMAT: msh41, msh41-binary, msh22, vtk or mesh
// Each line: wall and CPU seconds, and the file's MB/s. Exit 3 if gmsh cannot read IN.
#include <gmsh.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  void print(const char* name, double bytes) const {
    const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count();
    const double c = static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC;
    std::printf("%-10s %8.3f s wall %8.3f s cpu %8.1f MB/s\n", name, w, c, bytes / w / 1e6);
  }
};

// FORMAT -> (the file version gmsh writes .msh in, binary); other formats by OUT's extension.
const std::map<std::string, std::pair<double, int>> kMshFormats{
    {"msh41", {4.1, 0}}, {"msh41-binary", {4.1, 1}}, {"msh22", {2.2, 0}}};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && argc != 4) {
    std::fprintf(stderr, "usage: meshswap-gmsh-io-times IN [OUT FORMAT]\n");
    return 2;
  }
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.AbortOnError", 0);
  {
    const Clock clock;
    gmsh::open(argv[1]);
    std::vector<std::size_t> tags;
    std::vector<double> xyz, uvw;
    gmsh::model::mesh::getNodes(tags, xyz, uvw);
    if (tags.empty()) {
      std::fprintf(stderr, "meshswap-gmsh-io-times: gmsh read no nodes from %s\n", argv[1]);
      return 3;
    }
    clock.print("read", static_cast<double>(std::filesystem::file_size(argv[1])));
  }
  if (argc == 4) {
    const auto msh = kMshFormats.find(argv[3]);
    if (msh != kMshFormats.end()) {
      gmsh::option::setNumber("Mesh.MshFileVersion", msh->second.first);
      gmsh::option::setNumber("Mesh.Binary", msh->second.second);
    }
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    const Clock clock;
    gmsh::write(argv[2]);
    clock.print("write", static_cast<double>(std::filesystem::file_size(argv[2])));
  }
  gmsh::finalize();
  return 0;
}
