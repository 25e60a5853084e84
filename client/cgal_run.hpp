#pragma once
// The swap on CGAL's database (server/cgal/): the mesh loaded into a C3T3 and swapped there
// through the view straight over it (the native linkage on CGAL), then read back.
#include <string>

#include "cgal/cgal_mesh_2.hpp"
#include "cgal/cgal_mesh_3.hpp"
#include "io/mesh_data.hpp"
#include "linkage.hpp"
#include "swap_run.hpp"

namespace meshswap::cli {

/// The plan on the C3T3, in place. A boundary swap (plan.boundary_mutable) needs infinite
/// cells beyond the complex's boundary, as a loaded mesh has: a UsageError else.
SwapRun run_swaps(cgal::CgalMesh3& mesh, const SwapPlan& plan, const ProgressReport& progress = {});
/// The plan on the constrained triangulation, in place.
SwapRun run_swaps(cgal::CgalMesh2& mesh, const SwapPlan& plan, const ProgressReport& progress = {});

struct CgalSwap {
  io::MeshData swapped;
  SwapRun run;
};

/// `data` (read from `source`) loaded into CGAL (2D or 3D), swapped, checked valid by CGAL's own checks
/// (cgal::validity_fault) and read back. A mesh CGAL refuses, or one it finds invalid after
/// the swap, is a MeshFileError naming `source`.
CgalSwap swap_in_cgal(const io::MeshData& data, const std::string& source, const SwapPlan& plan,
                      const ProgressReport& progress = {});

/// The same through the IDL's interfaces over CGAL (server/cgal/cgal_idl.hpp), by `linkage`
/// bypass or glue.
CgalSwap swap_in_cgal_through(const io::MeshData& data, const std::string& source, Linkage linkage,
                              const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress = {});

}  // namespace meshswap::cli
