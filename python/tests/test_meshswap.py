"""The Python module against the command line: the same cells from the same mesh, errors as
the command line words them, a Python quality measure obeyed, meshio meshes in and out.
Meshes are made by `meshswap generate` (MESHSWAP_BINARY) and read with meshio, never by the
module under test."""
import os
import signal
import subprocess
import sys

import meshio
import numpy
import pytest

import meshswap

BINARY = os.environ["MESHSWAP_BINARY"]


def run(*args):
    subprocess.run([BINARY, *args], check=True, capture_output=True)


@pytest.fixture(scope="module")
def hole(tmp_path_factory):
    """The paper's poor Hole mesh (2D), as meshio reads our .vtk of it."""
    path = tmp_path_factory.mktemp("hole") / "hole.vtk"
    run("generate", "hole", str(path))
    return path


@pytest.fixture(scope="module")
def cube(tmp_path_factory):
    """A random cube of 300 points split into tets (3D)."""
    path = tmp_path_factory.mktemp("cube") / "cube.vtk"
    run("generate", "random-cube", str(path), "--points", "300", "--seed", "5")
    return path


def cells_of(mesh, kind):
    return numpy.concatenate([b.data for b in mesh.cells if b.type == kind])


def command_line_swap(path, tmp_path, *options):
    out = tmp_path / ("out-" + path.name)
    run("swap", str(path), str(out), *options)
    return meshio.read(out)


@pytest.mark.parametrize("criterion", ["delaunay", "min-max-angle", "delaunay,min-max-angle"])
def test_2d_gives_the_command_lines_cells(hole, tmp_path, criterion):
    mesh = meshio.read(hole)
    result = meshswap.swap(mesh.points[:, :2], cells_of(mesh, "triangle"), criterion=criterion)
    expected = command_line_swap(hole, tmp_path, "--criterion", criterion)
    assert numpy.array_equal(result.cells, cells_of(expected, "triangle"))
    assert result.report["swaps"] > 0
    assert result.report["dim"] == 2


def test_stats_full_adds_the_non_delaunay_count(hole):
    mesh = meshio.read(hole)
    points, cells = mesh.points[:, :2], cells_of(mesh, "triangle")
    basic = meshswap.swap(points, cells)
    assert "non_delaunay_facets" not in basic.report["quality_before"]
    full = meshswap.swap(points, cells, stats="full")
    assert full.report["quality_before"]["non_delaunay_facets"] > 0
    assert full.report["quality_after"]["non_delaunay_facets"] == 0
    with pytest.raises(ValueError, match="stats"):
        meshswap.swap(points, cells, stats="fast")


def test_3d_gives_the_command_lines_cells(cube, tmp_path):
    mesh = meshio.read(cube)
    result = meshswap.swap(mesh.points, cells_of(mesh, "tetra"), criterion=["delaunay", "max-min-sine"],
                           boundary_mutable=True)
    expected = command_line_swap(cube, tmp_path, "--criterion", "delaunay,max-min-sine", "--boundary-mutable")
    assert numpy.array_equal(result.cells, cells_of(expected, "tetra"))
    assert [s["criterion"] for s in result.report["steps"]] == ["delaunay", "max-min-sine"]
    assert result.report["quality_after"]["min_angle"] > result.report["quality_before"]["min_angle"]


def test_points_are_only_read_in_any_layout(cube):
    """(n, 3) float64 in C order is read in place (a read-only array is enough); a Fortran-order
    or float32 copy of it gives the same cells."""
    mesh = meshio.read(cube)
    tets = cells_of(mesh, "tetra")
    points = numpy.array(mesh.points, dtype=numpy.float64, order="C")
    kept = points.copy()
    points.flags.writeable = False
    in_place = meshswap.swap(points, tets, criterion="max-min-sine")
    assert numpy.array_equal(points, kept)
    assert numpy.array_equal(meshswap.swap(numpy.asfortranarray(points), tets, criterion="max-min-sine").cells,
                             in_place.cells)
    rounded = points.astype(numpy.float32)
    assert numpy.array_equal(meshswap.swap(rounded, tets, criterion="max-min-sine").cells,
                             meshswap.swap(rounded.astype(numpy.float64), tets, criterion="max-min-sine").cells)


def test_threads_give_the_command_lines_cells_for_any_count(cube, tmp_path):
    """A cube cut into small patches: the same cells as `meshswap swap --threads` for 1, 2
    and 3 threads; a Python measure is obeyed on threads too; 0 threads is a ValueError."""
    mesh = meshio.read(cube)
    tets = cells_of(mesh, "tetra")
    expected = command_line_swap(cube, tmp_path, "--criterion", "delaunay,max-min-sine", "--threads", "2",
                                 "--patch-cells", "100")
    for threads in (1, 2, 3):
        result = meshswap.swap(mesh.points, tets, criterion="delaunay,max-min-sine", threads=threads, patch_cells=100)
        assert numpy.array_equal(result.cells, cells_of(expected, "tetra")), threads
    # A measure in Python costs ~10-100 us a call, and the attack on the bad tets calls it for
    # every tet it considers: a smaller cube and a measure of few numpy calls.
    small_path = tmp_path / "small.vtk"
    run("generate", "random-cube", str(small_path), "--points", "120", "--seed", "5")
    small = meshio.read(small_path)
    small_tets = cells_of(small, "tetra")
    by_thread = meshswap.swap(small.points, small_tets, criterion=volume_length_quality, threads=2, patch_cells=100)
    alone = meshswap.swap(small.points, small_tets, criterion=volume_length_quality, threads=1, patch_cells=100)
    assert by_thread.report["swaps"] > 0
    assert numpy.array_equal(by_thread.cells, alone.cells)
    with pytest.raises(ValueError, match="threads"):
        meshswap.swap(mesh.points, tets, threads=0)


def test_attack_options_give_the_command_lines_cells(cube, tmp_path):
    """attack=False, only_worse_than and max_edge_ring as `--no-attack`, `--only-worse-than`
    and `--max-edge-ring`; out-of-range values are ValueErrors naming the option."""
    mesh = meshio.read(cube)
    tets = cells_of(mesh, "tetra")
    for kwargs, flags in (({"attack": False}, ["--no-attack"]),
                          ({"only_worse_than": 15.0}, ["--only-worse-than", "15"]),
                          ({"max_edge_ring": 5}, ["--max-edge-ring", "5"])):
        result = meshswap.swap(mesh.points, tets, criterion="max-min-sine", **kwargs)
        expected = command_line_swap(cube, tmp_path, "--criterion", "max-min-sine", *flags)
        assert numpy.array_equal(result.cells, cells_of(expected, "tetra")), kwargs
    kinds = meshswap.swap(mesh.points, tets, criterion="max-min-sine", attack=False).report["steps"][0]["by_kind"]
    assert not any(kind.startswith("multi-face") for kind in kinds)
    for kwargs, name in (({"only_worse_than": 90}, "only_worse_than"), ({"time_limit": 0}, "time_limit"),
                         ({"max_edge_ring": 33}, "max_edge_ring")):
        with pytest.raises(ValueError, match=name):
            meshswap.swap(mesh.points, tets, criterion="max-min-sine", **kwargs)


def test_a_time_limit_stops_with_whole_cells(tmp_path):
    """A swap stopped at its time limit says so in its report; its cells are positive and fill
    the volume the input did."""
    path = tmp_path / "big.vtk"
    run("generate", "random-cube", str(path), "--points", "5000")
    mesh = meshio.read(path)
    tets = cells_of(mesh, "tetra")
    result = meshswap.swap(mesh.points, tets, criterion="max-min-sine", time_limit=0.01)
    assert result.report["steps"][0]["time_limit_hit"]
    volumes = signed_volumes(mesh.points, result.cells)
    assert (volumes > 0).all()
    assert volumes.sum() == pytest.approx(signed_volumes(mesh.points, tets).sum(), rel=1e-12)


def volume_length_quality(cell):
    """The tet's volume over its squared edge lengths' sum to the power 3/2 (0 for a flat tet)."""
    edges = cell[[1, 2, 3, 2, 3, 3]] - cell[[0, 0, 0, 1, 1, 2]]
    return numpy.dot(numpy.cross(edges[0], edges[1]), edges[2]) / (edges * edges).sum() ** 1.5


def max_min_dihedral_sine(cell):
    """The smallest sine of the tet's six dihedral angles, in numpy, independently of the module."""
    faces = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]
    normals = [numpy.cross(cell[b] - cell[a], cell[c] - cell[a]) for a, b, c in faces]
    normals = [n / numpy.linalg.norm(n) for n in normals]
    return min(numpy.linalg.norm(numpy.cross(normals[i], normals[j])) for i in range(4) for j in range(i + 1, 4))


def signed_volumes(points, tets):
    a, b, c, d = (points[tets[:, i]] for i in range(4))
    return numpy.einsum("ij,ij->i", numpy.cross(b - a, c - a), d - a) / 6


def test_regions_are_kept_and_never_crossed(cube):
    mesh = meshio.read(cube)
    tets = cells_of(mesh, "tetra")
    centroid_x = mesh.points[tets].mean(axis=1)[:, 0]
    regions = numpy.where(centroid_x < numpy.median(centroid_x), 1, 2)
    result = meshswap.swap(mesh.points, tets, regions=regions, criterion="max-min-sine")
    after = signed_volumes(mesh.points, result.cells)
    assert (after > 0).all()
    before = signed_volumes(mesh.points, tets)
    for region in (1, 2):
        assert after[result.regions == region].sum() == pytest.approx(before[regions == region].sum(), rel=1e-12)


def test_an_inverted_cell_is_reoriented_and_counted():
    points = numpy.array([[0, 0], [1, 0], [0, 1], [1, 1]], dtype=float)
    result = meshswap.swap(points, [[0, 2, 1], [1, 3, 2]])
    assert result.report["reoriented_cells"] == 1
    assert (signed_areas(points, result.cells) > 0).all()


def signed_areas(points, triangles):
    a, b, c = (points[triangles[:, i]] for i in range(3))
    return ((b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]) / 2


@pytest.mark.parametrize("cells, words", [
    ([[0, 1, 7]], "cell 0 names vertex 7, but there are only 4 vertices"),
    ([[0, 1, 3], [0, 1, 3]], "are duplicates"),
    ([[0, 1, 1]], "is flat (zero area)"),
    ([[0, 1]], "cells must be an (m, 3) array"),
])
def test_bad_meshes_raise_the_command_lines_message(cells, words):
    points = numpy.array([[0, 0], [1, 0], [0, 1], [1, 1]], dtype=float)
    with pytest.raises(ValueError) as error:
        meshswap.swap(points, cells)
    assert words in str(error.value)


def test_an_unknown_criterion_is_a_value_error():
    with pytest.raises(ValueError, match="best"):
        meshswap.swap([[0, 0], [1, 0], [0, 1]], [[0, 1, 2]], criterion="best")


def min_angle(cell):
    """The smallest angle of a triangle (radians): a Python measure."""
    angles = []
    for i in range(3):
        u, v = cell[(i + 1) % 3] - cell[i], cell[(i + 2) % 3] - cell[i]
        angles.append(numpy.arccos(numpy.dot(u, v) / numpy.linalg.norm(u) / numpy.linalg.norm(v)))
    return min(angles)


def test_a_python_measure_is_obeyed(hole):
    mesh = meshio.read(hole)
    triangles = cells_of(mesh, "triangle")
    result = meshswap.swap(mesh.points[:, :2], triangles, criterion=min_angle)
    worst = lambda cells: min(min_angle(mesh.points[c]) for c in cells)
    assert result.report["swaps"] > 0
    assert worst(result.cells) > worst(triangles)
    assert result.report["steps"][0]["criterion"] == "user"


def test_a_constant_measure_swaps_nothing(hole):
    mesh = meshio.read(hole)
    result = meshswap.swap(mesh.points[:, :2], cells_of(mesh, "triangle"), criterion=lambda cell: 1.0)
    assert result.report["swaps"] == 0


def test_an_exception_in_the_measure_stops_the_swap(hole):
    mesh = meshio.read(hole)
    def broken(cell):
        raise ZeroDivisionError("the measure broke")
    with pytest.raises(ZeroDivisionError, match="the measure broke"):
        meshswap.swap(mesh.points[:, :2], cells_of(mesh, "triangle"), criterion=broken)


def test_ctrl_c_stops_the_swap_with_keyboard_interrupt(hole):
    mesh = meshio.read(hole)
    calls = []
    def interrupted(cell):
        calls.append(1)
        if len(calls) == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C would, during the swap
        return min_angle(cell)
    with pytest.raises(KeyboardInterrupt):
        meshswap.swap(mesh.points[:, :2], cells_of(mesh, "triangle"), criterion=interrupted)


def test_swap_meshio_keeps_points_and_regions(cube):
    mesh = meshio.read(cube)
    tets = cells_of(mesh, "tetra")
    regions = numpy.where(mesh.points[tets].mean(axis=1)[:, 2] < 0.5, 3, 4)
    source = meshio.Mesh(mesh.points, [("tetra", tets)], cell_data={"gmsh:physical": [regions]})
    swapped = meshswap.swap_meshio(source, criterion="max-min-sine")
    assert swapped.points is source.points
    new_tets = cells_of(swapped, "tetra")
    new_regions = swapped.cell_data["gmsh:physical"][0]
    assert len(new_regions) == len(new_tets)
    assert set(new_regions) == {3, 4}
    for region in (3, 4):
        assert signed_volumes(mesh.points, new_tets[new_regions == region]).sum() == pytest.approx(
            signed_volumes(mesh.points, tets[regions == region]).sum(), rel=1e-12)


def legacy_vtk_points_and_tets(path):
    """POINTS and CELLS of an ASCII legacy VTK file of tets, the points as the doubles their
    text says (meshio would round points declared "float" to float32)."""
    words = path.read_text().split()
    p = words.index("POINTS")
    n = int(words[p + 1])
    points = numpy.array(words[p + 3:p + 3 + 3 * n], dtype=numpy.float64).reshape(n, 3)
    c = words.index("CELLS")
    m = int(words[c + 1])
    cells = numpy.array(words[c + 3:c + 3 + 5 * m], dtype=numpy.int64).reshape(m, 5)[:, 1:]
    return points, cells


def test_rand1_gives_the_command_lines_cells(tmp_path):
    import pathlib
    rand1 = pathlib.Path(os.environ.get("MESHSWAP_SHARED_DATA", "")) / "rand1.vtk"
    if not rand1.exists():
        pytest.skip("rand1.vtk not found in MESHSWAP_SHARED_DATA")
    points, tets = legacy_vtk_points_and_tets(rand1)
    result = meshswap.swap(points, tets, criterion="delaunay,max-min-sine", boundary_mutable=True)
    expected = command_line_swap(rand1, tmp_path, "--criterion", "delaunay,max-min-sine", "--boundary-mutable")
    assert numpy.array_equal(result.cells, cells_of(expected, "tetra"))


def test_the_readme_example_runs(cube, tmp_path):
    example = os.path.join(os.path.dirname(__file__), "..", "examples", "swap_meshio.py")
    out = subprocess.run([sys.executable, example, str(cube), str(tmp_path / "swapped.vtk")], check=True,
                         capture_output=True, text=True).stdout
    before, after = (float(w) for w in out.split() if w.replace(".", "", 1).isdigit())
    assert after > before
    assert meshio.read(tmp_path / "swapped.vtk").cells_dict["tetra"].shape[1] == 4
