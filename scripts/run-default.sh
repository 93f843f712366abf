#!/usr/bin/env bash
# README command (1): install what is missing, build (Release), and run the main job on the
# embedded default case (the paper's 45 bar / 1200 rpm stop). Results go to ./results/default
# (or the folder given as the first argument).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh brake-judder
out="${1:-results/default}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
build/bin/brake-judder judder --output "$out/judder"
echo "results in $out"
