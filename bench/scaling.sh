#!/usr/bin/env bash
# Scaling of the native swap (Delaunay then max-min sine) on random-cube meshes of about
# 10^4 .. 10^7 tets: swap time, time per tet, swaps per second, peak memory of the process.
#   usage: bench/scaling.sh BUILD_DIR OUT_DIR [POINTS...]   (default: 3300 33000 330000 3300000)
set -euo pipefail
build=$1
out=$2
shift 2
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(3300 33000 330000 3300000)
meshswap="$build/client/meshswap"
mkdir -p "$out"
printf '%10s %10s %10s %12s %12s %12s %10s\n' points tets swaps "swap s" "us/tet" "swaps/s" "peak MiB"
for n in "${sizes[@]}"; do
  mesh="$out/cube-$n.msh"
  "$meshswap" generate random-cube "$mesh" --points "$n" --seed 1 >/dev/null
  /usr/bin/time -f '%M' -o "$out/rss-$n.txt" "$meshswap" swap "$mesh" "$out/cube-$n-swapped.msh" \
    --criterion delaunay,max-min-sine --report "$out/cube-$n.json" >/dev/null
  python3 - "$out/cube-$n.json" "$out/rss-$n.txt" "$n" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rss_kib = int(open(sys.argv[2]).read().split()[-1])
tets, s, swaps = r["cells_before"], r["swap_seconds"], r["swaps"]
print(f"{sys.argv[3]:>10} {tets:>10} {swaps:>10} {s:>12.3f} {1e6 * s / tets:>12.2f} {swaps / s:>12.0f} {rss_kib / 1024:>10.0f}")
PY
  rm -f "$mesh" "$out/cube-$n-swapped.msh"
done
