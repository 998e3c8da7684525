#!/usr/bin/env bash
# scripts/slurm-sweep.sh end to end on a one-node cluster brought up for this test: a 2-task
# array merges to the local summary byte for byte; a failed task is named, and rerunning only
# it completes the sweep. skips (exit 77) when slurm or munge is not installed.
# usage: tests/slurm/slurm_test.sh AMOSCLIMB_BINARY
set -euo pipefail

amosclimb=$(realpath "${1:?usage: slurm_test.sh AMOSCLIMB_BINARY}")
repo=$(cd "$(dirname "$0")/../.." && pwd)

skip() { echo "SKIP: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
now() { date +%s.%N; }
seconds_since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.2f", b - a }'; }

for cmd in slurmctld slurmd munged munge unmunge sbatch squeue scancel scontrol sinfo setpriv; do
  command -v "$cmd" >/dev/null ||
    skip "$cmd is not installed (scripts/setup.sh --with-slurm installs slurmctld slurmd slurm-client munge)"
done
[[ $(id -u) == 0 ]] || skip "needs root to start munged and slurmd"

# two free ports, away from a cluster that may already use the default 6817/6818
port_busy() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
port=$((20000 + RANDOM % 20000))
while port_busy "$port" || port_busy $((port + 1)); do port=$((port + 2)); done

tmp=$(mktemp -d /tmp/amosclimb_slurm_test.XXXXXX)
cluster="$tmp/cluster"
cleanup() {
  local rc=$?
  "$repo/scripts/slurm-cluster.sh" down --dir "$cluster" || true
  if ((rc != 0 && rc != 77)); then
    for log in "$cluster"/log/*.log "$tmp"/array*/logs/*.log; do
      [[ -f $log ]] && { echo "--- $log"; tail -n 20 "$log"; }
    done
  fi
  rm -rf "$tmp"
}
trap cleanup EXIT
for v in SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX SLURM_JOB_ID; do
  unset "$v"
done

# four short trials: two heights, two trials each
cat >"$tmp/small.yaml" <<EOF
name: small
scenario: $repo/scenarios/step_13cm.yaml
heights: [0.09, 0.13]
trials: 2
seed: 7
randomize:
  start_distance_m: 0.02
  cpg_phase: true
set: ["duration=3"]
EOF

start=$(now)
"$amosclimb" sweep "$tmp/small.yaml" --out "$tmp/local" --jobs 2 --quiet >/dev/null 2>"$tmp/local.err" ||
  fail "the local sweep failed: $(cat "$tmp/local.err")"
local_s=$(seconds_since "$start")

start=$(now)
exports=$("$repo/scripts/slurm-cluster.sh" up --dir "$cluster" --ctld-port "$port" --slurmd-port $((port + 1))) ||
  fail "the cluster did not come up"
eval "$exports"
up_s=$(seconds_since "$start")
export SLURM_CONF AMOSCLIMB="$amosclimb"
echo "ok: cluster up in $up_s s (ports $port/$((port + 1)))"

# the whole sweep as a 2-task array
start=$(now)
"$repo/scripts/slurm-sweep.sh" "$tmp/small.yaml" --tasks 2 --out "$tmp/array" --time=5 >/dev/null ||
  fail "slurm-sweep.sh failed on a healthy cluster"
array_s=$(seconds_since "$start")
cmp "$tmp/array/summary.json" "$tmp/local/summary.json" || fail "the merged summary differs from the local one"
echo "ok: 2-task array merged to the local summary ($array_s s; locally with --jobs 2: $local_s s)"

# task 1 cannot write its output directory: named, nothing merged
mkdir -p "$tmp/array_broken"
touch "$tmp/array_broken/task_1"
set +e
message=$("$repo/scripts/slurm-sweep.sh" "$tmp/small.yaml" --tasks 2 --out "$tmp/array_broken" --time=5 2>&1)
rc=$?
set -e
((rc != 0)) || fail "slurm-sweep.sh exited 0 although task 1 failed"
grep -q "failed tasks: 1 " <<<"$message" || fail "task 1 not named as failed: $message"
grep -q -- "--only 1" <<<"$message" || fail "no rerun command with --only 1: $message"
grep -q "task 0 failed" <<<"$message" && fail "task 0 named as failed: $message"
[[ ! -e $tmp/array_broken/summary.json ]] || fail "a partial sweep was merged"
echo "ok: failed task 1 named (exit $rc)"

# fixed, then only task 1 rerun: the sweep completes
rm "$tmp/array_broken/task_1"
start=$(now)
"$repo/scripts/slurm-sweep.sh" "$tmp/small.yaml" --tasks 2 --out "$tmp/array_broken" --only 1 --time=5 >/dev/null ||
  fail "the rerun of task 1 failed"
rerun_s=$(seconds_since "$start")
cmp "$tmp/array_broken/summary.json" "$tmp/local/summary.json" || fail "the completed summary differs from the local one"
echo "ok: rerun of task 1 alone completed the sweep ($rerun_s s)"

echo "timings: cluster up $up_s s, 2-task array $array_s s, local --jobs 2 $local_s s, rerun of one task $rerun_s s"
