#!/usr/bin/env bash
# Swaps Hole, Circle, Rand1 and Rand2 under every criterion (and delaunay,max-min-sine) with
# --db cgal by every linkage and call pattern, and compares each output with --db ours' as
# sets of cells (meshio reads both .vtk files). One line per run; "same" or "DIFFERENT".
#
#   bench/cgal_every_way.sh BUILD_DIR DATA_DIR [WORK_DIR]
#
# BUILD_DIR: a build tree (build/release); DATA_DIR: the folder holding rand1.vtk and
# rand2.vtk. Remote single-entity runs are left out on Rand2 (minutes each). PYTHON: a python3
# with meshio (default Debian's, /usr/bin/python3, where python3-meshio is).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BUILD_DIR DATA_DIR [WORK_DIR]" >&2; exit 2; }
meshswap=$(cd "$1" && pwd)/client/meshswap
data=$(cd "$2" && pwd)
work=${3:-$(mktemp -d "${TMPDIR:-/tmp}/meshswap-cgal-every-way.XXXXXX")}
mkdir -p "$work" && cd "$work"
"$meshswap" generate hole hole.msh >/dev/null
"$meshswap" generate circle circle.msh >/dev/null
cp "$data/rand1.vtk" "$data/rand2.vtk" .

python=${PYTHON:-/usr/bin/python3}
"$python" -c "import meshio" || { echo "$0: $python has no meshio (apt-get install python3-meshio)" >&2; exit 2; }

same_cells() {
  "$python" - "$1" "$2" <<'PY'
import sys, meshio
def cells(f):
    return {tuple(sorted(c)) for b in meshio.read(f).cells if b.type in ("triangle", "tetra") for c in b.data}
print("same" if cells(sys.argv[1]) == cells(sys.argv[2]) else "DIFFERENT")
PY
}

for mesh in hole.msh circle.msh rand1.vtk rand2.vtk; do
  boundary=(); [[ $mesh == rand* ]] && boundary=(--boundary-mutable)
  for criterion in delaunay max-min-sine min-max-angle delaunay,max-min-sine; do
    "$meshswap" swap "$mesh" ours.vtk --criterion "$criterion" "${boundary[@]}" >/dev/null 2>log.txt
    ways=("native" "bypass" "bypass --call-pattern single" "glue" "glue --call-pattern single" "remote --spawn-server")
    [[ $mesh != rand2.vtk ]] && ways+=("remote --spawn-server --call-pattern single")
    for way in "${ways[@]}"; do
      # shellcheck disable=SC2086  # $way holds several options
      if "$meshswap" swap "$mesh" cgal.vtk --criterion "$criterion" "${boundary[@]}" --db cgal --linkage $way >/dev/null 2>log.txt; then
        echo "$mesh | $criterion | $way | $(same_cells ours.vtk cgal.vtk 2>&1 | tail -1)"
      else
        echo "$mesh | $criterion | $way | FAILED: $(tail -1 log.txt)"
      fi
      rm -f cgal.vtk
    done
  done
done
