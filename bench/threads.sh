#!/usr/bin/env bash
# The parallel swap against the serial kernel, side by side: each mesh swapped (Delaunay then
# max-min sine) without --threads (the serial kernel, the whole mesh at once), with
# --threads 1 and with --threads 2, the three runs interleaved RUNS times. Per way: the median
# swap time (the report's swap_seconds), the whole process's median wall and CPU time (user +
# system, /usr/bin/time) and its largest peak memory; then the ratios, and the quality after
# (tets under 10 and over 160 degrees, mean minimum sine). The --threads 1 and --threads 2
# outputs are compared byte for byte on every run.
#
#   bench/threads.sh BUILD_DIR OUT_DIR [RUNS]          (RUNS: default 3)
#
# Meshes: random-cube grid of ~10^6 tets (180,000 points) and split of ~10^6 (333,000
# points); DATA_DIR=folder adds Rand2 (rand2.vtk); BIG=1 adds the grid of ~10^7 tets
# (1,800,000 points: minutes a run, ~4 GB).
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BUILD_DIR OUT_DIR [RUNS]" >&2; exit 2; }
meshswap=$(cd "$1" && pwd)/client/meshswap
mkdir -p "$2"
out=$(cd "$2" && pwd)
runs=${3:-3}

# shellcheck source=side_by_side_meshes.sh
source "$(dirname "$0")/side_by_side_meshes.sh"

ways=("serial" "threads-1" "threads-2")
options_of() {
  case $1 in
    serial) echo "" ;;
    threads-1) echo "--threads 1" ;;
    threads-2) echo "--threads 2" ;;
  esac
}

for mesh in "${meshes[@]}"; do
  name=$(basename "${mesh%.*}")
  for ((r = 1; r <= runs; r++)); do
    for way in "${ways[@]}"; do
      # shellcheck disable=SC2046  # the options are several words
      /usr/bin/time -f '%e %U %S %M' -o "$out/$name-$way-$r.time" "$meshswap" swap "$mesh" "$out/$name-$way.msh" \
        --criterion delaunay,max-min-sine $(options_of "$way") --report "$out/$name-$way-$r.json" >/dev/null 2>&1
    done
    cmp -s "$out/$name-threads-1.msh" "$out/$name-threads-2.msh" || echo "$name run $r: --threads 1 and 2 DIFFER"
  done
  python3 - "$out" "$name" "$runs" <<'PY'
import json, statistics, sys
out, name, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
ways = ["serial", "threads-1", "threads-2"]
row = {}
for w in ways:
    swap, wall, cpu, peak = [], [], [], []
    for r in range(1, runs + 1):
        rep = json.load(open(f"{out}/{name}-{w}-{r}.json"))
        e, u, s, m = open(f"{out}/{name}-{w}-{r}.time").read().split()[-4:]
        swap.append(rep["swap_seconds"]); wall.append(float(e)); cpu.append(float(u) + float(s)); peak.append(int(m))
    q = rep["quality_after"]
    row[w] = dict(swap=statistics.median(swap), wall=statistics.median(wall), cpu=statistics.median(cpu),
                  peak=max(peak) / 1024, tets=rep["cells_before"], q=(q["cells_min_below_10"], q["cells_max_above_160"], q["mean_min_sine"]))
print(f"\n{name}: {row['serial']['tets']} tets, {runs} runs interleaved (medians)")
print(f"{'way':>10} {'swap s':>8} {'wall s':>8} {'CPU s':>8} {'peak MiB':>9} {'<10deg':>7} {'>160deg':>8} {'min sine':>9}")
for w in ways:
    x = row[w]
    print(f"{w:>10} {x['swap']:>8.2f} {x['wall']:>8.2f} {x['cpu']:>8.2f} {x['peak']:>9.0f} {x['q'][0]:>7} {x['q'][1]:>8} {x['q'][2]:>9.5f}")
s, t1, t2 = row["serial"], row["threads-1"], row["threads-2"]
print(f"swap time: threads-1/threads-2 {t1['swap'] / t2['swap']:.2f}, serial/threads-2 {s['swap'] / t2['swap']:.2f}, "
      f"threads-1/serial {t1['swap'] / s['swap']:.2f}")
print(f"whole run: wall serial/threads-2 {s['wall'] / t2['wall']:.2f}, CPU threads-2/serial {t2['cpu'] / s['cpu']:.2f}")
PY
done
