// meshswap generate KIND OUT [--seed N] [--points N] [--layout split|grid] [--good]
#include <iostream>

#include "cli_args.hpp"
#include "commands.hpp"
#include "db/convert.hpp"
#include "degrade.hpp"
#include "gen/jittered_grid.hpp"
#include "gen/random_cube.hpp"
#include "gen/shapes.hpp"
#include "io/mesh_io.hpp"

namespace meshswap::cli {
namespace {

constexpr const char* kGenerateHelp = R"(usage: meshswap generate KIND OUT [--seed N] [--points N] [--layout L] [--good]

Generates one of the paper's test meshes and writes it to OUT (.msh, .vtk or .mesh).

  KIND            hole         square with a circular hole, about 4,300 triangles
                  circle       a disk, about 14,500 triangles
                               (both meshed well by gmsh, then made poor as the paper made
                               them: swapped with a worsening quality measure)
                  random-cube  a random mesh of the cube [-1,1]^3, never swapped (--layout)
  --seed N        random seed (default 1); the same seed gives the same mesh
  --points N      random-cube: the mesh's size (default 1000, at most 40000000), see --layout
  --layout L      random-cube: how the mesh is made (default split)
                  split  N random points inserted one at a time, each splitting the
                         tetrahedron that contains it: a poor mesh like the paper's
                         Rand1/Rand2; 8 + N vertices, 6 + 3 N tetrahedra, about 210 bytes
                         per point at the peak; the larger it is, the more swaps per
                         tetrahedron it needs
                  grid   k x k x k small cubes, each split into 6 tetrahedra, every vertex
                         strictly inside the cube moved randomly (up to 0.4 of a small cube
                         per coordinate, never inverting a tetrahedron), with
                         k = max(1, round(cbrt(N)) - 1): (k+1)^3 vertices (about N),
                         6 k^3 tetrahedra, about 670 bytes per vertex at the peak; the swaps
                         per tetrahedron it needs do not grow with its size
  --good          hole, circle: keep gmsh's good mesh, do not degrade it

exit codes: 0 ok, 2 usage, 3 bad input (e.g. OUT cannot be written)
)";

}  // namespace

int run_generate(int argc, char** argv) {
  ParsedArgs args(argc, argv, 2,
                  {{"seed", true}, {"points", true}, {"layout", true}, {"good", false}, {"help", false}});
  if (args.has("help")) {
    std::cout << kGenerateHelp;
    return kOk;
  }
  args.expect_positional(2, "KIND and OUT (see meshswap generate --help)");
  const std::string kind = args.positional()[0];
  const std::string out = args.positional()[1];
  const std::uint64_t seed = args.number("seed", 1, 0, UINT64_MAX);
  if (args.has("points") && kind != "random-cube") throw UsageError("--points is for random-cube only");
  if (args.has("layout") && kind != "random-cube") {
    throw UsageError("--layout '" + *args.value("layout") + "' is for random-cube only");
  }
  if (args.has("good") && kind == "random-cube") throw UsageError("--good is for hole and circle only");
  io::MeshData mesh;
  if (kind == "hole" || kind == "circle") {
    mesh = kind == "hole" ? gen::hole_mesh(seed) : gen::circle_mesh(seed);
    if (!args.has("good")) {
      db::MeshDb db = db::from_mesh_data(mesh);
      degrade_2d(db);
      mesh = db::to_mesh_data(db);
    }
  } else if (kind == "random-cube") {
    const std::string layout = args.value("layout").value_or("split");
    if (layout != "split" && layout != "grid") throw UsageError("unknown --layout '" + layout + "' (split, grid)");
    const std::uint64_t points = args.number("points", 1000, 0, 40'000'000);
    mesh = layout == "split" ? gen::random_cube(points, seed) : gen::jittered_grid_cube(points, seed);
  } else {
    throw UsageError("unknown KIND '" + kind + "' (hole, circle, random-cube)");
  }
  io::write_mesh(mesh, out);
  std::cout << out << ": " << mesh.cell_count() << (mesh.dim == 3 ? " tetrahedra, " : " triangles, ")
            << mesh.vertex_count() << " vertices\n";
  return kOk;
}

}  // namespace meshswap::cli
