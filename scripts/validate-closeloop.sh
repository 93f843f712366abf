#!/usr/bin/env bash
# The close-loop's validation matrix on discrepant truths (docs/closeloop.md, "Validation"):
# builds, then runs scripts/validate_closeloop.py on build/bin/brake-judder and writes the table
# to validation/closeloop-matrix.md (and the per-case folders under validation/closeloop/).
# Options are passed on: --seeds 11,12,13 --clean-seeds 21,22,23,24,25 --only REGEX --jobs N.
# The full matrix (37 cases) takes ~1.5 h on 2 cores; --seeds 11 --clean-seeds 21,22 ~25 min.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p validation
exec /usr/bin/python3 scripts/validate_closeloop.py build/bin/brake-judder validation/closeloop \
  --markdown validation/closeloop-matrix.md "$@"
