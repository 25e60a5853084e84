#!/usr/bin/env bash
# The paper's Table VI, Table VII and Figures 5/6, reproduced on this machine, then set
# beside the paper's (README: ./run paper). Writes OUT_DIR/REPORT.md and what it is made of.
#   usage: bench/reproduce.sh BUILD_DIR OUT_DIR DATA_DIR
#   RUNS=N: rounds (default 5); CASES="hole rand1": only these cases (default all four)
set -euo pipefail
build=$1
out=$2
data=$3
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

if [ -f "$data/rand1.vtk" ] && [[ "$wanted" == *" rand1 "* ]]; then
  echo "== Table VII: calls per interface method, Rand1, paper's call pattern" >&2
  for linkage in bypass glue; do
    "$bin/meshswap" swap "$data/rand1.vtk" "$out/rand1-$linkage.msh" --criterion delaunay,max-min-sine \
      --boundary-mutable --linkage "$linkage" --call-pattern single --count-calls \
      --report "$out/rand1-calls-$linkage.json" >/dev/null
    rm -f "$out/rand1-$linkage.msh"
  done
  # CGAL's interval filters need the FPU's directed rounding, which valgrind does not emulate;
  # its start-up check then aborts the run. Table VII stands on the counting decorators alone
  # when that happens (REPORT.md says so).
  if command -v valgrind >/dev/null; then
    echo "== Table VII cross-check: callgrind (a few minutes)" >&2
    if valgrind --tool=callgrind --callgrind-out-file="$out/callgrind.out" "$bin/meshswap" swap "$data/rand1.vtk" \
      "$out/rand1-callgrind.msh" --criterion delaunay,max-min-sine --boundary-mutable --linkage glue \
      --call-pattern single >/dev/null 2>"$out/callgrind.log"; then
      callgrind_annotate --inclusive=yes --threshold=100 "$out/callgrind.out" >"$out/callgrind.txt" 2>/dev/null
    else
      echo "reproduce: callgrind failed (see callgrind.log): no cross-check" >&2
    fi
    rm -f "$out/rand1-callgrind.msh"
  fi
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
