#!/usr/bin/env bash
# README command (2): install what is missing, build, run the whole test suite through CTest.
#
#   scripts/test.sh              Release build in build/ (what CI runs)
#   scripts/test.sh --sanitize   the same suite on a build with AddressSanitizer (leaks included)
#                                and UndefinedBehaviorSanitizer, in build-sanitize/ (docs/hardening.md;
#                                several times slower, not part of CI)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ "${1:-}" = "--sanitize" ]; then
  shift
  bash scripts/install-deps.sh
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release -DBRAKE_SANITIZE=ON \
    > build-sanitize-configure.log 2>&1 || { cat build-sanitize-configure.log; exit 1; }
  rm -f build-sanitize-configure.log
  cmake --build build-sanitize -j "$jobs"
  # Every error is fatal; leaks are reported except those inside the MPI/PMIx/hwloc stack that
  # MPI_Init allocates once per process (scripts/lsan.supp names them).
  # MPI's components stay loaded (scripts/nodlclose.c), so that their leaks carry module names;
  # preloading it before libasan needs verify_asan_link_order=0.
  cc -shared -fPIC -O2 -o build-sanitize/libnodlclose.so scripts/nodlclose.c
  export LD_PRELOAD="$PWD/build-sanitize/libnodlclose.so${LD_PRELOAD:+:$LD_PRELOAD}"
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1:verify_asan_link_order=0}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
  export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/scripts/lsan.supp:print_suppressions=0}
  cd build-sanitize
  # The slowest test (the shipped close-loop example, 261 s plain) took 2757 s sanitized on the
  # loaded 2-core machine (docs/hardening.md): 5400 s leaves room, a hang still ends.
  ctest --output-on-failure -j "$jobs" --timeout 5400 "$@"
  exit
fi
bash scripts/build.sh
cd build
ctest --output-on-failure -j "$jobs" --timeout 900 "$@"
