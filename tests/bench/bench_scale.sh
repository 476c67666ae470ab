#!/usr/bin/env bash
# Issue 5's fixed set: arm-2016 (300 points) and pusher-table at 1000, 2400 and 10 000 points.
# Per size: wall time, peak RSS, LP solves, and the ratio against --reference-fit where the
# baseline runs (up to 2400 points). Appends the table to BENCHMARKS.md.
# Usage: tests/bench/bench_scale.sh [BUILD_DIR]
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

if [ -f "$arm/training.csv" ]; then
  run_size "arm-2016, 300" "$arm/training.csv" "$arm/structure.txt" yes
fi
for n in 1000 2400 10000; do
  "$cli" generate --scene pusher-table --points $n --seed 1 -o "$work/pusher$n" > /dev/null
  reference=no
  [ $n -le 2400 ] && reference=yes
  run_size "pusher-table, $n" "$work/pusher$n/data.csv" "$work/pusher$n/structure.txt" $reference
done

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
{
  echo
  echo "## Scaling ($(date -u +%Y-%m-%d), tests/bench/bench_scale.sh)"
  echo
  echo "Machine: $(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME"). Command per row:"
  echo "\`cocotte learn --data D --structure S -o M --stats\` (pusher-table data from"
  echo "\`cocotte generate --scene pusher-table --points N --seed 1\`); the last column runs the same"
  echo "with \`--reference-fit\` (every LP on all points). Peak RSS includes the process's baseline"
  echo "(the binary links OSMesa/LLVM for \`render\`: about 60 MB before any work)."
  echo
  echo "| data, points | wall time | peak RSS | LP solves | reference-fit time / default |"
  echo "|---|---|---|---|---|"
  printf '%s\n' "${rows[@]}"
} >> "$top/BENCHMARKS.md"
