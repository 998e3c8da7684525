#!/usr/bin/env bash
# the main job: sets up, builds (Release) and runs the paper's climbing sweep
# (9-13 cm x 20 trials) on all cores, then checks it against the baseline.
# usage: scripts/benchmark.sh [OUT_DIR]   (default out/paper_sweep)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
out="${1:-out/paper_sweep}"
SECONDS=0
build/bin/amosclimb sweep experiments/paper_sweep.yaml --out "$out"
echo "wall time of the sweep: ${SECONDS} s"
build/bin/amosclimb check "$out/summary.json" experiments/baselines/paper_sweep.yaml
