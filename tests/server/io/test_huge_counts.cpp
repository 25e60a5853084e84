// Counts that would allocate terabytes (10^12, 2^63 - 1, 2^63 ...) in the headers of every
// format read: each file is read in a child process under a limit on its address space, with
// every operator new of the child watched, and must be refused quickly, with a MeshFileError
// naming the file and the reason, without any large allocation having been tried. An
// attempt that the limit stops (a failed malloc: a crash or an error "no reason given") or
// that the watch sees (the largest request) fails the test, not the machine.
#include <gmsh.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <new>

#include "io/gmsh_session.hpp"
#include "io/mesh_io.hpp"
#include "io_test_support.hpp"
#include "vtk51_writer.hpp"

namespace meshswap::io::test {
/// The largest request to operator new since the last reset (watched_new.cpp).
std::size_t largest_new_request();
void reset_largest_new_request();
}  // namespace meshswap::io::test

namespace meshswap::io {
namespace {

using namespace std::chrono_literals;

/// What became of a call run in a child process.
struct Outcome {
  std::string kind;     ///< "ok", "MeshFileError", "bad_alloc", "exception", or "died: ..."
  std::string message;  ///< what()
  std::string reason;   ///< MeshFileError::reason()
  std::string file;     ///< MeshFileError::file()
  std::size_t largest = 0;  ///< the largest operator new request, in bytes
  double seconds = 0;
};

/// This process's address space now, in bytes (VmSize).
std::size_t address_space() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.starts_with("VmSize:")) return std::stoul(line.substr(7)) * 1024;
  return 0;
}

/// The child's limit: what this process holds now, plus 1 GiB for gmsh and the mesh.
constexpr std::size_t kHeadroom = std::size_t{1} << 30;

/// Runs `call` in a child process under RLIMIT_AS = address_space() + kHeadroom; waits at most
/// `limit` for it (then kills it).
Outcome in_child(const std::function<void()>& call, std::chrono::seconds limit = 20s) {
  int fds[2];
  if (pipe(fds) != 0) {
    Outcome o;
    o.kind = "died: no pipe";
    return o;
  }
  const rlim_t bytes = address_space() + kHeadroom;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    const rlimit r{bytes, bytes};
    setrlimit(RLIMIT_AS, &r);
    test::reset_largest_new_request();
    std::string kind = "ok", message, reason, file;
    try {
      call();
    } catch (const MeshFileError& e) {
      kind = "MeshFileError", message = e.what(), reason = e.reason(), file = e.file().string();
    } catch (const std::bad_alloc& e) {
      kind = "bad_alloc", message = e.what();
    } catch (const std::exception& e) {
      kind = "exception", message = e.what();
    }
    const std::string report = std::to_string(test::largest_new_request()) + "\n" + kind + "\n" + file + "\n" + reason +
                               "\n" + message;
    for (std::size_t done = 0; done < report.size();) {
      const auto n = write(fds[1], report.data() + done, report.size() - done);
      if (n <= 0) break;
      done += static_cast<std::size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  std::string report;
  const auto deadline = start + limit;
  bool timed_out = false;
  for (char buffer[4096];;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fds[0], POLLIN, 0};
    if (left.count() <= 0 || poll(&p, 1, static_cast<int>(left.count())) <= 0) {
      timed_out = true;
      break;
    }
    const auto n = read(fds[0], buffer, sizeof buffer);
    if (n <= 0) break;
    report.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  if (timed_out) kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  Outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (timed_out) return o.kind = "died: still running after " + std::to_string(limit.count()) + " s", o;
  if (!WIFEXITED(status)) return o.kind = "died: signal " + std::to_string(WTERMSIG(status)), o;
  std::istringstream in(report);
  std::string largest;
  std::getline(in, largest);
  std::getline(in, o.kind);
  std::getline(in, o.file);
  std::getline(in, o.reason);
  std::getline(in, o.message, '\0');
  o.largest = largest.empty() ? 0 : std::stoul(largest);
  return o;
}

/// No single request above this: the files are a few KiB.
constexpr std::size_t kLargestAllowed = std::size_t{64} << 20;

/// `file` must be refused within 10 s with a MeshFileError naming it, whose reason holds
/// every word, and no request to operator new may have been large.
void expect_refused_cheaply(const std::filesystem::path& file, const std::vector<std::string>& words) {
  const Outcome o = in_child([&] { read_mesh(file); });
  SCOPED_TRACE(file.filename().string() + ": " + test::read_text(file).substr(0, 400));
  ASSERT_EQ(o.kind, "MeshFileError") << o.message;
  EXPECT_EQ(o.file, file.string());
  EXPECT_TRUE(o.message.starts_with(file.string() + ": ")) << o.message;
  EXPECT_EQ(o.reason.find("no reason given"), std::string::npos) << o.message;
  for (const auto& w : words) EXPECT_NE(o.reason.find(w), std::string::npos) << "'" << w << "' is not in: " << o.message;
  EXPECT_LT(o.largest, kLargestAllowed) << "a request of " << o.largest << " bytes";
  EXPECT_LT(o.seconds, 10.0);
  std::cout << file.filename().string() << ": " << o.seconds << " s, largest request " << o.largest << " B: " << o.reason
            << "\n";
}

/// `file` must read, under the same watch, without a large request.
void expect_read_cheaply(const std::filesystem::path& file) {
  const Outcome o = in_child([&] { read_mesh(file); });
  EXPECT_EQ(o.kind, "ok") << file.filename() << ": " << o.message;
  EXPECT_LT(o.largest, kLargestAllowed) << file.filename() << ": a request of " << o.largest << " bytes";
  std::cout << file.filename().string() << ": read in " << o.seconds << " s, largest request " << o.largest << " B\n";
}

// The harness itself: a good file reads under the limit, and a large request is seen.

TEST(IoHugeCountsHarness, AGoodFileReadsUnderTheLimit) {
  test::ScratchDir dir;
  MeshData cube = test::kuhn_cube();
  infer_boundary_classification(cube);
  write_mesh(cube, dir / "cube.msh");
  const Outcome o = in_child([&] {
    if (read_mesh(dir / "cube.msh").cell_count() != 6) throw std::runtime_error("not 6 cells");
  });
  EXPECT_EQ(o.kind, "ok") << o.message;
  EXPECT_LT(o.largest, kLargestAllowed);
}

TEST(IoHugeCountsHarness, ALargeRequestIsSeenAndRefused) {
  const Outcome o = in_child([] {
    std::vector<char> v(std::size_t{1} << 40);  // 1 TiB
    v[0] = 1;
  });
  EXPECT_EQ(o.kind, "bad_alloc") << o.message;
  EXPECT_EQ(o.largest, std::size_t{1} << 40);
  const Outcome within = in_child([] { std::vector<char>(std::size_t{256} << 20).swap(*new std::vector<char>); });
  EXPECT_EQ(within.kind, "ok") << "256 MiB fits under the limit: " << within.message;
}

// ---- the files ------------------------------------------------------------------------------

constexpr const char* kTera = "1000000000000";
constexpr const char* k2To63Minus1 = "9223372036854775807";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "'";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class IoHugeCounts : public ::testing::Test {
 protected:
  std::filesystem::path save(const std::string& name, const std::string& bytes) {
    test::write_text(dir / name, bytes);
    return dir / name;
  }

  /// The unit tet as msh 4.1 ASCII with every count and tag spelt out.
  static std::string msh41(const std::string& node_header, const std::string& node_block, const std::string& tags,
                           const std::string& element_header, const std::string& element) {
    return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n" + node_header + "\n" + node_block + "\n" + tags +
           "\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n$EndNodes\n$Elements\n" + element_header + "\n3 1 4 1\n" + element +
           "\n$EndElements\n";
  }
  static std::string good_msh41() { return msh41("1 4 1 4", "3 1 0 4", "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4"); }

  /// gmsh's binary file of the Kuhn cube, msh 2.2 or 4.1.
  std::string binary(double version) {
    MeshData cube = test::kuhn_cube();
    infer_boundary_classification(cube);
    write_mesh(cube, dir / "ascii.msh");
    const GmshSession session;
    GmshSession::clear_models();
    gmsh::open((dir / "ascii.msh").string());
    gmsh::option::setNumber("Mesh.MshFileVersion", version);
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    gmsh::write((dir / "binary.msh").string());
    gmsh::option::setNumber("Mesh.Binary", 0);
    GmshSession::clear_models();
    return test::read_text(dir / "binary.msh");
  }

  /// `bytes` with the line after `section` (its count, in msh 2.2) replaced by `count`.
  static std::string recounted(std::string bytes, const std::string& section, const std::string& count) {
    const auto at = bytes.find(section + "\n");
    EXPECT_NE(at, std::string::npos) << "no " << section;
    if (at == std::string::npos) return bytes;
    const auto from = at + section.size() + 1, to = bytes.find('\n', from);
    return bytes.replace(from, to - from, count);
  }

  template <class T>
  static std::string patched(std::string bytes, std::size_t at, T value) {
    std::memcpy(&bytes[at], &value, sizeof value);
    return bytes;
  }

  test::ScratchDir dir;
  const std::string tet22 = test::msh22_text(test::kuhn_cube());
};

TEST_F(IoHugeCounts, TheUnharmedFixturesAreGood) {
  EXPECT_EQ(in_child([&] { read_mesh(save("a.msh", good_msh41())); }).kind, "ok");
  EXPECT_EQ(in_child([&] { read_mesh(save("b.msh", binary(4.1))); }).kind, "ok");
  EXPECT_EQ(in_child([&] { read_mesh(save("c.msh", binary(2.2))); }).kind, "ok");
  EXPECT_EQ(in_child([&] { read_mesh(save("d.msh", tet22)); }).kind, "ok");
}

TEST_F(IoHugeCounts, Msh22Ascii) {
  expect_refused_cheaply(save("nodes.msh", recounted(tet22, "$Nodes", kTera)),
                         {"declares 1000000000000 nodes but holds only 8"});
  expect_refused_cheaply(save("nodes63.msh", recounted(tet22, "$Nodes", k2To63Minus1)),
                         {"declares 9223372036854775807 nodes"});
  expect_refused_cheaply(save("nodes64.msh", recounted(tet22, "$Nodes", "18446744073709551615")),
                         {"expected an integer"});
  expect_refused_cheaply(save("elements.msh", recounted(tet22, "$Elements", kTera)),
                         {"declares 1000000000000 elements"});
  expect_refused_cheaply(save("tags.msh", replaced(tet22, "\n1 4 2 0 1 ", std::string("\n1 4 ") + kTera + " 0 1 ")),
                         {"$Elements"});
  expect_refused_cheaply(save("names.msh", replaced(tet22, "$Nodes", std::string("$PhysicalNames\n") + kTera +
                                                                        "\n3 1 \"a\"\n$EndPhysicalNames\n$Nodes")),
                         {"$PhysicalNames"});
}

TEST_F(IoHugeCounts, Msh41AsciiCounts) {
  const std::string t = std::string(kTera);
  expect_refused_cheaply(save("total.msh", msh41("1 " + t + " 1 4", "3 1 0 4", "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4")),
                         {"$Nodes declares 1000000000000 nodes but its entity blocks hold 4"});
  expect_refused_cheaply(save("blocks.msh", msh41(t + " 4 1 4", "3 1 0 4", "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4")),
                         {"$Nodes"});
  expect_refused_cheaply(save("block.msh", msh41("1 " + t + " 1 4", "3 1 0 " + t, "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4")),
                         {"$Nodes"});
  expect_refused_cheaply(save("block63.msh", msh41("1 4 1 4", std::string("3 1 0 ") + k2To63Minus1, "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4")),
                         {"$Nodes"});
  expect_refused_cheaply(save("elements.msh", msh41("1 4 1 4", "3 1 0 4", "1\n2\n3\n4", "1 " + t + " 1 1", "1 1 2 3 4")),
                         {"$Elements declares 1000000000000 elements but its entity blocks hold 1"});
  expect_refused_cheaply(
      save("entities.msh", replaced(good_msh41(), "$Nodes", std::string("$Entities\n") + kTera + " 0 0 0\n$EndEntities\n$Nodes")),
      {"$Entities"});
}

TEST_F(IoHugeCounts, Msh41AsciiTagsFarApart) {
  // Tags (or the header's largest tag) of 10^12 and 2^63 - 1 with the counts right: a reader
  // that kept nodes or elements in an array indexed by tag would ask for terabytes. Sparse
  // element tags are fine (gmsh maps them); a node tag beyond INT_MAX, or below 0, crashes
  // gmsh 4.8 and is refused before it.
  const std::string t = std::string(kTera);
  expect_read_cheaply(save("maxtag.msh", msh41("1 4 1 " + t, "3 1 0 4", "1\n2\n3\n4", "1 1 1 1", "1 1 2 3 4")));
  expect_read_cheaply(save("elementtag.msh", msh41("1 4 1 4", "3 1 0 4", "1\n2\n3\n4", "1 1 1 " + t, t + " 1 2 3 4")));
  expect_read_cheaply(save("elementtag63.msh", msh41("1 4 1 4", "3 1 0 4", "1\n2\n3\n4", std::string("1 1 1 ") + k2To63Minus1,
                                                     std::string(k2To63Minus1) + " 1 2 3 4")));
  expect_read_cheaply(save("nodetag31.msh", msh41("1 4 1 2147483647", "3 1 0 4", "1\n2\n3\n2147483647", "1 1 1 1", "1 1 2 3 2147483647")));
  expect_refused_cheaply(save("nodetag.msh", msh41("1 4 1 " + t, "3 1 0 4", "1\n2\n3\n" + t, "1 1 1 1", "1 1 2 3 " + t)),
                         {"node tag 1000000000000 in $Nodes is out of range"});
  expect_refused_cheaply(save("nodetag32.msh", msh41("1 4 1 2147483648", "3 1 0 4", "1\n2\n3\n2147483648", "1 1 1 1", "1 1 2 3 2147483648")),
                         {"node tag 2147483648 in $Nodes is out of range"});
  expect_refused_cheaply(save("nodetagneg.msh", msh41("1 4 1 3", "3 1 0 4", "1\n2\n3\n-5", "1 1 1 1", "1 1 2 3 -5")),
                         {"node tag -5 in $Nodes is out of range"});
}

TEST_F(IoHugeCounts, Msh41Binary) {
  // $Nodes: 4 size_t (blocks, nodes, min tag, max tag), then a block: 3 int (dim, tag,
  // parametric) and its size_t node count. $Elements alike (dim, tag, type, count).
  const std::string bytes = binary(4.1);
  const auto nodes = bytes.find("$Nodes\n") + 7, elements = bytes.find("$Elements\n") + 10;
  const std::uint64_t huge = std::uint64_t{1} << 63, tera = 1000000000000;
  expect_refused_cheaply(save("total.msh", patched(bytes, nodes + 8, tera)), {"declares 1000000000000 nodes"});
  expect_refused_cheaply(save("blocks.msh", patched(bytes, nodes, huge)), {"$Nodes"});
  expect_refused_cheaply(save("block.msh", patched(bytes, nodes + 32 + 12, huge)), {"$Nodes"});
  expect_read_cheaply(save("maxtag.msh", patched(bytes, nodes + 24, tera)));  // a sparse maximum is no lie
  expect_refused_cheaply(save("etotal.msh", patched(bytes, elements + 8, huge)), {"$Elements declares"});
  expect_refused_cheaply(save("eblock.msh", patched(bytes, elements + 32 + 12, huge)), {"names node"});
  expect_read_cheaply(save("emaxtag.msh", patched(bytes, elements + 24, tera)));
}

TEST_F(IoHugeCounts, Msh22Binary) {
  // $Elements: an ASCII count, then blocks of 3 int (type, elements in the block, tags).
  const std::string bytes = binary(2.2);
  const auto block = bytes.find('\n', bytes.find("$Elements\n") + 10) + 1;
  expect_refused_cheaply(save("nodes.msh", recounted(bytes, "$Nodes", kTera)), {"truncated", "of 1000000000000 nodes"});
  expect_refused_cheaply(save("elements.msh", recounted(bytes, "$Elements", kTera)),
                         {"$Elements"});
  expect_refused_cheaply(save("block.msh", patched(bytes, block + 4, std::int32_t{0x7fffffff})), {});
  expect_refused_cheaply(save("tags.msh", patched(bytes, block + 8, std::int32_t{0x7fffffff})), {"$Elements"});
}

constexpr const char* kVtkHead = "# vtk DataFile Version 2.0\ntet\nASCII\nDATASET UNSTRUCTURED_GRID\n";

std::string vtk(const std::string& points, const std::string& cells, const std::string& size, const std::string& types,
                const std::string& k = "4") {
  return std::string(kVtkHead) + "POINTS " + points + " double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS " + cells + " " + size +
         "\n" + k + " 0 1 2 3\nCELL_TYPES " + types + "\n10\n";
}

TEST_F(IoHugeCounts, VtkAscii) {
  EXPECT_EQ(in_child([&] { read_mesh(save("good.vtk", vtk("4", "1", "5", "1"))); }).kind, "ok");
  expect_refused_cheaply(save("points.vtk", vtk(kTera, "1", "5", "1")), {"declares 1000000000000 points but holds only 4"});
  expect_refused_cheaply(save("points63.vtk", vtk(k2To63Minus1, "1", "5", "1")), {"declares 9223372036854775807 points"});
  expect_refused_cheaply(save("cells.vtk", vtk("4", kTera, "5", "1")), {"declares 1000000000000 cells but holds only 1"});
  expect_refused_cheaply(save("size.vtk", vtk("4", "1", kTera, "1")), {"CELLS declares a size of 1000000000000 integers"});
  expect_refused_cheaply(save("types.vtk", vtk("4", "1", "5", kTera)), {"CELL_TYPES lists 1000000000000 types for 1 cells"});
  expect_refused_cheaply(save("k.vtk", vtk("4", "1", "5", "1", kTera)), {"cell 0 has 1000000000000 points"});
  expect_refused_cheaply(save("k63.vtk", vtk("4", "1", "5", "1", k2To63Minus1)), {"cell 0 has 9223372036854775807 points"});
}

/// The unit tet as legacy VTK, BINARY (big-endian, as the format says), with `points` and
/// `cells` written into the headers and the data as for 4 points and 1 cell.
std::string binary_vtk(const std::string& points, const std::string& cells, const std::string& size,
                       const std::string& types, const std::string& dataset = "UNSTRUCTURED_GRID") {
  auto be32 = [](std::int32_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((static_cast<std::uint32_t>(v) >> (24 - 8 * i)) & 0xff);
    return s;
  };
  auto be_double = [](double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    std::string s(8, '\0');
    for (int i = 0; i < 8; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((u >> (56 - 8 * i)) & 0xff);
    return s;
  };
  std::string t = "# vtk DataFile Version 2.0\ntet\nBINARY\nDATASET " + dataset + "\nPOINTS " + points + " double\n";
  const double xyz[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (const double x : xyz) t += be_double(x);
  t += "\nCELLS " + cells + " " + size + "\n";
  for (const std::int32_t v : {4, 0, 1, 2, 3}) t += be32(v);
  t += "\nCELL_TYPES " + types + "\n" + be32(10) + "\n";
  return t;
}

TEST_F(IoHugeCounts, VtkBinary) {
  // Before the structure check read binary files, gmsh asked for 16 GB (2 x 10^9 points) and
  // 48 GB (2 x 10^9 cells) here, and read a lying CELLS size without a word.
  expect_read_cheaply(save("good.vtk", binary_vtk("4", "1", "5", "1")));
  expect_refused_cheaply(save("points.vtk", binary_vtk(kTera, "1", "5", "1")), {"POINTS declares 1000000000000, more than meshswap reads"});
  expect_refused_cheaply(save("points2g.vtk", binary_vtk("2000000000", "1", "5", "1")),
                         {"truncated POINTS section: it declares 2000000000 points"});
  expect_refused_cheaply(save("points63.vtk", binary_vtk(k2To63Minus1, "1", "5", "1")), {"POINTS declares 9223372036854775807"});
  // Cell 1 would be read from the CELL_TYPES header's bytes.
  expect_refused_cheaply(save("cells.vtk", binary_vtk("4", "2000000000", "5", "1")), {"cell 1 has"});
  expect_refused_cheaply(save("size.vtk", binary_vtk("4", "1", "2000000000", "1")),
                         {"CELLS declares a size of 2000000000 integers but its 1 cells hold 5"});
  expect_refused_cheaply(save("types.vtk", binary_vtk("4", "1", "5", "2000000000")), {"CELL_TYPES lists 2000000000 types for 1 cells"});
  std::string many = binary_vtk("4", "1", "5", "1");
  many[many.find("CELLS 1 5\n") + 13] = 120;  // the cell's point count, big-endian: 4 -> 120
  expect_refused_cheaply(save("k.vtk", many), {"cell 0 has 120 points"});
}

TEST_F(IoHugeCounts, VtkOtherDatasets) {
  // POLYDATA: gmsh reads its POINTS and its first list (POLYGONS ...), into a buffer of 100
  // points a cell.
  const std::string poly = "# vtk DataFile Version 2.0\np\nASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0\n1 0 0\n0 1 0\n";
  expect_read_cheaply(save("poly.vtk", poly + "POLYGONS 1 4\n3 0 1 2\n"));
  expect_refused_cheaply(save("poly2g.vtk", replaced(poly, "POINTS 3", "POINTS 2000000000") + "POLYGONS 1 4\n3 0 1 2\n"),
                         {"truncated POINTS section: it declares 2000000000 points but holds only 3"});
  expect_refused_cheaply(save("polygons.vtk", poly + "POLYGONS " + kTera + " 4\n3 0 1 2\n"),
                         {"truncated", "POLYGONS", "1000000000000 cells"});
  std::string big = "POLYGONS 1 201\n200";
  for (int i = 0; i < 200; ++i) big += " " + std::to_string(i % 3);
  expect_refused_cheaply(save("polygon200.vtk", poly + big + "\n"), {"cell 0 has 200 points"});
  expect_refused_cheaply(save("polybin.vtk", binary_vtk("2000000000", "1", "5", "1", "POLYDATA")), {"truncated POINTS section"});
  expect_refused_cheaply(save("grid.vtk", replaced(poly, "POLYDATA", "STRUCTURED_POINTS")), {"unsupported VTK dataset"});
}

/// The unit tet in the 5.1 layout (CELLS 2 4: 2 offsets, 4 point indices), with `offsets`;
/// with `regions`, its tag in a CELL_DATA FIELD array "CellEntityIds 1 1 int".
std::string vtk51_tet(const test::Vtk51Layout& layout, std::vector<std::int64_t> offsets = {0, 4}, bool regions = false) {
  test::Vtk51Content v;
  v.xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  v.offsets = std::move(offsets);
  v.connectivity = {0, 1, 2, 3};
  v.types = {10};
  if (regions) v.cell_data.push_back({"CellEntityIds", {1}});
  return test::vtk51_text(v, layout);
}

TEST_F(IoHugeCounts, Vtk51CellArrays) {
  // CELLS m size of the 5.1 layout: m offsets, then size point indices. A count beyond what
  // follows must fail at the OFFSETS data (ASCII), at the header (binary: above 2^31 - 1) or
  // before the data is read (binary: the bytes left); a size beyond the last offset, there.
  const std::string t = kTera, max = k2To63Minus1, two_g = "2000000000";
  const test::Vtk51Layout ascii{false, "vtktypeint64", false};
  expect_read_cheaply(save("good.vtk", vtk51_tet(ascii)));
  for (const auto& count : {t, max, two_g}) {
    expect_refused_cheaply(save("offsets" + count + ".vtk", replaced(vtk51_tet(ascii), "CELLS 2 4", "CELLS " + count + " 4")),
                           {"truncated OFFSETS section: it declares " + count + " offsets but holds only 2"});
    expect_refused_cheaply(save("size" + count + ".vtk", replaced(vtk51_tet(ascii), "CELLS 2 4", "CELLS 2 " + count)),
                           {"CELLS declares " + count + " point indices but its offsets end at 4"});
  }
  expect_refused_cheaply(save("cell.vtk", replaced(vtk51_tet(ascii, {0, 1000000000000}), "CELLS 2 4", "CELLS 2 " + t)),
                         {"cell 0 has 1000000000000 points"});
  // A region array of any count is read (to say why it is not used): its count is not believed either.
  const std::string tagged = vtk51_tet(ascii, {0, 4}, true);
  for (const auto& count : {t, max})
    expect_refused_cheaply(save("field" + count + ".vtk", replaced(tagged, "CellEntityIds 1 1 int", "CellEntityIds 1 " + count + " int")),
                           {"truncated", "FIELD array CellEntityIds", "after 1 of " + count + " values"});

  for (const char* index_type : {"vtktypeint64", "vtktypeint32"}) {
    const test::Vtk51Layout binary{true, index_type, false};
    const std::string tag = std::string("-") + index_type;
    expect_read_cheaply(save("good" + tag + ".vtk", vtk51_tet(binary)));
    for (const auto& count : {t, max}) {
      expect_refused_cheaply(save("offsets" + count + tag + ".vtk", replaced(vtk51_tet(binary), "CELLS 2 4", "CELLS " + count + " 4")),
                             {"CELLS declares " + count + ", more than meshswap reads (2147483647)"});
      expect_refused_cheaply(save("size" + count + tag + ".vtk", replaced(vtk51_tet(binary), "CELLS 2 4", "CELLS 2 " + count)),
                             {"CELLS declares " + count + ", more than meshswap reads (2147483647)"});
    }
    expect_refused_cheaply(save("offsets2g" + tag + ".vtk", replaced(vtk51_tet(binary), "CELLS 2 4", "CELLS " + two_g + " 4")),
                           {"truncated OFFSETS section: it declares 2000000000 offsets"});
    expect_refused_cheaply(save("size2g" + tag + ".vtk", replaced(vtk51_tet(binary), "CELLS 2 4", "CELLS 2 " + two_g)),
                           {"CELLS declares 2000000000 point indices but its offsets end at 4"});
    expect_refused_cheaply(save("cell2g" + tag + ".vtk", replaced(vtk51_tet(binary, {0, 2000000000}), "CELLS 2 4", "CELLS 2 " + two_g)),
                           {"cell 0 has 2000000000 points"});
    expect_refused_cheaply(save("field2g" + tag + ".vtk", replaced(vtk51_tet(binary, {0, 4}, true), "CellEntityIds 1 1 int",
                                                                   "CellEntityIds 1 " + two_g + " int")),
                           {"truncated FIELD array CellEntityIds section: it declares 2000000000 values"});
  }
}

std::string medit(const std::string& vertices, const std::string& tets) {
  return "MeshVersionFormatted 2\nDimension 3\nVertices\n" + vertices + "\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\nTetrahedra\n" + tets +
         "\n1 2 3 4 1\nEnd\n";
}

TEST_F(IoHugeCounts, Medit) {
  EXPECT_EQ(in_child([&] { read_mesh(save("good.mesh", medit("4", "1"))); }).kind, "ok");
  expect_refused_cheaply(save("vertices.mesh", medit(kTera, "1")), {"declares 1000000000000 entries"});
  expect_refused_cheaply(save("vertices63.mesh", medit(k2To63Minus1, "1")), {"declares 9223372036854775807 entries"});
  expect_refused_cheaply(save("tets.mesh", medit("4", kTera)), {"declares 1000000000000 entries"});
  expect_refused_cheaply(save("tets63.mesh", medit("4", k2To63Minus1)), {"declares 9223372036854775807 entries"});
  expect_refused_cheaply(save("tets2g.mesh", medit("4", "2000000000")), {"declares 2000000000 entries"});
  expect_refused_cheaply(save("vertex4g.mesh", medit("4294967300", "1")), {"declares 4294967300 entries"});
}

TEST_F(IoHugeCounts, MshSectionsLeftToGmsh) {
  // Sections that our checks skip and gmsh parses (post-processing data, periodicity): their
  // counts must not be believed either. gmsh reads what is there and ignores the rest; the
  // mesh is the same as without them.
  const std::string t = std::string(kTera);
  const std::size_t cells = read_mesh(save("plain.msh", tet22)).cell_count();
  for (const auto& [name, section] : std::vector<std::pair<std::string, std::string>>{
           {"nodedata.msh", "$NodeData\n1\n\"a\"\n1\n0\n3\n0\n1\n" + t + "\n1 0.5\n$EndNodeData\n"},
           {"elementdata.msh", "$ElementData\n1\n\"a\"\n1\n0\n3\n0\n1\n" + t + "\n1 0.5\n$EndElementData\n"},
           {"periodic.msh", "$Periodic\n" + t + "\n3 1 1\n1\n1 1\n$EndPeriodic\n"}}) {
    const auto file = save(name, tet22 + section);
    const Outcome o = in_child([&] {
      if (read_mesh(file).cell_count() != cells) throw std::runtime_error("another mesh");
    });
    EXPECT_TRUE(o.kind == "ok" || o.kind == "MeshFileError") << name << ": " << o.kind << " " << o.message;
    EXPECT_LT(o.largest, kLargestAllowed) << name << ": a request of " << o.largest << " bytes";
    std::cout << name << ": " << o.kind << " in " << o.seconds << " s, largest request " << o.largest << " B " << o.reason << "\n";
  }
}

// ---- a write that fails halfway --------------------------------------------------------------

TEST(IoWriteHalfway, AWriteCutOffByTheFileSizeLimitLeavesNoHalfFileAndKeepsTheOldOne) {
  // RLIMIT_FSIZE stops the writer after 4 KiB of some 500 KiB (write() fails with EFBIG, as
  // it would on a full disk): the error names the target, the temporary is gone, the old
  // file is untouched.
  test::ScratchDir dir;
  MeshData box = test::kuhn_box(10, 10, 10);
  infer_boundary_classification(box);
  for (const char* name : {"out.msh", "out.vtk", "out.mesh"}) {
    test::write_text(dir / name, "previous contents");
    const Outcome o = in_child([&] {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit r{4096, 4096};
      setrlimit(RLIMIT_FSIZE, &r);
      write_mesh(box, dir / name);
    });
    EXPECT_EQ(o.kind, "MeshFileError") << name << ": " << o.message;
    EXPECT_EQ(o.file, (dir / name).string());
    EXPECT_NE(o.reason.find("File too large"), std::string::npos) << o.message;
    EXPECT_EQ(test::read_text(dir / name), "previous contents") << name;
  }
  EXPECT_EQ(test::list_dir(dir.path()), (std::vector<std::string>{"out.mesh", "out.msh", "out.vtk"})) << "no temporary left";
  write_mesh(box, dir / "out.msh");  // without the limit, the same write succeeds
  EXPECT_EQ(read_mesh(dir / "out.msh").cell_count(), box.cell_count());
}

}  // namespace
}  // namespace meshswap::io
