#!/usr/bin/env bash
# Installs the build BUILD into WORK/prefix, builds the outside project consumer/ against it
# and runs it: the 2D swap on the consumer's own mesh arrays, and a client of the installed
# meshswap-server through the installed glue (its counts checked against `meshswap stats`).
# With --python, also the installed Python package.
#   run_consumer.sh BUILD WORK [--python]
set -euo pipefail
build=$1 work=$2 python=${3:-} here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cmake -S "$here/consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/own_mesh_delaunay"

bin=$work/prefix/bin
"$bin/meshswap" generate random-cube "$work/cube.msh" --points 200 --seed 1 >/dev/null
"$bin/meshswap-server" --listen "unix:$work/server.sock" &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 100); do [ -S "$work/server.sock" ] && break; sleep 0.1; done
counts=$("$work/build/glue_client" "unix:$work/server.sock" "$work/cube.msh")
echo "glue_client: $counts"
stats=$("$bin/meshswap" stats "$work/cube.msh" 2>/dev/null | head -1)
vertices=$(sed -E 's/.* ([0-9]+) vertices.*/\1/' <<<"$stats")
tets=$(sed -E 's/.* ([0-9]+) tetrahedra.*/\1/' <<<"$stats")
[ "$counts" = "vertices $vertices tetrahedra $tets" ] || { echo "meshswap stats says: $stats" >&2; exit 1; }

# The installed programs find gmsh's plugin: a shape meshed by gmsh, and a .msh 2.2 file (gmsh
# reads those) read by the program and by the server, with the same counts.
"$bin/meshswap" generate hole "$work/hole.msh" >/dev/null
"$bin/meshswap" swap "$work/cube.msh" "$work/cube22.msh" --format msh22 >/dev/null
stats22=$("$bin/meshswap" stats "$work/cube22.msh" 2>/dev/null | head -1)
counts22=$("$work/build/glue_client" "unix:$work/server.sock" "$work/cube22.msh")
[ "$counts22" = "vertices $(sed -E 's/.* ([0-9]+) vertices.*/\1/' <<<"$stats22") tetrahedra $(sed -E 's/.* ([0-9]+) tetrahedra.*/\1/' <<<"$stats22")" ] ||
  { echo "the installed server read the .msh 2.2 file as: $counts22; meshswap stats: $stats22" >&2; exit 1; }

# The Python package of the installed tree imports and swaps.
if [ "$python" = --python ]; then
  site=$(find "$work/prefix" -path '*dist-packages/meshswap/__init__.py' -printf '%h\n' | head -1)
  [ -n "$site" ] || { echo "no Python package installed under $work/prefix" >&2; exit 1; }
  PYTHONPATH=$(dirname "$site") /usr/bin/python3 -c '
import meshswap
r = meshswap.swap([[0, 0], [1, 0], [1, 1], [0, 1]], [[0, 1, 3], [1, 2, 3]])
print("installed python module:", r.report["swaps"], "swaps", r.cells.tolist())'
fi
