#!/usr/bin/env bash
# Issue 5's fixed set: arm-2016 (300 points) and pusher-table at 1000, 2400 and 10 000 points;
# issue 13's arm rows: the first 1000, 2000, ..., 5000 rows of arm-2016's dev.csv (14 inputs),
# with the growth exponent log(t5000 / t1000) / log(5) of the wall time and of the LP solves.
# Per size: wall time, peak RSS, LP solves, and the ratio against --reference-fit where the
# baseline runs (up to 2400 pusher points). Appends the table to BENCHMARKS.md.
# Usage: tests/bench/bench_scale.sh [BUILD_DIR]
# BENCH_SCALE_PARTS="pusher arm-dev" by default; "arm-dev" alone runs only the dev rows (the
# 5000-row one takes about 15 s), and BENCH_SCALE_ARM_ROWS="1000 5000" picks some of them.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cli="${1:-$top/build}/headless/cocotte"
arm="$top/../shared/datasets/arm-2016"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

field() { echo "$1" | sed -E "s/.*$2=([0-9.e+-]+).*/\1/"; }
learn() {  # data structure extra-options... -> the stats line
  local data=$1 structure=$2
  shift 2
  "$cli" learn --data "$data" --structure "$structure" -o "$work/model.json" --stats "$@" 2>/dev/null |
    grep '^stats:'
}

rows=()
run_size() {  # label data structure run-reference
  local label=$1 data=$2 structure=$3 reference=$4
  local line wall rss solves ratio="-"
  line=$(learn "$data" "$structure")
  last_line=$line
  wall=$(field "$line" wall_seconds); rss=$(field "$line" peak_rss_mb); solves=$(field "$line" lp_solves)
  if [ "$reference" = yes ]; then
    local baseline
    baseline=$(field "$(learn "$data" "$structure" --reference-fit)" wall_seconds)
    ratio=$(awk -v a="$baseline" -v b="$wall" 'BEGIN { printf "%.1fx (%.3f s)", a / b, a }')
  fi
  local row
  row=$(awk -v l="$label" -v w="$wall" -v r="$rss" -v s="$solves" -v q="$ratio" \
    'BEGIN { printf "| %s | %.3f s | %.0f MB | %s | %s |", l, w, r, s, q }')
  echo "$row"
  rows+=("$row")
}

parts=" ${BENCH_SCALE_PARTS:-pusher arm-dev} "
arm_rows=${BENCH_SCALE_ARM_ROWS:-1000 2000 3000 4000 5000}
growth=()
if [[ $parts == *" pusher "* ]]; then
  if [ -f "$arm/training.csv" ]; then
    run_size "arm-2016, 300" "$arm/training.csv" "$arm/structure.txt" yes
  fi
  for n in 1000 2400 10000; do
    "$cli" generate --scene pusher-table --points $n --seed 1 -o "$work/pusher$n" > /dev/null
    reference=no
    [ $n -le 2400 ] && reference=yes
    run_size "pusher-table, $n" "$work/pusher$n/data.csv" "$work/pusher$n/structure.txt" $reference
  done
fi
if [[ $parts == *" arm-dev "* ]]; then
  if [ -f "$arm/dev.csv" ]; then
    declare -A arm_wall arm_solves
    for n in $arm_rows; do
      head -n $((n + 1)) "$arm/dev.csv" > "$work/dev-$n.csv"
      run_size "arm-2016 dev.csv, first $n" "$work/dev-$n.csv" "$arm/dev-structure.txt" no
      arm_wall[$n]=$(field "$last_line" wall_seconds)
      arm_solves[$n]=$(field "$last_line" lp_solves)
    done
    if [ -n "${arm_wall[1000]:-}" ] && [ -n "${arm_wall[5000]:-}" ]; then
      line=$(awk -v a="${arm_wall[1000]}" -v b="${arm_wall[5000]}" \
                 -v c="${arm_solves[1000]}" -v d="${arm_solves[5000]}" 'BEGIN {
        printf "arm dev rows, 1000 to 5000: wall time grows as n^%.2f (%.3f s to %.3f s), LP solves as n^%.2f (%d to %d)",
          log(b / a) / log(5), a, b, log(d / c) / log(5), c, d }')
      echo "$line"
      growth+=("$line")
    fi
  else
    echo "SKIP arm dev rows: $arm/dev.csv is absent" >&2
  fi
fi

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
{
  echo
  echo "## Scaling ($(date -u +%Y-%m-%d), tests/bench/bench_scale.sh)"
  echo
  echo "Machine: $(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME"); load average"
  echo "(1 min) $(cut -d' ' -f1 /proc/loadavg) at the end. Command per row:"
  echo "\`cocotte learn --data D --structure S -o M --stats\` (pusher-table data from"
  echo "\`cocotte generate --scene pusher-table --points N --seed 1\`; the arm dev rows are"
  echo "\`head -n \$((N+1)) ../shared/datasets/arm-2016/dev.csv\` with \`dev-structure.txt\`); the last"
  echo "column runs the same with \`--reference-fit\` (every LP on all points). Wall time is the"
  echo "learner's own clock (\`wall_seconds\`), peak RSS the whole process's."
  echo
  echo "| data, points | wall time | peak RSS | LP solves | reference-fit time / default |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
  if [ ${#growth[@]} -gt 0 ]; then
    echo
    printf '%s.\n' "${growth[@]}"
  fi
} >> "$top/BENCHMARKS.md"
