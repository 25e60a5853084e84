#!/usr/bin/env bash
# Reading and writing throughput per format and size: meshswap's readers and writers against
# gmsh's own on the same files, in one run. Prints one markdown table.
#
#   bench/io_throughput.sh BUILD_DIR OUT_DIR [POINTS...]
#
# BUILD_DIR  a build tree holding client/meshswap, meshswap-read-phases, meshswap-gmsh-io-times
# OUT_DIR    where the meshes go (made if missing; a 10^7-tet set takes ~3 GB)
# POINTS     grid sizes, `generate random-cube --layout grid --points N` (default 1700 170000:
#            ~10^4 and ~10^6 tets; 1700000 gives ~10^7)
#
# Each size's grid is written by meshswap in every format (msh41, msh41-binary, msh22, vtk,
# vtu, mesh). Columns, in MB of the file per second of wall time (the file in the page cache):
#   ours read     meshswap-read-phases' bytes + parse + gmsh: the file into memory and parsed
#                 (.msh 2.2 and .mesh by gmsh, through our plugin, after our structure check)
#   ours checked  ... + mesh data + checks: what `meshswap` has read when its swap starts
#   gmsh read     meshswap-gmsh-io-times: gmsh::open, the mesh in gmsh's memory
#   ours write    meshswap-read-phases' write: the writer itself
#   ours checked write  ... + validate: with the validation every write makes first
#   gmsh write    gmsh::write of the mesh gmsh read from the msh41-binary file
# "-" where gmsh reads or writes no such file (.vtu; .vtk of version 5.1, which we write).
set -euo pipefail

if [[ $# -lt 2 ]]; then
  echo "usage: $0 BUILD_DIR OUT_DIR [POINTS...]" >&2
  exit 2
fi
bin=$(cd "$1" && pwd)/client
mkdir -p "$2"
out=$(cd "$2" && pwd)
shift 2
sizes=("$@")
[[ ${#sizes[@]} -gt 0 ]] || sizes=(1700 170000)
formats=(msh41 msh41-binary msh22 vtk vtu mesh)
ext() { case $1 in msh*) echo msh ;; *) echo "$1" ;; esac; }

# phase_time OUTPUT NAME...: the summed wall seconds of the named phases.
phase_time() {
  local text=$1 sum=0 name t
  shift
  for name in "$@"; do
    t=$(awk -v n="$name" '$0 ~ "^"n" " { for (i = 1; i <= NF; ++i) if ($(i + 1) == "s" && $(i + 2) == "wall") { print $i; exit } }' <<<"$text")
    sum=$(awk -v a="$sum" -v b="${t:-0}" 'BEGIN { print a + b }')
  done
  echo "$sum"
}
rate() { awk -v b="$1" -v s="$2" 'BEGIN { if (s > 0) printf "%.0f", b / s / 1e6; else print "-" }'; }

echo "| tets | format | MB | ours read | ours checked | gmsh read | ours write | ours checked write | gmsh write |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|---:|"
for points in "${sizes[@]}"; do
  grid=$out/grid-$points.msh
  [[ -f $grid ]] || "$bin/meshswap" generate random-cube "$grid" --points "$points" --layout grid >/dev/null
  tets=$("$bin/meshswap" stats "$grid" | sed -nE '1s/.* ([0-9]+) tetrahedra.*/\1/p')
  declare -A written=()
  for f in "${formats[@]}"; do
    written[$f]=$("$bin/meshswap-read-phases" "$grid" "$out/grid-$points-$f.$(ext "$f")" "$f")
  done
  for f in "${formats[@]}"; do
    file=$out/grid-$points-$f.$(ext "$f")
    bytes=$(stat -c %s "$file")
    read=$("$bin/meshswap-read-phases" "$file")
    ours_read=$(rate "$bytes" "$(phase_time "$read" bytes parse gmsh)")
    ours_checked=$(rate "$bytes" "$(phase_time "$read" bytes parse gmsh "mesh data" checks)")
    write_s=$(phase_time "${written[$f]}" write) validate_s=$(phase_time "${written[$f]}" validate)
    ours_write=$(rate "$bytes" "$write_s")
    ours_checked_write=$(rate "$bytes" "$(awk -v w="$write_s" -v v="$validate_s" 'BEGIN { print w + v }')")
    gmsh_read=- gmsh_write=-
    if g=$("$bin/meshswap-gmsh-io-times" "$file" 2>/dev/null); then gmsh_read=$(rate "$bytes" "$(phase_time "$g" read)"); fi
    if [[ $f != vtu ]]; then
      g=$("$bin/meshswap-gmsh-io-times" "$out/grid-$points-msh41-binary.msh" "$out/gmsh-$points-$f.$(ext "$f")" "$f")
      gmsh_write=$(rate "$(stat -c %s "$out/gmsh-$points-$f.$(ext "$f")")" "$(phase_time "$g" write)")
    fi
    echo "| $tets | $f | $(awk -v b="$bytes" 'BEGIN { printf "%.1f", b / 1e6 }') | $ours_read | $ours_checked | $gmsh_read | $ours_write | $ours_checked_write | $gmsh_write |"
  done
done
