#!/usr/bin/env bash
# README command (1): install what is missing, build (Release), and run the main job on the
# embedded default case (the paper's 45 bar / 1200 rpm stop, without T-M): the 8-DOF judder model
# with its analysis. Results go to ./results/default (or the folder given as first argument).
#
# The whole chain (`brake-judder run`: mesh -> FE -> judder without/with T-M -> report) is built
# and passes its smoke test on a coarse disc, but on the default paper disc the FE stage still
# stops near the end of the stop (t ~ 6.13 s) with a non-converged pad-contact solve (issues 4/5);
# until that is fixed this command runs the stage that completes on the default case.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh brake-judder
out="${1:-results/default}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
build/bin/brake-judder judder --output "$out/judder"
echo "results in $out/judder (summary.json, timeseries.csv, analysis/)"
