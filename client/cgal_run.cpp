#include "cgal_run.hpp"

#include <stdexcept>

#include "cgal/cgal_idl.hpp"
#include "cgal/cgal_view_2d.hpp"
#include "cgal/cgal_view_3d.hpp"
#include "cgal/swap_in_place.hpp"
#include "cli_args.hpp"
#include "io/mesh_file_error.hpp"
#include "plan_runner.hpp"

namespace meshswap::cli {

SwapRun run_swaps(cgal::CgalMesh3& mesh, const SwapPlan& plan, const ProgressReport& progress) {
  if (plan.boundary_mutable && !cgal::boundary_on_infinite_cells(mesh.c3t3))
    throw UsageError("--boundary-mutable on CGAL: finite cells outside the complex lie on its boundary");
  return run_plan_in<3>(plan, [&] { return cgal::CgalView3D<cgal::Complex3>(mesh.c3t3); }, progress);
}

SwapRun run_swaps(cgal::CgalMesh2& mesh, const SwapPlan& plan, const ProgressReport& progress) {
  return run_plan_in<2>(plan, [&] { return cgal::CgalView2D(mesh.ct); }, progress);
}

namespace {

/// The mesh swapped in CGAL (a CgalMesh2, a CgalMesh3 or the interfaces over either): CGAL's
/// own checks hold, and it is read back.
template <typename Mesh>
io::MeshData checked_contents(const Mesh& mesh, const std::string& source) {
  if (const std::string fault = cgal::validity_fault(mesh); !fault.empty())
    throw io::MeshFileError(source, "the mesh is not valid in CGAL after the swap: " + fault);
  return cgal::to_mesh_data(mesh);
}

template <typename Mesh>
CgalSwap swap_in(const io::MeshData& data, const std::string& source, const SwapPlan& plan,
                 const ProgressReport& progress) {
  Mesh mesh;
  try {
    cgal::load(mesh, data);
  } catch (const std::invalid_argument& e) {
    throw io::MeshFileError(source, std::string("CGAL: ") + e.what());
  }
  CgalSwap out;
  out.run = run_swaps(mesh, plan, progress);
  out.swapped = checked_contents(mesh, source);
  return out;
}

}  // namespace

CgalSwap swap_in_cgal(const io::MeshData& data, const std::string& source, const SwapPlan& plan,
                      const ProgressReport& progress) {
  return data.dim == 2 ? swap_in<cgal::CgalMesh2>(data, source, plan, progress)
                       : swap_in<cgal::CgalMesh3>(data, source, plan, progress);
}

CgalSwap swap_in_cgal_through(const io::MeshData& data, const std::string& source, Linkage linkage,
                              const ApiCalls& how, const SwapPlan& plan, const ProgressReport& progress) {
  cgal::CgalIdl idl;
  try {
    idl = cgal::new_cgal_idl(data);
  } catch (const std::invalid_argument& e) {
    throw io::MeshFileError(source, std::string("CGAL: ") + e.what());
  }
  CgalSwap out;
  out.run = run_through(idl, linkage, how, plan, progress);
  out.swapped = checked_contents(idl, source);
  return out;
}

}  // namespace meshswap::cli
