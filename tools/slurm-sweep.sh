#!/usr/bin/env bash
# Submits a sweep's jobs file (written by `cocotte sweep ... --emit-jobs JOBS -o DIR`) to Slurm:
# a job array whose task K runs line K of JOBS (run K, into DIR/runs/K.csv), and a collect job
# that starts once every task succeeded and writes DIR/runs.csv and DIR/summary.csv.
#
#   tools/slurm-sweep.sh JOBS DIR [SBATCH OPTION]...
#
# The sbatch options (e.g. --partition=short --time=0:20:00 --cpus-per-task=1) go to both jobs.
# Each task's output goes to DIR/slurm/ARRAYID_K.out.
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: $0 JOBS DIR [SBATCH OPTION]..." >&2
  exit 2
fi
jobs=$(realpath "$1")
dir=$(realpath "$2")
shift 2
if [ ! -f "$dir/sweep.txt" ]; then
  echo "$0: $dir/sweep.txt is missing: DIR must be the -o folder of cocotte sweep --emit-jobs" >&2
  exit 1
fi
count=$(wc -l < "$jobs")
if [ "$count" -lt 1 ]; then
  echo "$0: $jobs holds no jobs" >&2
  exit 1
fi
command -v sbatch > /dev/null || { echo "$0: sbatch is not on the PATH (Slurm)" >&2; exit 1; }

# The cocotte that wrote the jobs collects them too: line 1's first (shell-quoted) word.
eval "first=($(head -n 1 "$jobs"))"
cocotte=${first[0]}

mkdir -p "$dir/slurm"
task="$dir/slurm/task.sh"
{
  echo '#!/usr/bin/env bash'
  echo '# One task of a cocotte sweep array: line $SLURM_ARRAY_TASK_ID of the jobs file.'
  echo 'set -euo pipefail'
  echo "line=\$(sed -n \"\${SLURM_ARRAY_TASK_ID}p\" $(printf '%q' "$jobs"))"
  echo 'exec bash -c "$line"'
} > "$task"
chmod +x "$task"

# --parsable prints "ID" or "ID;CLUSTER".
array_id=$(sbatch --parsable --job-name=cocotte-sweep --array="1-$count" \
  --output="$dir/slurm/%A_%a.out" "$@" "$task")
array_id=${array_id%%;*}
collect_id=$(sbatch --parsable --job-name=cocotte-collect --dependency="afterok:$array_id" \
  --output="$dir/slurm/collect.out" "$@" \
  --wrap="$(printf '%q ' "$cocotte" sweep --collect "$dir")")
collect_id=${collect_id%%;*}
echo "submitted array job $array_id ($count runs) and collect job $collect_id (after it);" \
  "results in $dir/summary.csv, logs in $dir/slurm/"
