#!/usr/bin/env bash
# Runs every libFuzzer target of a build for SECONDS each, on a copy of the committed seed and
# regression corpora, and reports the executions of each from libFuzzer's final stats.
#
#   tests/fuzz/run.sh BUILD_DIR SECONDS [OUT_DIR]
#
# SECONDS = 0 runs the seed and regression corpora once each, without fuzzing (fast).
# OUT_DIR (default: a new temporary directory) receives corpus/<target>/ (the grown corpus),
# artifacts/<target>/ (this run's crash-*, leak-*, timeout-*, oom-* inputs) and logs/<target>.log; the
# repository is never written. FUZZ_TARGETS="a b" limits the run to those targets; FUZZ_JOBS
# (default 2) runs that many at a time.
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

# One target, its result in $out/results/$t: the line for the table, then any crash files
# and the log's first error lines; the file's first word says ok or not.
run_target() {
  local t=$1 bin=$build/tests/fuzz/$1
  local result_file=$out/results/$t
  if [ ! -x "$bin" ]; then
    echo "not-built $t: not built ($bin)" >"$result_file"
    return
  fi
  local corpus=$out/corpus/$t artifacts=$out/artifacts/$t/ log=$out/logs/$t.log
  rm -rf "$artifacts"  # only this run's findings count
  mkdir -p "$corpus" "$artifacts"
  for src in "$here/corpus/$t" "$here/regressions/$t"; do
    [ -d "$src" ] && cp -n "$src"/* "$corpus"/ 2>/dev/null
  done
  local args=(-rss_limit_mb=2048 -timeout=10 -max_len="$(max_len "$t")" -print_final_stats=1
              -artifact_prefix="$artifacts")
  [ -f "$here/$t.dict" ] && args+=(-dict="$here/$t.dict")
  if [ "$seconds" -eq 0 ]; then
    args+=(-runs=0)
  else
    args+=(-max_total_time="$seconds")
  fi
  "$bin" "${args[@]}" "$corpus" >"$log" 2>&1
  local rc=$?
  local execs rate found result=ok
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  found=$(find "$artifacts" -type f | sort)
  if [ $rc -ne 0 ] || [ -n "$found" ]; then result="FINDING (exit $rc; log $log)"; fi
  {
    printf '%s %-22s %12s %10s  %s\n' "$([ "$result" = ok ] && echo ok || echo finding)" "$t" "${execs:-?}" "${rate:-?}" "$result"
    for f in $found; do echo "  crash file: $f"; done
    if [ "$result" != ok ]; then grep -m 5 -E '^==[0-9]+==ERROR|^SUMMARY|runtime error|fuzz_[a-z_]+: ' "$log" | sed 's/^/  /'; fi
  } >"$result_file"
}

# FUZZ_JOBS targets at a time (default 2: each target is one process on one core), each for
# SECONDS; the table comes in the targets' order once all are done.
mkdir -p "$out/results" "$out/logs"
for t in $targets; do
  while [ "$(jobs -rp | wc -l)" -ge "${FUZZ_JOBS:-2}" ]; do wait -n; done
  run_target "$t" &
done
wait

status=0
printf '%-22s %12s %10s  %s\n' target executions exec/s result
for t in $targets; do
  first=$(head -n 1 "$out/results/$t" | cut -d' ' -f1)
  if [ "$first" = not-built ]; then
    head -n 1 "$out/results/$t" | cut -d' ' -f2- >&2
    status=1
    continue
  fi
  [ "$first" = ok ] || status=1
  head -n 1 "$out/results/$t" | cut -d' ' -f2-
  tail -n +2 "$out/results/$t"
done
echo "output: $out"
exit $status
