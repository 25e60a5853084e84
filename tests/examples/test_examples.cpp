// The examples run as a user runs them. cgal_swap_c3t3: a Mesh_3 complex swapped in place by
// meshswap beats CGAL's exude_mesh_3 on the same mesh on tets under 10 degrees and on the
// mean min sine, and both complexes stay valid.
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_cli.hpp"

namespace meshswap::testing {
namespace {

/// The three figures of a row of the example's table ("Mesh_3, meshswap, exude_mesh_3").
std::vector<double> row(const std::string& table, const std::string& name) {
  std::smatch m;
  const std::regex re(name + " +([-0-9.]+) +([-0-9.]+) +([-0-9.]+)");
  if (!std::regex_search(table, m, re)) {
    ADD_FAILURE() << "no row '" << name << "' in\n" << table;
    return {0, 0, 0};
  }
  return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3])};
}

TEST(Examples, CgalComplexSwappedInPlaceBeatsExudeMesh3) {
  const CliResult r = run_shell(std::string("'") + CGAL_SWAP_C3T3 + "' --size 0.15");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("both complexes valid"), std::string::npos) << r.out;
  const auto under_10 = row(r.out, "tets under 10 deg"), sine = row(r.out, "mean min sine");
  EXPECT_LT(under_10[1], under_10[2]) << r.out;  // meshswap below exude_mesh_3
  EXPECT_GT(sine[1], sine[2]) << r.out;
  EXPECT_GT(sine[1], sine[0]) << r.out;          // and above the mesh it started from
}

}  // namespace
}  // namespace meshswap::testing
