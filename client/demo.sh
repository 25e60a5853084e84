#!/usr/bin/env bash
# The main job (README, Quick start), on the embedded in-process database: generate the
# paper's poor Hole and Circle meshes, swap them with the Delaunay criterion, print the
# before/after tables, write the meshes and a picture of the angle distributions; then, when
# the paper's Rand1/Rand2 are found in DATA_DIR, swap them (Delaunay, then max-min sine) and
# picture their dihedral angles.
#   usage: client/demo.sh BUILD_DIR OUT_DIR [DATA_DIR]
set -euo pipefail
build=$1
out=$2
data=${3:-}
meshswap="$build/client/meshswap"
mkdir -p "$out"

for mesh in hole circle; do
  "$meshswap" generate "$mesh" "$out/$mesh-poor.msh"
  echo
  "$meshswap" swap "$out/$mesh-poor.msh" "$out/$mesh-swapped.msh" --criterion delaunay --report "$out/$mesh.json"
  echo
done

rand_reports=()
for mesh in rand1 rand2; do
  if [ -n "$data" ] && [ -f "$data/$mesh.vtk" ]; then
    "$meshswap" swap "$data/$mesh.vtk" "$out/$mesh-swapped.msh" --criterion delaunay,max-min-sine \
      --boundary-mutable --report "$out/$mesh.json"
    echo
    rand_reports+=("$out/$mesh.json")
  fi
done

# Debian's matplotlib belongs to Debian's python3; another python3 first on PATH may lack it.
python=python3
if ! "$python" -c 'import matplotlib' 2>/dev/null && [ -x /usr/bin/python3 ]; then python=/usr/bin/python3; fi
"$python" "$(dirname "$0")/plot_angles.py" "$out/angles.png" "$out/hole.json" "$out/circle.json"
if [ ${#rand_reports[@]} -gt 0 ]; then
  "$python" "$(dirname "$0")/plot_angles.py" "$out/dihedrals.png" "${rand_reports[@]}"
fi

cat <<MSG
Written to $out/:
  hole-poor.msh, circle-poor.msh         the poor meshes (gmsh's, degraded by swapping)
  hole-swapped.msh, circle-swapped.msh   after Delaunay swapping
  hole.json, circle.json                 the swap reports
  angles.png                             angle distributions before and after (Figure 5)
MSG
if [ ${#rand_reports[@]} -gt 0 ]; then
  cat <<MSG
  rand1-swapped.msh, rand2-swapped.msh   Rand1/Rand2 after Delaunay then max-min sine
  rand1.json, rand2.json                 their swap reports
  dihedrals.png                          dihedral angle distributions before and after (Figure 6)
MSG
else
  echo "  (Rand1/Rand2 not found in ${data:-DATA_DIR}: no 3D part, no dihedrals.png)"
fi
cat <<MSG
Look at a mesh with:  gmsh $out/hole-swapped.msh   (or ParaView, after: meshswap swap IN OUT.vtk)
MSG
