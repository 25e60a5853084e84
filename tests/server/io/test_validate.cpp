// validate_mesh_data on generated data: one fault at a time, each named in the message.
#include <gtest/gtest.h>

#include "io/mesh_io.hpp"
#include "io_test_support.hpp"

namespace meshswap::io {
namespace {

void expect_invalid(const MeshData& m, const std::string& words) {
  try {
    validate_mesh_data(m, "generated");
    ADD_FAILURE() << "accepted; expected: " << words;
  } catch (const MeshFileError& e) {
    EXPECT_EQ(e.file(), "generated");
    EXPECT_NE(e.reason().find(words), std::string::npos) << "'" << words << "' is not in: " << e.what();
  }
}

MeshData cube() {
  MeshData m = test::kuhn_cube();
  infer_boundary_classification(m);
  return m;
}

TEST(IoValidate, HandBuiltAndInferredMeshesAreValid) {
  EXPECT_NO_THROW(validate_mesh_data(test::classified_square(), "square"));
  EXPECT_NO_THROW(validate_mesh_data(cube(), "cube"));
}

TEST(IoValidate, Shape) {
  MeshData m = test::classified_square();
  m.dim = 1;
  expect_invalid(m, "mesh dimension is 1, expected 2 or 3");
  m = test::classified_square();
  m.vertex_class.pop_back();
  expect_invalid(m, "vertex classification has 3 entries, expected 4");
  m = test::classified_square();
  m.cell_class.push_back({2, 1});
  expect_invalid(m, "cell classification has 3 entries, expected 2");
  m = test::classified_square();
  m.lower.push_back({1, {0, 1}, {{1, 1}}});
  expect_invalid(m, "lower elements of dimension 1 in a 2D mesh");
}

TEST(IoValidate, InvertedCell) {
  MeshData m = test::classified_square();
  std::swap(m.cells[1], m.cells[2]);
  expect_invalid(m, "cell 0 (vertices 0 2 1) is inverted (negative area)");
}

TEST(IoValidate, FacetListedTwice) {
  MeshData m = test::classified_square();
  m.facets.insert(m.facets.end(), {1, 0});
  m.facet_class.push_back({1, 1});
  expect_invalid(m, "facet (0 1) is listed twice (facets 0 and 4)");
}

TEST(IoValidate, InterfaceFacetMustBeListed) {
  MeshData m = test::classified_square();
  m.model.push_back({{2, 2}, "", {}});
  m.cell_class[1] = {2, 2};
  expect_invalid(m, "interface facet (0 2) of cell 0 is not listed");
}

TEST(IoValidate, ClassificationNamesTheModel) {
  MeshData m = test::classified_square();
  m.vertex_class[1] = {0, 7};
  expect_invalid(m, "vertex 1 is classified on (0, 7), which is not in the model");
  m = test::classified_square();
  m.cell_class = {{2, 7}, {2, 7}};
  expect_invalid(m, "cell 0 is classified on (2, 7), which is not in the model");
  m = test::classified_square();
  m.facet_class[2] = {2, 1};
  expect_invalid(m, "facet 2 is classified on (2, 1), not on a model entity of dimension 1");
  m = test::classified_square();
  m.model[4].boundary_tags.push_back(9);  // curve 1 bounded by a point 9 that does not exist
  expect_invalid(m, "the boundary of model entity (1, 1) is classified on (0, 9), which is not in the model");
  m = test::classified_square();
  m.physicals[0].entity_tags.push_back(8);
  expect_invalid(m, "physical group (1, 20)");
  m = test::classified_square();
  m.model.push_back(m.model[0]);
  expect_invalid(m, "model entity (0, 1) is listed twice");
}

TEST(IoValidate, LowerElementsNeedTheirEntity) {
  MeshData m = cube();
  m.lower[0].classes[0] = {1, 1};
  expect_invalid(m, "point element 0 is classified on (1, 1), not on a model entity of dimension 0");
}

}  // namespace
}  // namespace meshswap::io
