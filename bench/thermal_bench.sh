#!/usr/bin/env bash
# Runs bench_thermal (bench/thermal_bench.cc) one benchmark per process -- its memory counter is
# the process's peak resident set -- and merges the Google Benchmark JSON of every run into one
# file (docs/fe_thermal.md, "Large meshes" quotes it).
#
# Usage: bench/thermal_bench.sh [OUT.json] [FILTER...]
#   FILTER: Google Benchmark filters, one process each (default: every BM_StopStep size, serial,
#   then the largest size on 2 MPI ranks, then BM_DefaultStop). A filter prefixed "mpi2:" runs
#   under `mpiexec -np 2`.
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-build/bench/thermal_bench.json}"
shift || true
exe=build/bench/bench_thermal
[ -x "$exe" ] || { echo "build bench_thermal first: cmake --build build --target bench_thermal" >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ $# -eq 0 ]; then
  set -- "BM_StopStep/refinement_x2:2/cg_amg:0/" "BM_StopStep/refinement_x2:2/cg_amg:1/" \
         "BM_StopStep/refinement_x2:3/cg_amg:1/" "BM_StopStep/refinement_x2:4/cg_amg:1/" \
         "BM_StopStep/refinement_x2:6/cg_amg:1/" "mpi2:BM_StopStep/refinement_x2:6/cg_amg:1/" \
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
  echo "[bench_thermal] ${prefix[*]} $f" >&2
  /usr/bin/time -v "${prefix[@]}" "$exe" --benchmark_filter="$f" --benchmark_out="$part" \
    --benchmark_out_format=json 2> "$tmp/time$i.txt" >&2 || { cat "$tmp/time$i.txt" >&2; exit 1; }
  parts+=("$part")
done
/usr/bin/python3 - "$out" "${parts[@]}" <<'EOF'
import json, os, sys
out, parts = sys.argv[1], sys.argv[2:]
merged = None
for p in parts:
    with open(p) as fh:
        j = json.load(fh)
    if merged is None:
        merged = j
    else:
        merged["benchmarks"] += j["benchmarks"]
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
with open(out + ".tmp", "w") as fh:
    json.dump(merged, fh, indent=1)
os.replace(out + ".tmp", out)
for b in merged["benchmarks"]:
    keys = ["dofs", "mpi_ranks", "s_per_step", "heat_s_per_step", "mechanics_s_per_step",
            "cg_iterations_per_mechanics_solve", "setup_s", "peak_memory_MB", "wall_s", "cpu_s"]
    print(b["name"], {k: round(b[k], 4) for k in keys if k in b})
EOF
rm -rf "$tmp"
