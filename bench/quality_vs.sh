#!/usr/bin/env bash
# Quality side by side: meshswap, Stellar 1.0 (swaps only) and TetGen (flips only) on
# Rand1, Rand2 and gmsh meshes of four CAD shapes (bench/cad/*.geo), every output judged
# by one checker, `meshswap stats --json`. Prints one markdown table.
#
#   bench/quality_vs.sh BUILD_DIR OUT_DIR DATA_DIR
#
# BUILD_DIR  a build tree holding client/meshswap (e.g. build/release)
# OUT_DIR    where the meshes, the outputs and the logs go (made if missing)
# DATA_DIR   the folder holding rand1.vtk and rand2.vtk (skipped, with a message, if absent)
#
# Environment:
#   MESHSWAP_OPTS  extra options for `meshswap swap` (word-split), e.g. "--max-edge-ring 16"
#   STELLAR        Stellar's binary; without it Stellar is skipped. To build it (C, BSD
#                  licence; Bryan Klingner's Stellar 1.0, from its public release), outside
#                  this repository, in its source folder (the one holding src/):
#                    cc -O3 -DLINUX -DSELF_CHECK -fno-strict-aliasing -w -Isrc -DNOMAIN \
#                       -c -o Starbase.o src/Starbase.c
#                    cc -O3 -DLINUX -DSELF_CHECK -fno-strict-aliasing -w -Isrc \
#                       -o Stellar src/Stellar.c Starbase.o -lm
#                  then STELLAR=$PWD/Stellar. It runs with bench/stellar-swaps-only.cfg.
#   TETGEN         TetGen's binary (default: tetgen on the PATH; Debian package tetgen)
#   GMSH           gmsh's binary (default: gmsh on the PATH; Debian package gmsh)
#
# Conversions to and from TetGen's .node/.ele (which Stellar reads and writes too) are
# bench/tetgen_files.py's, with Debian's python3 and python3-meshio. Times are the tool's
# run alone (/usr/bin/time -f %e), conversions left out.
set -euo pipefail

if [[ $# -ne 3 ]]; then
  echo "usage: $0 BUILD_DIR OUT_DIR DATA_DIR" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
meshswap=$(cd "$1" && pwd)/client/meshswap
mkdir -p "$2"
out=$(cd "$2" && pwd)
data=$3
py=/usr/bin/python3
convert=("$py" "$here/tetgen_files.py")
stellar=${STELLAR:-}
tetgen=${TETGEN:-$(command -v tetgen || true)}
gmsh=${GMSH:-$(command -v gmsh || true)}
read -r -a meshswap_opts <<< "${MESHSWAP_OPTS:-}"
mkdir -p "$out/logs" "$out/stellar" "$out/tetgen"
rm -f "$out/logs/notes"

[[ -x $meshswap ]] || { echo "no meshswap at $meshswap" >&2; exit 1; }
[[ -n $stellar ]] || echo "STELLAR is not set: Stellar skipped (see this script's header)" >&2
[[ -n $stellar && ! -x $stellar ]] && { echo "STELLAR=$stellar is not executable" >&2; exit 1; }
[[ -n $tetgen ]] || echo "tetgen not found: TetGen skipped (apt-get install tetgen)" >&2

# The inputs: Rand1 and Rand2 as given, the CAD shapes meshed here by gmsh.
inputs=()
for r in rand1 rand2; do
  if [[ -f $data/$r.vtk ]]; then inputs+=("$data/$r.vtk")
  else echo "no $data/$r.vtk: $r skipped" >&2; fi
done
if [[ -n $gmsh ]]; then
  for geo in "$here"/cad/*.geo; do
    name=$(basename "$geo" .geo)
    "$gmsh" -3 -format msh41 "$geo" -o "$out/$name.msh" > "$out/logs/$name-gmsh.log" 2>&1
    inputs+=("$out/$name.msh")
  done
else
  echo "gmsh not found: the CAD meshes skipped" >&2
fi

# row MESH TOOL TIME FILE [INPUT_JSON]: one table row from `meshswap stats --json FILE`,
# and a note when the output's vertices or regions differ from the input's (its stats JSON).
row() {
  local json
  json=$("$meshswap" stats "$4" --json 2>> "$out/logs/stats.log")
  "$py" - "$1" "$2" "$3" "$json" "${5:-}" <<'EOF'
import json, sys
mesh, tool, time, js, ref = sys.argv[1:]
d = json.loads(js); q = d["quality"]
print(f"| {mesh} | {tool} | {time} | {d['cells']:,} | {d['min_angle']:.2f} | "
      f"{d['max_angle']:.2f} | {q['cells_min_below_10']:,} | "
      f"{q['cells_max_above_160']:,} | {q['mean_min_sine']:.3f} |")
if ref:
    r = json.loads(ref)
    if d["vertices"] != r["vertices"]:
        print(f"NOTE {mesh} {tool}: {d['vertices']} vertices, the input {r['vertices']}",
              file=sys.stderr)
    if len(d["regions"]) != len(r["regions"]):
        print(f"NOTE {mesh} {tool}: {len(d['regions'])} regions, the input "
              f"{len(r['regions'])}", file=sys.stderr)
EOF
}

# timed LOG TIMEFILE CMD...: runs CMD with its output in LOG and its time in TIMEFILE.
timed() {
  local log=$1 tf=$2; shift 2
  /usr/bin/time -f %e -o "$tf" "$@" > "$log" 2>&1
}

# through_tetgen_files TOOL KEY CONVERT_OPTS -- CMD...: the input (in, name, input_json of
# the loop below) written as KEY/NAME.node/.ele in OUT, CMD run there on it (it writes
# NAME.1.node/.ele), the result read back as NAME-KEY.vtk and put in the table as TOOL.
through_tetgen_files() {
  local tool=$1 key=$2 opts=$3; shift 4
  local dir=$out/$key
  # shellcheck disable=SC2086
  "${convert[@]}" to-tetgen "$in" "$dir/$name" $opts
  rm -f "$dir/$name".1.*
  if (cd "$dir" && timed "$out/logs/$name-$key.log" "$out/logs/$name-$key.time" "$@"); then
    "${convert[@]}" from-tetgen "$dir/$name.1" "$out/$name-$key.vtk"
    rows+=("$(row "$name" "$tool" "$(cat "$out/logs/$name-$key.time")" "$out/$name-$key.vtk" "$input_json" \
      2>> "$out/logs/notes")")
  else rows+=("| $name | $tool | failed (logs/$name-$key.log) | | | | | | |"); fi
}

rows=()
for in in "${inputs[@]}"; do
  name=$(basename "${in%.*}")
  input_json=$("$meshswap" stats "$in" --json 2> /dev/null)
  rows+=("$(row "$name" input "—" "$in")")

  # meshswap: Delaunay, then max-min sine, boundary mutable.
  res=$out/$name-meshswap.vtk
  if timed "$out/logs/$name-meshswap.log" "$out/logs/$name-meshswap.time" \
      "$meshswap" swap "$in" "$res" --criterion delaunay,max-min-sine --boundary-mutable \
      "${meshswap_opts[@]}"; then
    rows+=("$(row "$name" meshswap "$(cat "$out/logs/$name-meshswap.time")" "$res" "$input_json" \
      2>> "$out/logs/notes")")
  else rows+=("| $name | meshswap | failed (logs/$name-meshswap.log) | | | | | | |"); fi

  # Stellar, swaps only.
  if [[ -n $stellar ]]; then
    through_tetgen_files "Stellar swaps" stellar "" -- "$stellar" -s "$here/stellar-swaps-only.cfg" "$name"
  fi
  # TetGen: reconstruct (-r) NAME.node/.ele/.face (boundary and interface facets kept, -Y),
  # no Steiner points (-S0), flips only (-O9/1).
  if [[ -n $tetgen ]]; then
    through_tetgen_files "TetGen -rqYS0O9/1" tetgen --faces -- "$tetgen" -rqYS0O9/1 "$name.ele"
  fi
done

echo "| mesh | tool | time s | tets | min dihedral | max dihedral | <10° | >160° | mean min sine |"
echo "|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
[[ -s $out/logs/notes ]] && { echo; sed 's/^NOTE /- /' "$out/logs/notes"; }
rm -f "$out/logs/notes"
