#!/usr/bin/env bash
# sets up, builds (Release) and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --with-slurm
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
