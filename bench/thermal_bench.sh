#!/usr/bin/env bash
# Runs bench_thermal (bench/thermal_bench.cc) one benchmark per process -- its memory counter is
# the process's peak resident set -- and merges the Google Benchmark JSON of every run into one
# file that docs/fe_thermal.md ("Cost per step against the mesh size") quotes. Each entry also
# gets the machine's load average before and after its run (/proc/loadavg: on a shared machine
# the wall times are only meaningful with it), the process's /usr/bin/time figures (elapsed,
# user + system CPU, max RSS of rank 0's process or of mpiexec's children) and the commit.
#
# Usage: bench/thermal_bench.sh [OUT.json] [FILTER...]
#   OUT.json: default docs/data/bench_thermal-<commit>.json; with THERMAL_BENCH_APPEND=1 the
#   entries of an existing OUT.json are kept and the new ones appended.
#   FILTER: Google Benchmark filters, one process each (default: the direct solver up to
#   refinement 2, cg-amg at every size up to refinement 3.25 = 1.09 M dofs, the largest also with
#   rows every 5 steps, the largest on 2 MPI ranks, then BM_DefaultStop). A filter prefixed
#   "mpi2:" runs under `mpiexec -np 2`.
# Long: ~30 min on an idle 2-core machine; run it under `nice`.
set -euo pipefail
cd "$(dirname "$0")/.."
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
out="${1:-docs/data/bench_thermal-$commit.json}"
shift || true
exe=build/bench/bench_thermal
[ -x "$exe" ] || { echo "build bench_thermal first: cmake --build build --target bench_thermal" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ $# -eq 0 ]; then
  set -- "BM_StopStep/refinement_x4:4/cg_amg:0/rows_every:1/" \
         "BM_StopStep/refinement_x4:4/cg_amg:1/rows_every:1/" \
         "BM_StopStep/refinement_x4:6/cg_amg:0/rows_every:1/" \
         "BM_StopStep/refinement_x4:6/cg_amg:1/rows_every:1/" \
         "BM_StopStep/refinement_x4:8/cg_amg:0/rows_every:1/" \
         "BM_StopStep/refinement_x4:8/cg_amg:1/rows_every:1/" \
         "BM_StopStep/refinement_x4:10/cg_amg:0/rows_every:1/" \
         "BM_StopStep/refinement_x4:10/cg_amg:1/rows_every:1/" \
         "BM_StopStep/refinement_x4:13/cg_amg:1/rows_every:1/" \
         "BM_StopStep/refinement_x4:13/cg_amg:1/rows_every:5/" \
         "mpi2:BM_StopStep/refinement_x4:13/cg_amg:1/rows_every:1/" \
         "BM_DefaultStop"
fi
parts=()
tmp=$(mktemp -d)
i=0
for f in "$@"; do
  i=$((i + 1))
  prefix=()
  if [[ "$f" == mpi2:* ]]; then
    f="${f#mpi2:}"
    prefix=(mpiexec -np 2 --oversubscribe)
  fi
  part="$tmp/part$i.json"
  echo "[bench_thermal] $(date -u +%H:%M:%S) load $(cut -d' ' -f1-3 /proc/loadavg): ${prefix[*]} $f" >&2
  cut -d' ' -f1-3 /proc/loadavg > "$tmp/load_before$i.txt"
  /usr/bin/time -v -o "$tmp/time$i.txt" "${prefix[@]}" "$exe" --benchmark_filter="$f" \
    --benchmark_out="$part" --benchmark_out_format=json >&2 || { cat "$tmp/time$i.txt" >&2; exit 1; }
  cut -d' ' -f1-3 /proc/loadavg > "$tmp/load_after$i.txt"
  parts+=("$part")
done
/usr/bin/python3 bench/thermal_bench_merge.py "$out" "$commit" "$tmp" "${parts[@]}"
rm -rf "$tmp"
echo "[bench_thermal] wrote $out" >&2
