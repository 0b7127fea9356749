#!/usr/bin/env bash
# A sweep or Monte Carlo as a Slurm job array: task K of N runs shard K/N
# (`cosim run --shard`), a dependent job merges them into the reports the
# unsharded run writes (`cosim merge`).
#
#   scripts/slurm_array.sh SCENARIO.yaml N OUT [--dry-run]
#
# OUT must be on a file system every node sees. --dry-run prints the sbatch
# commands instead of submitting them (what CI checks).
set -euo pipefail
if [[ $# -lt 3 ]]; then
  echo "usage: $0 SCENARIO.yaml SHARDS OUT [--dry-run]" >&2
  exit 2
fi
scenario=$(realpath "$1") shards=$2 out=$3 dry=${4:-}
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "$0: expected a shard count >= 1, got '$shards'" >&2; exit 2; }
cosim=${COSIM:-cosim}
mkdir -p "$out"
out=$(realpath "$out")
shard_dirs=()
for ((k = 1; k <= shards; k++)); do shard_dirs+=("$out/shards/$k"); done
run_cmd="$cosim run '$scenario' --out \"$out/shards/\${SLURM_ARRAY_TASK_ID}\" --shard \${SLURM_ARRAY_TASK_ID}/$shards --quiet --jobs \${SLURM_CPUS_PER_TASK:-1}"
# Run from OUT: the shards and the merge name the scenario by the same path.
array=(sbatch --parsable --job-name=cosim-shards --array=1-"$shards" --cpus-per-task="${COSIM_CPUS:-1}"
       --chdir="$out" --output="$out/slurm-%A_%a.log" --wrap="$run_cmd")
merge=(sbatch --parsable --job-name=cosim-merge --chdir="$out" --output="$out/slurm-merge-%j.log"
       --wrap="$cosim merge ${shard_dirs[*]} --out '$out'")
if [[ "$dry" == --dry-run ]]; then
  printf '%q ' "${array[@]}"; echo
  printf '%q ' "${merge[@]:0:1}" --dependency=afterany:JOBID "${merge[@]:1}"; echo
  exit 0
fi
job=$("${array[@]}")
"${merge[0]}" --dependency=afterany:"$job" "${merge[@]:1}"
