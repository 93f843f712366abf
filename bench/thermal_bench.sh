#!/usr/bin/env bash
# Runs bench_thermal (bench/thermal_bench.cc) one benchmark per process -- its memory counter is
# the process's peak resident set -- and merges the Google Benchmark JSON of every run into one
# file that docs/fe_thermal.md ("Cost per step against the mesh size") quotes. Each entry also
# gets the machine's load average before and after its run (/proc/loadavg: on a shared machine
# the wall times are only meaningful with it), the process's /usr/bin/time figures (elapsed,
# user + system CPU, max RSS of rank 0's process or of mpiexec's children) and the commit.
#
# Usage: bench/thermal_bench.sh [OUT.json] [FILTER...]
#   OUT.json: default docs/data/bench_thermal-<commit>.json.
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
/usr/bin/python3 - "$out" "$commit" "$tmp" "${parts[@]}" <<'PY'
import json, os, re, sys
out, commit, tmp, parts = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
merged = None
for i, p in enumerate(parts, start=1):
    with open(p) as fh:
        j = json.load(fh)
    time_txt = open(os.path.join(tmp, f"time{i}.txt")).read()
    def field(pattern):
        m = re.search(pattern, time_txt)
        return m.group(1) if m else None
    elapsed = field(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)")
    secs = 0.0
    for part in elapsed.split(":"):
        secs = secs * 60 + float(part)
    extra = {
        "load_before": [float(x) for x in open(os.path.join(tmp, f"load_before{i}.txt")).read().split()],
        "load_after": [float(x) for x in open(os.path.join(tmp, f"load_after{i}.txt")).read().split()],
        "process_elapsed_s": secs,
        "process_cpu_s": float(field(r"User time \(seconds\): (\S+)")) +
                         float(field(r"System time \(seconds\): (\S+)")),
        "process_max_rss_MB": float(field(r"Maximum resident set size \(kbytes\): (\S+)")) / 1024,
        "commit": commit,
    }
    for b in j["benchmarks"]:
        b.update(extra)
    if merged is None:
        merged = j
        merged["context"].pop("caches", None)  # keep the file small
    else:
        merged["benchmarks"] += j["benchmarks"]
os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
with open(out + ".tmp", "w") as fh:
    json.dump(merged, fh, indent=1)
os.replace(out + ".tmp", out)
for b in merged["benchmarks"]:
    keys = ["dofs", "mpi_ranks", "s_per_step", "cpu_s_per_step", "mechanics_s_per_step",
            "cg_iterations_per_mechanics_solve", "setup_s", "peak_memory_MB", "wall_s", "cpu_s",
            "paraview_MB_per_output", "load_before"]
    print(b["name"], {k: (round(b[k], 4) if isinstance(b[k], float) else b[k]) for k in keys if k in b})
PY
rm -rf "$tmp"
echo "[bench_thermal] wrote $out" >&2
