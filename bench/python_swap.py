"""Python's swap against the command line's, side by side (bench: timings are never tests).

    PYTHONPATH=build/release/python python3 bench/python_swap.py build/release/client/meshswap \
        ../shared/data/rand1.vtk [rounds]

Alternates rounds of meshswap.swap (the module) and `meshswap swap --report` (a process) on
the same mesh with delaunay,max-min-sine, boundary mutable, and prints the medians of: the
swap's own time (the report's swap_seconds, both ways), the module call's wall time (the
arrays' checks and copies, the classification, the swap, the result) and the command line's
whole process (file reading and writing included)."""
import json
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy

import meshswap


def legacy_vtk(path):
    words = Path(path).read_text().split()
    p, c = words.index("POINTS"), words.index("CELLS")
    n, m = int(words[p + 1]), int(words[c + 1])
    points = numpy.array(words[p + 3:p + 3 + 3 * n], dtype=numpy.float64).reshape(n, 3)
    cells = numpy.array(words[c + 3:c + 3 + 5 * m], dtype=numpy.int64).reshape(m, 5)[:, 1:]
    return points, cells


def main(binary, mesh, rounds=5):
    points, cells = legacy_vtk(mesh)
    options = ["--criterion", "delaunay,max-min-sine", "--boundary-mutable"]
    py_swap, py_call, cli_swap, cli_process = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for _ in range(rounds):
            start = time.perf_counter()
            r = meshswap.swap(points, cells, criterion="delaunay,max-min-sine", boundary_mutable=True)
            py_call.append(time.perf_counter() - start)
            py_swap.append(r.report["swap_seconds"])
            start = time.perf_counter()
            subprocess.run([binary, "swap", mesh, f"{tmp}/out.msh", *options, "--report", f"{tmp}/r.json"],
                           check=True, capture_output=True)
            cli_process.append(time.perf_counter() - start)
            cli_swap.append(json.loads(Path(f"{tmp}/r.json").read_text())["swap_seconds"])
    med = statistics.median
    print(f"swap (kernel): python {med(py_swap):.4f} s, command line {med(cli_swap):.4f} s, "
          f"ratio {med(py_swap) / med(cli_swap):.3f}")
    print(f"python call {med(py_call):.4f} s; command line process {med(cli_process):.4f} s; "
          f"ratio {med(py_call) / med(cli_process):.3f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) > 3 else 5)
