#!/usr/bin/env bash
# Times `cocotte learn --stats` on arm-2016 (the paper's 300 points) and appends a row to
# BENCHMARKS.md: machine, command, median wall time of 5 runs, LP solves.
# Usage: tests/bench/bench_arm.sh [BUILD_DIR]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cli="${1:-$top/build}/headless/cocotte"
arm="$top/../shared/datasets/arm-2016"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
[ -f "$arm/training.csv" ] || { echo "arm-2016 data not found at $arm" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command=(learn --data ../shared/datasets/arm-2016/training.csv
         --structure ../shared/datasets/arm-2016/structure.txt -o "$work/model.json" --stats)
walls=()
for _ in 1 2 3 4 5; do
  line=$(cd "$top" && "$cli" "${command[@]}" | grep '^stats:')
  walls+=("$(echo "$line" | sed -E 's/.*wall_seconds=([0-9.e-]+).*/\1/')")
  solves=$(echo "$line" | sed -E 's/.*lp_solves=([0-9]+).*/\1/')
done
median=$(printf '%s\n' "${walls[@]}" | sort -g | sed -n 3p)
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
machine="$(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME")"
row="| $(date -u +%Y-%m-%d) | $machine | \`cocotte ${command[*]/$work\/model.json/MODEL.json}\` | $(awk -v s="$median" 'BEGIN { printf "%.1f ms", 1000 * s }') | $solves |"
echo "$row"
bench="$top/BENCHMARKS.md"
if ! grep -q '^## Learning arm-2016' "$bench" 2>/dev/null; then
  {
    echo
    echo "## Learning arm-2016 (300 points)"
    echo
    echo "Written by \`tests/bench/bench_arm.sh\`: median wall time of 5 runs of \`cocotte learn --stats\`"
    echo "(the learner's own clock, file reading excluded). For scale: the authors' code takes 1.5-3.3 s"
    echo "and 3 002 LP solves on these points on this kind of machine."
    echo
    echo "| date | machine | command | wall time | LP solves |"
    echo "|---|---|---|---|---|"
  } >> "$bench"
fi
# Rows go right after the table of this section.
tmp=$(mktemp)
awk -v row="$row" '
  /^## Learning arm-2016/ { in_section = 1 }
  in_section && /^\|/ { in_table = 1 }
  in_section && in_table && !/^\|/ { print row; in_section = 0; in_table = 0; done = 1 }
  { print }
  END { if (in_section && in_table && !done) print row }' "$bench" > "$tmp"
mv "$tmp" "$bench"
