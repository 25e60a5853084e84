#!/usr/bin/env bash
# Runs every libFuzzer target of a build for SECONDS each, on a copy of the committed seed and
# regression corpora, and reports the executions of each from libFuzzer's final stats.
#
#   tests/fuzz/run.sh BUILD_DIR SECONDS [OUT_DIR]
#
# SECONDS = 0 runs the seed and regression corpora once each, without fuzzing (fast).
# OUT_DIR (default: a new temporary directory) receives corpus/<target>/ (the grown corpus),
# artifacts/<target>/ (this run's crash-*, leak-*, timeout-*, oom-* inputs) and logs/<target>.log; the
# repository is never written. FUZZ_TARGETS="a b" limits the run to those targets.
# Exit status: 0 when no target found anything, 1 on a finding (each crash file is named),
# 2 on a usage error.
set -uo pipefail

usage() { echo "usage: $0 BUILD_DIR SECONDS [OUT_DIR]" >&2; exit 2; }
[ $# -ge 2 ] && [ $# -le 3 ] || usage
build=$1
seconds=$2
[[ $seconds =~ ^[0-9]+$ ]] || usage
here=$(cd "$(dirname "$0")" && pwd)
out=${3:-$(mktemp -d "${TMPDIR:-/tmp}/meshswap-fuzz.XXXXXX")}
mkdir -p "$out" || exit 2
out=$(cd "$out" && pwd)

all_targets="fuzz_msh_structure fuzz_vtk_structure fuzz_vtu_structure fuzz_medit_structure fuzz_read_mesh fuzz_mesh_checks fuzz_mesh_dispatch fuzz_rpc_wire"
targets=${FUZZ_TARGETS:-$all_targets}

# Largest input per target: the structure checks take small files; the whole reader takes
# smaller ones still (gmsh's time grows with the file, and a mesh of a few cells reaches every
# check); fuzz_mesh_dispatch's seed call sequences fit in 1 KiB of its encoding, while the rpc.capnp frames of fuzz_rpc_wire are verbose (its longest seed is 3.8 KiB).
max_len() {
  case $1 in
    fuzz_mesh_checks|fuzz_mesh_dispatch) echo 1024 ;;
    fuzz_read_mesh) echo 2048 ;;
    fuzz_rpc_wire) echo 4096 ;;
    *) echo 8192 ;;
  esac
}

# alloc_dealloc_mismatch=0: gmsh 4.8 frees with delete what it allocated with new[]
# (ClosureGen::getFaceClosurePrism, reached by getElementProperties for prism types).
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:halt_on_error=1:alloc_dealloc_mismatch=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
if [ -z "${LSAN_OPTIONS:-}" ] && [ -f "$here/lsan.supp" ]; then
  export LSAN_OPTIONS=suppressions=$here/lsan.supp:print_suppressions=0
fi

status=0
printf '%-22s %12s %10s  %s\n' target executions exec/s result
for t in $targets; do
  bin=$build/tests/fuzz/$t
  if [ ! -x "$bin" ]; then
    echo "$t: not built ($bin)" >&2
    status=1
    continue
  fi
  corpus=$out/corpus/$t
  artifacts=$out/artifacts/$t/
  log=$out/logs/$t.log
  rm -rf "$artifacts"  # only this run's findings count
  mkdir -p "$corpus" "$artifacts" "$out/logs"
  for src in "$here/corpus/$t" "$here/regressions/$t"; do
    [ -d "$src" ] && cp -n "$src"/* "$corpus"/ 2>/dev/null
  done
  args=(-rss_limit_mb=2048 -timeout=10 -max_len="$(max_len "$t")" -print_final_stats=1
        -artifact_prefix="$artifacts")
  [ -f "$here/$t.dict" ] && args+=(-dict="$here/$t.dict")
  if [ "$seconds" -eq 0 ]; then
    args+=(-runs=0)
  else
    args+=(-max_total_time="$seconds")
  fi
  "$bin" "${args[@]}" "$corpus" >"$log" 2>&1
  rc=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  found=$(find "$artifacts" -type f | sort)
  result=ok
  if [ $rc -ne 0 ] || [ -n "$found" ]; then
    result="FINDING (exit $rc; log $log)"
    status=1
  fi
  printf '%-22s %12s %10s  %s\n' "$t" "${execs:-?}" "${rate:-?}" "$result"
  for f in $found; do echo "  crash file: $f"; done
  if [ "$result" != ok ]; then grep -m 5 -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|fuzz_[a-z_]+: ' "$log" | sed 's/^/  /'; fi
done
echo "output: $out"
exit $status
