#!/usr/bin/env bash
# sets up, builds (Release) and runs the whole test suite.
# usage: scripts/test.sh [--sanitize]
#   --sanitize: also builds build-sanitize/ with address and undefined-behaviour sanitizers
#   (float-cast-overflow included) and runs the tests labelled sanitize there (not the long
#   climbs, the sweeps or the walks), with the leak suppressions of tests/sanitizer/lsan.supp
set -euo pipefail
cd "$(dirname "$0")/.."
# ffmpeg: so the `render --video` tests run instead of skipping
scripts/setup.sh --with-slurm --with-ffmpeg
# the fast stage first (label unit): a broken unit fails within minutes, before any long physics
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 600 -L unit)
(cd build && ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE unit)
if [[ "${1:-}" == "--sanitize" ]]; then
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DAMOSCLIMB_SANITIZE=address,undefined ${AMOSCLIMB_CMAKE_ARGS:-}
  cmake --build build-sanitize -j "$(nproc)"
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  # label sanitize: everything but the long climbs, the sweeps and their golden copies (a
  # sanitizer build's floating point differs from Release's); the walks too
  (cd build-sanitize && ctest --output-on-failure -j "$(nproc)" --timeout 900 -L sanitize \
    -E "(^|/)Walk\.")
fi
