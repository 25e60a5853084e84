// _meshswap: the compiled half of the Python module `meshswap` (python/meshswap/__init__.py
// is the other): numpy arrays in, swap_arrays, numpy arrays out. The GIL is released while
// the swap runs; it is taken back only to call a Python quality measure and, now and then,
// to look for a signal (Ctrl-C raises KeyboardInterrupt and returns nothing).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // std::optional arguments

#include <optional>

#include "cli_args.hpp"
#include "io/mesh_file_error.hpp"
#include "io/mesh_io.hpp"
#include "swap_arrays.hpp"
#include "swap_run.hpp"

namespace py = pybind11;

namespace meshswap::python {
namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Indices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// A Python callable as the paper's QualMeasure: measure(cell) with cell a (k, 3) array of
/// the cell's vertex coordinates, positively oriented; returns a float.
class PythonMeasure final : public swap::QualMeasure {
 public:
  PythonMeasure(py::function f, bool minimize) : f_(std::move(f)), minimize_(minimize) {}
  double calc_quality(std::span<const std::array<double, 3>> cell) const override {
    const py::gil_scoped_acquire gil;
    py::array_t<double> a({static_cast<py::ssize_t>(cell.size()), py::ssize_t{3}});
    auto view = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < cell.size(); ++i)
      for (std::size_t k = 0; k < 3; ++k) view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = cell[i][k];
    return f_(a).cast<double>();
  }
  bool should_minimize() const override { return minimize_; }

 private:
  py::function f_;
  bool minimize_;
};

/// 3 coordinates per point. An (n, 3) array of float64 in C order is borrowed, not copied:
/// the swap reads it in place (it moves no point) and `points` outlives the call. An (n, 2)
/// array is copied once, with z = 0, into the 3 per point the database keeps.
swap::Coordinates xyz_of(const Points& points) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw py::value_error("points must be an (n, 2) or (n, 3) array");
  const auto n = static_cast<std::size_t>(points.shape(0)), d = static_cast<std::size_t>(points.shape(1));
  if (d == 3) return swap::Coordinates::borrowed({points.data(), 3 * n});
  swap::LargeVector<double> xyz(3 * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) xyz[3 * i + k] = points.data()[d * i + k];
  return xyz;
}

/// Waits for Python's signal handlers: KeyboardInterrupt (or a handler's exception) stops the swap.
void check_signals() {
  const py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::tuple swap(const Points& points, const Indices& cells, std::optional<Indices> regions, const std::string& criteria,
               std::optional<py::function> measure, bool minimize, bool recursion, bool edge_swap, bool boundary_mutable,
               int max_edge_ring, bool attack, std::optional<double> only_worse_than, std::optional<double> time_limit,
               std::optional<unsigned> threads, std::size_t patch_cells, const std::string& stats) {
  if (threads && *threads == 0) throw py::value_error("threads must be at least 1 (or None: the serial kernel)");
  if (max_edge_ring < 3 || max_edge_ring > swap::kMaxEdgeRing)
    throw py::value_error("max_edge_ring must be between 3 and " + std::to_string(swap::kMaxEdgeRing));
  if (only_worse_than && !(*only_worse_than > 0 && *only_worse_than < 90))
    throw py::value_error("only_worse_than must be above 0 and below 90 (degrees)");
  if (time_limit && !(*time_limit > 0)) throw py::value_error("time_limit must be above 0 (seconds)");
  if (stats != "basic" && stats != "full") throw py::value_error("stats must be \"basic\" or \"full\", not \"" + stats + "\"");
  if (cells.ndim() != 2 || (cells.shape(1) != 3 && cells.shape(1) != 4))
    throw py::value_error("cells must be an (m, 3) array of triangles or an (m, 4) array of tetrahedra");
  if (regions && regions->ndim() != 1) throw py::value_error("regions must be a one-dimensional array, one per cell");
  const int dim = static_cast<int>(cells.shape(1)) - 1;
  swap::Coordinates xyz = xyz_of(points);
  std::optional<PythonMeasure> user;
  ArraySwapOptions options;
  if (measure) {
    user.emplace(*measure, minimize);
    options.criteria = {swap::Criterion::user};
    options.user = &*user;
  } else {
    options.criteria = cli::parse_criteria(criteria);
  }
  options.recursion = recursion;
  options.edge_swapping = edge_swap;
  options.boundary_mutable = boundary_mutable;
  options.max_edge_ring = max_edge_ring;
  options.attack = attack;
  options.only_worse_than_deg = only_worse_than;
  options.time_limit_seconds = time_limit;
  options.threads = threads.value_or(0);
  options.patch_cells = patch_cells;
  options.statistics = stats == "full" ? quality::Statistics::full : quality::Statistics::basic;
  options.poll = check_signals;
  const std::span<const std::int64_t> cell_span(cells.data(), static_cast<std::size_t>(cells.size()));
  const std::span<const std::int64_t> region_span =
      regions ? std::span<const std::int64_t>(regions->data(), static_cast<std::size_t>(regions->size()))
              : std::span<const std::int64_t>();
  ArraySwapResult r;
  {
    const py::gil_scoped_release unlocked;
    r = swap_arrays(dim, std::move(xyz), cell_span, region_span, options);
  }
  Indices out_cells({static_cast<py::ssize_t>(r.cells.size() / static_cast<std::size_t>(dim + 1)), py::ssize_t{dim + 1}});
  std::copy(r.cells.begin(), r.cells.end(), out_cells.mutable_data());
  py::array_t<std::int32_t> out_regions(static_cast<py::ssize_t>(r.regions.size()));
  std::copy(r.regions.begin(), r.regions.end(), out_regions.mutable_data());
  return py::make_tuple(out_cells, out_regions, r.report_json, r.reoriented_cells);
}

}  // namespace
}  // namespace meshswap::python

PYBIND11_MODULE(_meshswap, m) {
  m.doc() = "meshswap's compiled core: see the package meshswap";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const meshswap::io::MeshFileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const meshswap::cli::UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::tuple region_names(std::size(meshswap::io::kRegionArrayNames));
  for (std::size_t i = 0; i < region_names.size(); ++i) region_names[i] = py::str(std::string(meshswap::io::kRegionArrayNames[i]));
  m.attr("REGION_NAMES") = region_names;
  m.def("swap", &meshswap::python::swap, py::arg("points"), py::arg("cells"), py::arg("regions"), py::arg("criteria"),
        py::arg("measure"), py::arg("minimize"), py::arg("recursion"), py::arg("edge_swap"), py::arg("boundary_mutable"),
        py::arg("max_edge_ring"), py::arg("attack"), py::arg("only_worse_than"), py::arg("time_limit"),
        py::arg("threads"), py::arg("patch_cells"), py::arg("stats"),
        "swap(points, cells, regions, criteria, measure, minimize, recursion, edge_swap, boundary_mutable, "
        "max_edge_ring, attack, only_worse_than, time_limit, threads, patch_cells, stats) -> "
        "(cells, regions, report_json, reoriented_cells)");
}
