#!/usr/bin/env python3
"""Merges the Google Benchmark JSON parts of bench/thermal_bench.sh into one file.

Usage: thermal_bench_merge.py OUT.json COMMIT TMPDIR PART1.json ...
PART<i>.json is the i-th run; TMPDIR holds its load_before<i>.txt, load_after<i>.txt
(/proc/loadavg) and time<i>.txt (/usr/bin/time -v), which are added to each of its entries.
"""
import json, os, re, sys
out, commit, tmp, parts = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
merged = None
if os.environ.get("THERMAL_BENCH_APPEND") == "1" and os.path.exists(out):
    with open(out) as fh:
        merged = json.load(fh)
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
