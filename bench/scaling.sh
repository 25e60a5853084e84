#!/usr/bin/env bash
# Scaling of the native swap (Delaunay then max-min sine) on random-cube meshes of about
# 10^4 .. 10^7 tets: the tets before and after (split layout: Delaunay makes ~6.5 per point,
# the generator ~3), each step's seconds, swap time per tet before, swaps per second, and the
# peak memory of the whole `meshswap swap` process (reading and writing the file included).
#   usage: [LAYOUT=split|grid] [BLOCK_FACES=N] bench/scaling.sh BUILD_DIR OUT_DIR [POINTS...]
#          (default: split, 3300 33000 330000 3300000)
# LAYOUT is random-cube's --layout. split's meshes need more swaps per tet the larger they
# are; grid's (POINTS is then about the vertex count, ~6 tets each) need a bounded number.
# BLOCK_FACES is the swap's --block-faces (0: worst first over the whole mesh at any size).
set -euo pipefail
build=$1
out=$2
shift 2
sizes=("$@")
[ ${#sizes[@]} -eq 0 ] && sizes=(3300 33000 330000 3300000)
layout=${LAYOUT:-split}
blocks=()
[ -n "${BLOCK_FACES:-}" ] && blocks=(--block-faces "$BLOCK_FACES")
meshswap="$build/client/meshswap"
mkdir -p "$out"
echo "layout: $layout, block faces: ${BLOCK_FACES:-default}"
printf '%10s %10s %10s %10s %10s %10s %10s %10s %10s %10s\n' points tets "tets after" swaps "Delaunay s" \
  "sine s" "swap s" "us/tet" "swaps/s" "peak MiB"
for n in "${sizes[@]}"; do
  mesh="$out/cube-$n.msh"
  "$meshswap" generate random-cube "$mesh" --points "$n" --seed 1 --layout "$layout" >/dev/null
  /usr/bin/time -f '%M' -o "$out/rss-$n.txt" "$meshswap" swap "$mesh" "$out/cube-$n-swapped.msh" \
    --criterion delaunay,max-min-sine "${blocks[@]}" --report "$out/cube-$n.json" >/dev/null
  python3 - "$out/cube-$n.json" "$out/rss-$n.txt" "$n" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
rss_kib = int(open(sys.argv[2]).read().split()[-1])
tets, s, swaps = r["cells_before"], r["swap_seconds"], r["swaps"]
steps = [st.get("seconds", float("nan")) for st in r["steps"]]
print(f"{sys.argv[3]:>10} {tets:>10} {r['cells_after']:>10} {swaps:>10} {steps[0]:>10.2f} {steps[1]:>10.2f} {s:>10.2f} "
      f"{1e6 * s / tets:>10.2f} {swaps / s:>10.0f} {rss_kib / 1024:>10.0f}")
PY
  rm -f "$mesh" "$out/cube-$n-swapped.msh"
done
