#include "io_test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/mesh_io.hpp"

namespace meshswap::io::test {
namespace {
std::atomic<int> scratch_counter{0};
}

ScratchDir::ScratchDir() {
  path_ = std::filesystem::temp_directory_path() /
          ("meshswap_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(scratch_counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << file;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

long double signed_measure(const MeshData& mesh, std::size_t c) {
  const auto per = static_cast<std::size_t>(mesh.dim + 1);
  auto x = [&](std::size_t k, int axis) {
    return static_cast<long double>(mesh.xyz[3 * mesh.cells[c * per + k] + static_cast<std::size_t>(axis)]);
  };
  auto d = [&](std::size_t k, int axis) { return x(k, axis) - x(0, axis); };
  if (mesh.dim == 2) return d(1, 0) * d(2, 1) - d(1, 1) * d(2, 0);
  return d(1, 0) * (d(2, 1) * d(3, 2) - d(2, 2) * d(3, 1)) - d(1, 1) * (d(2, 0) * d(3, 2) - d(2, 2) * d(3, 0)) +
         d(1, 2) * (d(2, 0) * d(3, 1) - d(2, 1) * d(3, 0));
}

MeshData kuhn_box(int nx, int ny, int nz) {
  MeshData m;
  m.dim = 3;
  auto index = [&](int i, int j, int k) { return static_cast<std::uint32_t>(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.xyz.insert(m.xyz.end(), {double(i), double(j), double(k)});
  m.vertex_class.assign(m.vertex_count(), {3, 1});
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        int axes[3] = {0, 1, 2};
        do {  // the path (0,0,0) -> +e_a -> +e_b -> (1,1,1) through the cube
          int corner[3] = {i, j, k};
          std::uint32_t tet[4];
          tet[0] = index(corner[0], corner[1], corner[2]);
          for (int s = 0; s < 3; ++s) {
            ++corner[axes[s]];
            tet[s + 1] = index(corner[0], corner[1], corner[2]);
          }
          m.cells.insert(m.cells.end(), tet, tet + 4);
        } while (std::next_permutation(axes, axes + 3));
      }
  m.cell_class.assign(m.cell_count(), {3, 1});
  for (std::size_t c = 0; c < m.cell_count(); ++c)
    if (signed_measure(m, c) < 0) std::swap(m.cells[4 * c + 2], m.cells[4 * c + 3]);
  m.model.push_back({{3, 1}, "", {}});
  return m;
}

MeshData kuhn_cube(double scale) {
  MeshData m = kuhn_box(1, 1, 1);
  for (auto& x : m.xyz) x *= scale;
  return m;
}

MeshData classified_square() {
  MeshData m;
  m.dim = 2;
  m.xyz = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  m.cells = {0, 1, 2, 0, 2, 3};
  m.cell_class = {{2, 1}, {2, 1}};
  m.facets = {0, 1, 1, 2, 2, 3, 3, 0};
  for (int k = 1; k <= 4; ++k) {
    m.facet_class.push_back({1, k});
    m.vertex_class.push_back({0, k});
    m.model.push_back({{0, k}, "", {}});
  }
  for (int k = 1; k <= 4; ++k) m.model.push_back({{1, k}, "", {k, k % 4 + 1}});
  m.model.push_back({{2, 1}, "", {1, 2, 3, 4}});
  m.lower.push_back({0, {0, 1, 2, 3}, {{0, 1}, {0, 2}, {0, 3}, {0, 4}}});
  m.physicals.push_back({1, 20, "walls", {1, 2, 4}});
  m.physicals.push_back({2, 10, "domain", {1}});
  return m;
}

MeshData as_msh41_keeps_it(MeshData m) {
  if (m.physicals.empty()) return m;
  const auto grouped = [&](const ModelRef& ref) {
    return std::any_of(m.physicals.begin(), m.physicals.end(), [&](const PhysicalGroup& g) {
      return g.dim == ref.dim && std::find(g.entity_tags.begin(), g.entity_tags.end(), ref.tag) != g.entity_tags.end();
    });
  };
  for (auto& lower : m.lower) {
    LowerElements kept{lower.dim, {}, {}};
    const auto per = static_cast<std::size_t>(lower.dim + 1);
    for (std::size_t i = 0; i < lower.classes.size(); ++i)
      if (grouped(lower.classes[i])) {
        kept.classes.push_back(lower.classes[i]);
        kept.vertices.insert(kept.vertices.end(), lower.vertices.begin() + static_cast<std::ptrdiff_t>(i * per),
                             lower.vertices.begin() + static_cast<std::ptrdiff_t>((i + 1) * per));
      }
    lower = std::move(kept);
  }
  std::erase_if(m.lower, [](const LowerElements& l) { return l.classes.empty(); });
  return m;
}

void expect_same_mesh(const MeshData& a, const MeshData& b) {
  EXPECT_EQ(a.dim, b.dim);
  ASSERT_EQ(a.xyz.size(), b.xyz.size());
  EXPECT_EQ(0, std::memcmp(a.xyz.data(), b.xyz.data(), a.xyz.size() * sizeof(double))) << "coordinates differ in bits";
  EXPECT_EQ(a.vertex_class, b.vertex_class);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.cell_class, b.cell_class);
  EXPECT_EQ(a.facets, b.facets);
  EXPECT_EQ(a.facet_class, b.facet_class);
  ASSERT_EQ(a.lower.size(), b.lower.size());
  for (std::size_t i = 0; i < a.lower.size(); ++i) {
    EXPECT_EQ(a.lower[i].dim, b.lower[i].dim);
    EXPECT_EQ(a.lower[i].vertices, b.lower[i].vertices);
    EXPECT_EQ(a.lower[i].classes, b.lower[i].classes);
  }
  ASSERT_EQ(a.model.size(), b.model.size());
  for (std::size_t i = 0; i < a.model.size(); ++i) {
    EXPECT_EQ(a.model[i].ref, b.model[i].ref);
    EXPECT_EQ(a.model[i].name, b.model[i].name);
    EXPECT_EQ(a.model[i].boundary_tags, b.model[i].boundary_tags) << "entity " << a.model[i].ref.dim << "," << a.model[i].ref.tag;
  }
  ASSERT_EQ(a.physicals.size(), b.physicals.size());
  for (std::size_t i = 0; i < a.physicals.size(); ++i) {
    EXPECT_EQ(a.physicals[i].dim, b.physicals[i].dim);
    EXPECT_EQ(a.physicals[i].tag, b.physicals[i].tag);
    EXPECT_EQ(a.physicals[i].name, b.physicals[i].name);
    EXPECT_EQ(a.physicals[i].entity_tags, b.physicals[i].entity_tags);
  }
}

std::string msh22_text(const MeshData& m) {
  std::ostringstream out;
  out.precision(17);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" << m.vertex_count() << "\n";
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    out << v + 1 << " " << m.xyz[3 * v] << " " << m.xyz[3 * v + 1] << " " << m.xyz[3 * v + 2] << "\n";
  out << "$EndNodes\n$Elements\n";
  std::ostringstream elements;
  std::size_t count = 0;
  auto put = [&](int type, std::size_t per, const std::vector<std::uint32_t>& vertices, const std::vector<ModelRef>& classes) {
    for (std::size_t i = 0; i < classes.size(); ++i) {
      elements << ++count << " " << type << " 2 0 " << classes[i].tag;
      for (std::size_t k = 0; k < per; ++k) elements << " " << vertices[i * per + k] + 1;
      elements << "\n";
    }
  };
  const auto d = static_cast<std::size_t>(m.dim);
  put(m.dim == 3 ? 4 : 2, d + 1, m.cells, m.cell_class);
  put(m.dim == 3 ? 2 : 1, d, m.facets, m.facet_class);
  for (const auto& l : m.lower) put(l.dim == 0 ? 15 : 1, static_cast<std::size_t>(l.dim + 1), l.vertices, l.classes);
  out << count << "\n" << elements.str() << "$EndElements\n";
  return out.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& l : lines) text += l + "\n";
  return text;
}

std::size_t line_index(const std::vector<std::string>& lines, const std::string& line) {
  const auto it = std::find(lines.begin(), lines.end(), line);
  EXPECT_NE(it, lines.end()) << "no line '" << line << "'";
  return static_cast<std::size_t>(it - lines.begin());
}

void expect_read_error(const std::filesystem::path& file, const std::vector<std::string>& words) {
  try {
    read_mesh(file);
    ADD_FAILURE() << "no error reading " << file;
  } catch (const MeshFileError& e) {
    EXPECT_EQ(e.file(), file);
    EXPECT_TRUE(std::string(e.what()).starts_with(file.string() + ": ")) << e.what();
    for (const auto& w : words) EXPECT_NE(e.reason().find(w), std::string::npos) << "'" << w << "' is not in: " << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a MeshFileError: " << e.what();
  }
}

std::vector<std::string> list_dir(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace meshswap::io::test
