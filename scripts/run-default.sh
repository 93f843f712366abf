#!/usr/bin/env bash
# README command (1): install what is missing, build (Release), and run the main job on the
# embedded default case (the paper's 45 bar / 1200 rpm / 50 °C stop): the whole chain
# `brake-judder run` — mesh -> judder without T-M -> thermo-mechanical FE -> judder with T-M ->
# compare -> report. Results go to ./results/default (or the folder given as first argument);
# re-running reuses the stages whose inputs did not change.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh brake-judder
out="${1:-results/default}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
build/bin/brake-judder run --output "$out"
echo "report: $out/report/report.md (summary.json, mesh/, thermal/, judder/, compare/)"
