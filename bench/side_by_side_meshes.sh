# Sourced by bench/threads.sh and bench/mpi.sh: the meshes they swap side by side, written to
# $out by $meshswap and listed in the array `meshes`: random-cube grid of ~10^6 tets (180,000
# points) and split of ~10^6 (333,000 points); DATA_DIR=folder adds Rand2 (rand2.vtk); BIG=1
# adds the grid of ~10^7 tets (1,800,000 points).
meshes=()
"$meshswap" generate random-cube "$out/grid1m.msh" --points 180000 --layout grid >/dev/null
meshes+=("$out/grid1m.msh")
"$meshswap" generate random-cube "$out/split1m.msh" --points 333000 --layout split >/dev/null
meshes+=("$out/split1m.msh")
if [ -n "${DATA_DIR:-}" ]; then meshes+=("$(cd "$DATA_DIR" && pwd)/rand2.vtk"); fi
if [ "${BIG:-0}" = 1 ]; then
  "$meshswap" generate random-cube "$out/grid10m.msh" --points 1800000 --layout grid >/dev/null
  meshes+=("$out/grid10m.msh")
fi
