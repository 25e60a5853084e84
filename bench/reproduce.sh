#!/usr/bin/env bash
# The paper's Table VI, Table VII and Figures 5/6, reproduced on this machine, then set
# beside the paper's (README: ./run paper). Writes OUT_DIR/REPORT.md and what it is made of.
#   usage: bench/reproduce.sh BUILD_DIR OUT_DIR DATA_DIR [CALLGRIND_BUILD_DIR]
#   RUNS=N: rounds (default 5); CASES="hole rand1": only these cases (default all four)
#   CALLGRIND_BUILD_DIR (or CALLGRIND_BUILD=DIR): the build of preset callgrind, used only to
#   count instructions for Table VII's cross-check (default: BUILD_DIR/../callgrind)
set -euo pipefail
build=$1
out=$2
data=$3
cg_build=${4:-${CALLGRIND_BUILD:-$build/../callgrind}}
runs=${RUNS:-5}
wanted=" ${CASES:-hole circle rand1 rand2} "
bin="$build/client"
here="$(cd "$(dirname "$0")" && pwd)"
mkdir -p "$out"

python=python3
if ! "$python" -c 'import matplotlib' 2>/dev/null && [ -x /usr/bin/python3 ]; then python=/usr/bin/python3; fi

# The four cases: name, input, criteria, extra options, whether the paper's call pattern runs remote.
"$bin/meshswap" generate hole "$out/hole-poor.msh" >/dev/null
"$bin/meshswap" generate circle "$out/circle-poor.msh" >/dev/null
cases=("hole|$out/hole-poor.msh|delaunay||yes"
       "circle|$out/circle-poor.msh|delaunay||yes"
       "rand1|$data/rand1.vtk|delaunay,max-min-sine|--boundary-mutable|yes"
       "rand2|$data/rand2.vtk|delaunay,max-min-sine|--boundary-mutable|no")

for c in "${cases[@]}"; do
  IFS='|' read -r name in criteria extra single_remote <<<"$c"
  [[ "$wanted" == *" $name "* ]] || continue
  if [ ! -f "$in" ]; then echo "reproduce: $in not found, $name left out" >&2; continue; fi
  echo "== $name: swap, figures" >&2
  # shellcheck disable=SC2086
  "$bin/meshswap" swap "$in" "$out/$name-swapped.msh" --criterion "$criteria" $extra --report "$out/$name.json" >/dev/null
  echo "== $name: every linkage, $runs rounds" >&2
  remote_flag=""
  [ "$single_remote" = yes ] && remote_flag="--single-remote"
  # shellcheck disable=SC2086
  "$bin/meshswap-linkage-times" "$in" --criterion "$criteria" $extra --runs "$runs" $remote_flag \
    --json "$out/$name-times.json" >"$out/$name-times.txt"
done

# Table VII's cross-check: the same swap as Table VII's, under callgrind, once per linkage, with
# the instructions counted inside the swap only (run_in_process: the linkage's set-up and the
# swap; not reading, checking or writing files). Valgrind rounds every floating-point operation
# to nearest, so an ordinary build fails CGAL's start-up check of directed rounding (and its
# interval filters would not be conservative). The callgrind preset's build tells CGAL to assume
# round-to-nearest, and CGAL then widens each interval by one ulp in software. The predicates
# stay right under valgrind but cost more, so that build is for counting instructions only.
# report.py checks that its runs made the trusted runs' swaps. Without valgrind or that build,
# Table VII stands on the counting decorators alone, and callgrind-skipped.txt says why.
callgrind_cross_check() {
  rm -f "$out"/callgrind.* "$out"/callgrind-* "$out"/rand1-callgrind-*
  local why=""
  if ! command -v valgrind >/dev/null || ! command -v callgrind_annotate >/dev/null; then
    why="valgrind (with callgrind_annotate) is not installed"
  elif [ ! -x "$cg_build/client/meshswap" ]; then
    why="no build of preset callgrind at $cg_build (cmake --preset callgrind && cmake --build --preset callgrind --target meshswap)"
  else
    for linkage in glue bypass; do
      echo "== Table VII cross-check: callgrind, $linkage (minutes)" >&2
      if ! callgrind_run "$linkage"; then
        why="callgrind failed on the $linkage run (see callgrind-$linkage.log)"
        rm -f "$out"/callgrind-*.txt
        break
      fi
    done
  fi
  if [ -n "$why" ]; then
    echo "reproduce: no callgrind cross-check: $why" >&2
    echo "$why" >"$out/callgrind-skipped.txt"
  fi
}

# callgrind_run LINKAGE: callgrind-LINKAGE.out (raw), .log (valgrind's), .txt (every function,
# inclusive) and rand1-callgrind-LINKAGE.json (the run's report: its swaps); the mesh is dropped.
callgrind_run() {
  local linkage=$1 rc=0
  valgrind --tool=callgrind --toggle-collect='meshswap::cli::run_in_process*' \
    --callgrind-out-file="$out/callgrind-$linkage.out" \
    "$cg_build/client/meshswap" swap "$data/rand1.vtk" "$out/rand1-callgrind-$linkage.msh" \
    --criterion delaunay,max-min-sine --boundary-mutable --linkage "$linkage" --call-pattern single \
    --report "$out/rand1-callgrind-$linkage.json" >/dev/null 2>"$out/callgrind-$linkage.log" || rc=$?
  rm -f "$out/rand1-callgrind-$linkage.msh"
  [ "$rc" -eq 0 ] || return "$rc"
  callgrind_annotate --inclusive=yes --threshold=100 --auto=no "$out/callgrind-$linkage.out" \
    >"$out/callgrind-$linkage.txt" 2>>"$out/callgrind-$linkage.log"
}

if [ -f "$data/rand1.vtk" ] && [[ "$wanted" == *" rand1 "* ]]; then
  echo "== Table VII: calls per interface method, Rand1, paper's call pattern" >&2
  for linkage in bypass glue; do
    "$bin/meshswap" swap "$data/rand1.vtk" "$out/rand1-$linkage.msh" --criterion delaunay,max-min-sine \
      --boundary-mutable --linkage "$linkage" --call-pattern single --count-calls \
      --report "$out/rand1-calls-$linkage.json" >/dev/null
    rm -f "$out/rand1-$linkage.msh"
  done
  callgrind_cross_check
fi

figure() {  # figure OUT.png NAME...: the reports there are
  local png=$1 reports=()
  shift
  for name in "$@"; do [ -f "$out/$name.json" ] && reports+=("$out/$name.json"); done
  if [ ${#reports[@]} -gt 0 ]; then "$python" "$here/../client/plot_angles.py" "$out/$png" "${reports[@]}"; fi
}
figure figure5.png hole circle
figure figure6.png rand1 rand2
"$python" "$here/report.py" "$out"
echo "Written: $out/REPORT.md" >&2
