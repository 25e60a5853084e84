// Medit files that list a facet more than once (io/facet_copies.hpp): two tets on the facet
// (0 1 2), tet 0 on the side of vertex 3, tet 1 on the side of vertex 4, written by hand the
// way CGAL's output_to_medit writes them (each surface facet twice, once per orientation).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

//            3                  vertices 1-based in the file: 1 (0,0,0) 2 (1,0,0) 3 (0,1,0)
//           /|\                 4 (0,0,1) above, 5 (0,0,-1) below; tets 1 2 3 4 and 1 3 2 5
//          / | \                (both positive); the shared facet (0 1 2) 0-based.
//         0--|--2
//          \ | /
//            1     and 4 below the plane z = 0
std::string two_tets(int region_below, const std::string& triangles) {
  return "MeshVersionFormatted 2\nDimension 3\nVertices\n5\n0 0 0 0\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 -1 0\n"
         "Triangles\n" + triangles + "Tetrahedra\n2\n1 2 3 4 1\n1 3 2 5 " + std::to_string(region_below) + "\nEnd\n";
}

/// The six outer triangles, each twice (either orientation) with the references given.
std::string outer_twice(int above, int below) {
  const std::string a = std::to_string(above), b = std::to_string(below);
  return "1 2 4 " + a + "\n4 2 1 " + a + "\n2 3 4 " + a + "\n4 3 2 " + a + "\n3 1 4 " + a + "\n4 1 3 " + a + "\n" +
         "1 5 2 " + b + "\n2 5 1 " + b + "\n2 5 3 " + b + "\n3 5 2 " + b + "\n3 5 1 " + b + "\n1 5 3 " + b + "\n";
}

class IoFacetCopies : public ::testing::Test {
 protected:
  MeshData read(const std::string& text, ReadReport* report = nullptr) {
    test::write_text(dir / "two.mesh", text);
    return read_mesh(dir / "two.mesh", report);
  }
  test::ScratchDir dir;
};

TEST_F(IoFacetCopies, CopiesOfTheSameReferenceAreOneFacet) {
  ReadReport report;
  const MeshData m = read(two_tets(1, "12\n" + outer_twice(1, 1)), &report);
  EXPECT_EQ(m.facet_count(), 6u);
  EXPECT_EQ(report.merged_facet_copies, 6u);
  EXPECT_EQ(report.interface_faces_from_pairs, 0u);
  for (const auto& r : m.facet_class) EXPECT_EQ(r, (ModelRef{2, 1}));
}

TEST_F(IoFacetCopies, TwoReferencesOnAnInterfaceNameAFaceOfItsOwn) {
  // The interface (1 2 3) twice, refs 1 and 2 (CGAL: the smaller subdomain first); the
  // outside of region 1 ref 1, of region 2 ref 2: the new face is tagged after the largest, 2.
  const std::string triangles = "14\n" + outer_twice(1, 2) + "1 2 3 1\n3 2 1 2\n";
  ReadReport report;
  const MeshData m = read(two_tets(2, triangles), &report);
  EXPECT_EQ(report.merged_facet_copies, 7u);
  EXPECT_EQ(report.interface_faces_from_pairs, 1u);
  ASSERT_EQ(m.facet_count(), 7u);
  std::set<ModelRef> faces;
  for (const auto& e : m.model)
    if (e.ref.dim == 2) faces.insert(e.ref);
  EXPECT_EQ(faces, (std::set<ModelRef>{{2, 1}, {2, 2}, {2, 3}}));
  const auto interface = std::find_if(m.facet_class.begin(), m.facet_class.end(), [](ModelRef r) { return r.tag == 3; });
  ASSERT_NE(interface, m.facet_class.end());
  EXPECT_EQ(std::count(m.facet_class.begin(), m.facet_class.end(), ModelRef{2, 3}), 1);
  const auto f = static_cast<std::size_t>(interface - m.facet_class.begin());
  std::vector<std::uint32_t> v(m.facets.begin() + static_cast<std::ptrdiff_t>(3 * f), m.facets.begin() + static_cast<std::ptrdiff_t>(3 * f + 3));
  EXPECT_EQ(v, (std::vector<std::uint32_t>{0, 1, 2})) << "the first copy's order";
}

TEST_F(IoFacetCopies, DifferentReferencesOnABoundaryFacetAreAnError) {
  std::string triangles = outer_twice(1, 1);
  triangles.replace(triangles.find("4 2 1 1"), 7, "4 2 1 5");
  test::write_text(dir / "two.mesh", two_tets(1, "12\n" + triangles));
  test::expect_read_error(dir / "two.mesh", {"facet (0 1 3)", "listed 2 times", "references 1 and 5", "interface"});
}

TEST_F(IoFacetCopies, DifferentReferencesInsideOneRegionAreAnError) {
  test::write_text(dir / "two.mesh", two_tets(1, "14\n" + outer_twice(1, 1) + "1 2 3 1\n3 2 1 2\n"));
  test::expect_read_error(dir / "two.mesh", {"facet (0 1 2)", "references 1 and 2"});
}

TEST_F(IoFacetCopies, ThreeReferencesAreAnError) {
  test::write_text(dir / "two.mesh", two_tets(2, "15\n" + outer_twice(1, 2) + "1 2 3 1\n3 2 1 2\n2 1 3 4\n"));
  test::expect_read_error(dir / "two.mesh", {"facet (0 1 2)", "listed 3 times", "references 1, 2 and 4"});
}

TEST_F(IoFacetCopies, ACopiedTriangleOnNoCellIsStillAnError) {
  test::write_text(dir / "two.mesh", two_tets(1, "14\n" + outer_twice(1, 1) + "1 4 5 1\n5 4 1 1\n"));
  test::expect_read_error(dir / "two.mesh", {"(0 3 4)", "is not a face of any cell"});
}

TEST_F(IoFacetCopies, OtherFormatsStillRefuseAFacetListedTwice) {
  MeshData m = test::kuhn_cube();
  infer_boundary_classification(m);
  m.facets.insert(m.facets.end(), m.facets.begin(), m.facets.begin() + 3);
  m.facet_class.push_back(m.facet_class.front());
  test::write_text(dir / "cube.msh", test::msh22_text(m));
  test::expect_read_error(dir / "cube.msh", {"is listed twice"});
}

}  // namespace
}  // namespace meshswap::io
