#pragma once
// Helpers for the io tests: a scratch directory, small meshes built by hand, comparisons.
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_data.hpp"

namespace meshswap::io::test {

/// A fresh directory, removed with everything in it when the object dies.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void write_text(const std::filesystem::path& file, const std::string& text);
std::string read_text(const std::filesystem::path& file);

/// Signed volume x 6 (3D) or signed area x 2 (2D) of cell c, in long double.
long double signed_measure(const MeshData& mesh, std::size_t c);

/// The box [0,nx] x [0,ny] x [0,nz] of unit cubes, each split into the 6 tets of the Kuhn
/// triangulation around its diagonal from (0,0,0) to (1,1,1) (conforming between cubes).
/// Vertex (i,j,k) has index i + (nx+1) (j + (ny+1) k). Cells positively oriented (by
/// signed_measure), cube by cube in x-fastest order, every cell on region (3, 1), which is
/// the only model entity; no facets.
MeshData kuhn_box(int nx, int ny, int nz);

/// kuhn_box(1, 1, 1) with coordinates scaled by `scale`: vertex i = (i&1, i>>1&1, i>>2&1) * scale.
MeshData kuhn_cube(double scale = 1.0);

/// The square [0,1]^2 as 2 counter-clockwise triangles (0 1 2), (0 2 3) with
/// vertices 0 (0,0) 1 (1,0) 2 (1,1) 3 (0,1), fully classified by hand: 4 model vertices
/// (tag = vertex + 1), 4 curves (edge k from vertex k to k+1, tag k+1), 1 surface (tag 1),
/// point elements on the model vertices, 2 physical groups with names.
MeshData classified_square();

/// Every field equal, coordinates compared bit for bit.
void expect_same_mesh(const MeshData& a, const MeshData& b);
/// `m` as a .msh 4.1 file of ours gives it back: its points and lines on an entity of no
/// physical group are gone when it has groups, and nothing else.
MeshData as_msh41_keeps_it(MeshData m);

/// `m` as msh 2.2 ASCII text, written here without any check (for files with faults):
/// node tags 1..n, elements cells, facets, lower with tags "0 <entity tag>", numbered 1, 2, ...
std::string msh22_text(const MeshData& m);

/// Lines of a text without their '\n', and back.
std::vector<std::string> split_lines(const std::string& text);
std::string join_lines(const std::vector<std::string>& lines);
/// Index of the first line equal to `line` (fails the test if there is none).
std::size_t line_index(const std::vector<std::string>& lines, const std::string& line);

/// read_mesh(file) must throw MeshFileError for `file` whose reason contains every word.
void expect_read_error(const std::filesystem::path& file, const std::vector<std::string>& words);

/// Files in `dir` (names only, sorted).
std::vector<std::string> list_dir(const std::filesystem::path& dir);

}  // namespace meshswap::io::test
