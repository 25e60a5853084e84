#!/usr/bin/env bash
# The main job (README, Quick start), on the embedded in-process database: generate the
# paper's poor Hole and Circle meshes, swap them with the Delaunay criterion, print the
# before/after tables, write the meshes and a picture of the angle distributions.
#   usage: client/demo.sh BUILD_DIR OUT_DIR
set -euo pipefail
build=$1
out=$2
meshswap="$build/client/meshswap"
mkdir -p "$out"

for mesh in hole circle; do
  "$meshswap" generate "$mesh" "$out/$mesh-poor.msh"
  echo
  "$meshswap" swap "$out/$mesh-poor.msh" "$out/$mesh-swapped.msh" --criterion delaunay --report "$out/$mesh.json"
  echo
done

# Debian's matplotlib belongs to Debian's python3; another python3 first on PATH may lack it.
python=python3
if ! "$python" -c 'import matplotlib' 2>/dev/null && [ -x /usr/bin/python3 ]; then python=/usr/bin/python3; fi
"$python" "$(dirname "$0")/plot_angles.py" "$out/angles.png" "$out/hole.json" "$out/circle.json"

cat <<MSG
Written to $out/:
  hole-poor.msh, circle-poor.msh         the poor meshes (gmsh's, degraded by swapping)
  hole-swapped.msh, circle-swapped.msh   after Delaunay swapping
  hole.json, circle.json                 the swap reports
  angles.png                             angle distributions before and after (Figure 5)
Look at a mesh with:  gmsh $out/hole-swapped.msh   (or ParaView, after: meshswap swap IN OUT.vtk)
MSG
