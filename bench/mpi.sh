#!/usr/bin/env bash
# meshswap-mpi against the serial run, side by side: each mesh swapped (Delaunay then max-min
# sine) by meshswap-mpi on 1 rank (meshswap swap itself), by meshswap swap --threads 2 (the
# same cells as any P > 1), and by meshswap-mpi on 2 ranks (and 4, oversubscribed, with
# FOUR=1), the ways interleaved RUNS times. Per way: the median swap time (the report's
# swap_seconds), the whole job's median wall and CPU time (user + system of every rank,
# /usr/bin/time around mpirun), each rank's largest peak memory; then the ratios to P = 1,
# and the quality after (tets under 10 and over 160 degrees, mean minimum sine). The P = 2
# output is compared with the threaded run's cells, every run.
#
#   bench/mpi.sh BUILD_DIR OUT_DIR [RUNS]          (RUNS: default 1)
#
# Meshes: random-cube grid of ~10^6 tets (180,000 points), split of ~10^6 (333,000 points);
# DATA_DIR=folder adds Rand2 (rand2.vtk); BIG=1 adds the grid of ~10^7 tets (1,800,000
# points: minutes a run, ~4 GB for P = 1). PARTS=1 adds the way mpi-2-parts: the mesh cut into
# 2 parts first (meshswap-mpi split, not timed), read from its parts and written in parts
# (--split-output) on 2 ranks; its cells are compared with mpi-2's.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: $0 BUILD_DIR OUT_DIR [RUNS]" >&2; exit 2; }
build=$(cd "$1" && pwd)
meshswap=$build/client/meshswap
mpi=$build/mpi/meshswap-mpi
mkdir -p "$2"
out=$(cd "$2" && pwd)
runs=${3:-1}
python=${PYTHON:-/usr/bin/python3}  # Debian's, with numpy and meshio
mpirun=(mpirun --oversubscribe)
if [ "$(id -u)" = 0 ]; then mpirun+=(--allow-run-as-root); fi

# shellcheck source=side_by_side_meshes.sh
source "$(dirname "$0")/side_by_side_meshes.sh"
ways=(mpi-1 threads-2 mpi-2)
if [ "${FOUR:-0}" = 1 ]; then ways+=(mpi-4); fi
if [ "${PARTS:-0}" = 1 ]; then ways+=(mpi-2-parts); fi

# One way's run: the job under /usr/bin/time, each rank under its own (OMPI_COMM_WORLD_RANK).
run_way() {  # way mesh name r
  local way=$1 mesh=$2 name=$3 r=$4 base="$out/$3-$1-$4"
  local plan=(--criterion delaunay,max-min-sine --report "$base.json")
  rm -f "$base".rank*
  case $way in
    threads-2)
      /usr/bin/time -f '%e %U %S %M' -o "$base.time" "$meshswap" swap "$mesh" "$out/$name-$way.msh" "${plan[@]}" \
        --threads 2 >/dev/null 2>&1
      cp "$base.time" "$base.rank0" ;;
    mpi-2-parts)
      /usr/bin/time -f '%e %U %S %M' -o "$base.time" "${mpirun[@]}" -np 2 \
        sh -c '/usr/bin/time -f "%e %U %S %M" -o "$0.rank$OMPI_COMM_WORLD_RANK" "$@"' "$base" \
        "$mpi" swap "$out/$name-in.msh" "$out/$name-$way.msh" "${plan[@]}" --split-output >/dev/null 2>&1 ;;
    mpi-*)
      /usr/bin/time -f '%e %U %S %M' -o "$base.time" "${mpirun[@]}" -np "${way#mpi-}" \
        sh -c '/usr/bin/time -f "%e %U %S %M" -o "$0.rank$OMPI_COMM_WORLD_RANK" "$@"' "$base" \
        "$mpi" swap "$mesh" "$out/$name-$way.msh" "${plan[@]}" >/dev/null 2>&1 ;;
  esac
}

for mesh in "${meshes[@]}"; do
  name=$(basename "${mesh%.*}")
  if [ "${PARTS:-0}" = 1 ]; then "${mpirun[@]}" -np 2 "$mpi" split "$mesh" "$out/$name-in.msh" >/dev/null; fi
  for ((r = 1; r <= runs; r++)); do
    for way in "${ways[@]}"; do run_way "$way" "$mesh" "$name" "$r"; done
  done
  "$python" - "$out" "$name" "$runs" "${ways[@]}" <<'PY'
import glob, json, statistics, sys
import meshio, numpy as np
out, name, runs, ways = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4:]
def tets(file):
    m = meshio.read(file)
    t = np.sort(np.concatenate([c.data for c in m.cells if c.type == "tetra"]), axis=1)
    return t[np.lexsort(t.T[::-1])]
row = {}
for w in ways:
    swap, wall, cpu, peaks = [], [], [], []
    for r in range(1, runs + 1):
        rep = json.load(open(f"{out}/{name}-{w}-{r}.json"))
        e, u, s, m = open(f"{out}/{name}-{w}-{r}.time").read().split()[-4:]
        swap.append(rep["swap_seconds"]); wall.append(float(e)); cpu.append(float(u) + float(s))
        peaks.append([int(open(f).read().split()[-1]) for f in sorted(glob.glob(f"{out}/{name}-{w}-{r}.rank*"))])
    q = rep["quality_after"]
    rank_peaks = [max(p[k] for p in peaks) / 1024 for k in range(len(peaks[0]))]
    row[w] = dict(swap=statistics.median(swap), wall=statistics.median(wall), cpu=statistics.median(cpu),
                  peaks=rank_peaks, tets=rep["cells_before"],
                  q=(q["cells_min_below_10"], q["cells_max_above_160"], q["mean_min_sine"]))
print(f"\n{name}: {row[ways[0]]['tets']} tets, {runs} runs interleaved (medians)")
print(f"{'way':>10} {'swap s':>8} {'wall s':>8} {'CPU s':>8} {'peak MiB per rank':>20} {'<10deg':>7} {'>160deg':>8} {'min sine':>9}")
for w in ways:
    x = row[w]
    peaks = "/".join(f"{p:.0f}" for p in x["peaks"])
    print(f"{w:>10} {x['swap']:>8.2f} {x['wall']:>8.2f} {x['cpu']:>8.2f} {peaks:>20} {x['q'][0]:>7} {x['q'][1]:>8} {x['q'][2]:>9.5f}")
one = row["mpi-1"]
for w in ways[1:]:
    x = row[w]
    print(f"{w}: swap time P=1/{w} {one['swap'] / x['swap']:.2f}, whole run wall {one['wall'] / x['wall']:.2f}, "
          f"largest rank peak / P=1 peak {max(x['peaks']) / one['peaks'][0]:.2f}")
same = np.array_equal(tets(f"{out}/{name}-threads-2.msh"), tets(f"{out}/{name}-mpi-2.msh"))
print(f"mpi-2 cells {'==' if same else 'DIFFER from'} threads-2 cells")
if "mpi-2-parts" in ways:  # the parts' nodes are tagged by vertex number + 1, as mpi-2's file's
    def part_tets(k):
        lines = open(f"{out}/{name}-mpi-2-parts_{k}.msh").read().split("\n")
        at = lines.index("$Elements") + 1 if "$Elements" in lines else None
        if at is None:
            return np.zeros((0, 4), dtype=np.int64)
        blocks, rows = int(lines[at].split()[0]), []
        at += 1
        for _ in range(blocks):
            dim, tag, kind, n = map(int, lines[at].split())
            if kind == 4:
                rows += [list(map(int, l.split()[1:])) for l in lines[at + 1:at + 1 + n]]
            at += 1 + n
        return np.array(rows, dtype=np.int64).reshape(-1, 4) - 1
    t = np.sort(np.concatenate([part_tets(1), part_tets(2)]), axis=1)
    same = np.array_equal(t[np.lexsort(t.T[::-1])], tets(f"{out}/{name}-mpi-2.msh"))
    print(f"mpi-2-parts cells {'==' if same else 'DIFFER from'} mpi-2 cells")
PY
done
