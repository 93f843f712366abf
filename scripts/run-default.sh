#!/usr/bin/env bash
# README command (1): install what is missing, build (Release), and run the whole chain on the
# embedded default case (the paper's disc, 45 bar, 1200 rpm to stop, 50 C, calibrated DTV0):
# mesh -> judder without T-M -> thermal FE -> judder with T-M -> compare -> report.
# Results go to ./results/default (or the folder given as the first argument); the report is
# <folder>/report/report.md. Further arguments go to `brake-judder run` (e.g. --force).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh brake-judder
out="${1:-results/default}"
shift || true
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
build/bin/brake-judder run --output "$out" "$@"
echo "results in $out (report: $out/report/report.md)"
