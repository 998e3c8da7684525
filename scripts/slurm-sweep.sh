#!/usr/bin/env bash
# runs an experiment as one slurm job array, waits for it, checks every task and merges them.
# usage: scripts/slurm-sweep.sh EXPERIMENT.yaml --tasks N [--out DIR] [--only K,L,...]
#                               [--poll SECONDS] [sbatch options...]
#
# task K runs share K of N (`amosclimb sweep --shard K/N --resume`) into DIR/task_K; any
# other argument is passed to sbatch before the job script (e.g. --partition=p --time=60
# --cpus-per-task=8; a task runs as many trials at once as it has cpus). when every task
# has its summary and all its trial records, the tasks are merged into DIR/summary.json.
# if some failed, it names them and exits 1; `--only K,L` resubmits just those, and the
# trials they already recorded are kept. the binary is $AMOSCLIMB, else build/bin/amosclimb.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)

say() { echo "slurm-sweep: $*" >&2; }
die() { say "error: $*"; exit 2; }
usage() { sed -n '2,4p' "$0" | sed 's/^# //' >&2; exit 2; }

experiment="" tasks="" out="" only="" poll=0.5
sbatch_opts=()
while (($#)); do
  case "$1" in
    --tasks) tasks=${2:-}; shift 2 || usage ;;
    --tasks=*) tasks=${1#*=}; shift ;;
    --out) out=${2:-}; shift 2 || usage ;;
    --out=*) out=${1#*=}; shift ;;
    --only) only=${2:-}; shift 2 || usage ;;
    --only=*) only=${1#*=}; shift ;;
    --poll) poll=${2:-}; shift 2 || usage ;;
    -h | --help) usage ;;
    *)
      # the first plain argument is the experiment; everything else belongs to sbatch
      if [[ -z $experiment && $1 != -* ]]; then experiment=$1; else sbatch_opts+=("$1"); fi
      shift ;;
  esac
done
[[ -n $experiment && -n $tasks ]] || usage
[[ $tasks =~ ^[1-9][0-9]*$ ]] || die "--tasks $tasks: expected a positive integer"
[[ -f $experiment ]] || die "$experiment: cannot open the experiment file"
command -v sbatch >/dev/null && command -v squeue >/dev/null || die "sbatch/squeue not found (slurm-client)"

amosclimb=${AMOSCLIMB:-$repo/build/bin/amosclimb}
[[ -x $amosclimb ]] || amosclimb=$(command -v amosclimb) || die "no amosclimb binary (build it or set AMOSCLIMB)"
amosclimb=$(realpath "$amosclimb")
experiment=$(realpath "$experiment")

# the experiment's trial count, as the binary expands it (cells x trials)
total=$("$amosclimb" sweep "$experiment" --count) || die "$experiment: cannot read the experiment"
((total > 0)) || die "$experiment: has no trials"
((tasks <= total)) || die "--tasks $tasks: the experiment has only $total trials"

# trials of share k: indices i < total with i % tasks == k
share() { echo $(((total - $1 + tasks - 1) / tasks)); }

# the tasks to submit: all, or the --only list
array=()
if [[ -n $only ]]; then
  IFS=, read -r -a array <<<"$only"
  for k in "${array[@]}"; do
    [[ $k =~ ^[0-9]+$ ]] && ((k < tasks)) || die "--only $only: task ids must be in 0..$((tasks - 1))"
  done
else
  for ((k = 0; k < tasks; k++)); do array+=("$k"); done
fi
array_spec=$(IFS=,; echo "${array[*]}")
((${#array[@]} == tasks)) && array_spec="0-$((tasks - 1))"

out=${out:-out/$(basename "$experiment" .yaml)}
mkdir -p "$out/logs" "$out/slurm"
out=$(realpath "$out")

# the job script: one share per array task, explicit so a partial rerun keeps its shard
job="$out/slurm/task.sh"
{
  echo "#!/usr/bin/env bash"
  echo "# share \$SLURM_ARRAY_TASK_ID of $tasks of $(basename "$experiment"), written by slurm-sweep.sh"
  printf 'exec %q sweep %q --out %q/task_"$SLURM_ARRAY_TASK_ID" --shard "$SLURM_ARRAY_TASK_ID"/%d' \
    "$amosclimb" "$experiment" "$out" "$tasks"
  echo ' --resume --quiet --jobs "${SLURM_CPUS_PER_TASK:-1}"'
} >"$job"
chmod +x "$job"

# a stale summary must not pass for a finished task, nor a stale merge for a finished sweep
for k in "${array[@]}"; do rm -f "$out/task_$k/summary.json" 2>/dev/null || true; done
rm -f "$out/summary.json" "$out/summary.csv"

started=$(date +%s.%N)
submitted=$(sbatch --parsable --array="$array_spec" --job-name="amosclimb-$(basename "$experiment" .yaml)" \
  --output="$out/logs/%A_%a.log" "${sbatch_opts[@]}" "$job")
jobid=${submitted%%;*}
say "submitted array job $jobid (tasks $array_spec of 0-$((tasks - 1)), $total trials) into $out"
trap 'say "interrupted: cancelling job $jobid"; scancel "$jobid" 2>/dev/null; exit 130' INT TERM

# polls squeue until the job has left it; a job already purged counts as finished
errors=0
while :; do
  if listing=$(squeue -h -j "$jobid" -o %i 2>&1); then
    [[ -z $listing ]] && break
    errors=0
  elif [[ $listing == *"Invalid job id"* ]]; then
    break
  elif ((++errors > 30)); then
    die "squeue keeps failing: $listing"
  fi
  sleep "$poll"
done
trap - INT TERM
say "array job $jobid finished after $(awk -v a="$started" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }') s"

# each task's own result files are the truth: its summary and one record per trial of its share
records() { find "$out/task_$1/trials" -maxdepth 1 -name '*.json' 2>/dev/null | wc -l || true; }
failed=()
for ((k = 0; k < tasks; k++)); do
  want=$(share "$k")
  have=$(records "$k")
  if [[ ! -f $out/task_$k/summary.json ]]; then
    log="$out/logs/${jobid}_$k.log"
    [[ -f $log ]] || log="$out/logs/*_$k.log"
    say "task $k failed: no $out/task_$k/summary.json ($have of $want trial records); see $log"
    failed+=("$k")
  elif ((have != want)); then
    say "task $k failed: $have trial records, expected $want"
    failed+=("$k")
  fi
done

if ((${#failed[@]})); then
  list=$(IFS=,; echo "${failed[*]}")
  say "failed tasks: $list (of 0-$((tasks - 1))); nothing merged"
  say "rerun only those (sbatch --array=$list) with:"
  say "  $0 $experiment --tasks $tasks --out $out --only $list ${sbatch_opts[*]}"
  exit 1
fi

task_dirs=()
for ((k = 0; k < tasks; k++)); do task_dirs+=("$out/task_$k"); done
"$amosclimb" merge "${task_dirs[@]}" --out "$out"
