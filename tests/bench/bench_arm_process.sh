#!/usr/bin/env bash
# Issue 13, item 3: the whole `cocotte learn` process on arm-2016 (the paper's 300 points), run 5
# times and timed from outside: the median wall time (a monotonic clock read around the process)
# and the median peak RSS (/usr/bin/time's %M), beside the median of the learner's own clock
# (`--stats` wall_seconds). Targets: learning <= 25 ms, process <= 60 ms and <= 25 MB.
# Prints one BENCHMARKS.md row (date, machine, load, command, the three medians).
# Usage: tests/bench/bench_arm_process.sh [BUILD_DIR | path/to/cocotte] [extra learn options...]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
target=${1:-$top/build}
[ $# -gt 0 ] && shift
cli=$target
[ -d "$target" ] && cli="$target/headless/cocotte"
arm="$top/../shared/datasets/arm-2016"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time (GNU time) is needed for the peak RSS" >&2; exit 1; }
[ -f "$arm/training.csv" ] || { echo "arm-2016 data not found at $arm" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command=(learn --data ../shared/datasets/arm-2016/training.csv
         --structure ../shared/datasets/arm-2016/structure.txt -o "$work/model.json" --stats "$@")
load_before=$(cut -d' ' -f1 /proc/loadavg)
walls=() rss=() learning=()
for _ in 1 2 3 4 5; do
  start=$(date +%s%N)
  (cd "$top" && /usr/bin/time -f '%M' -o "$work/rss" "$cli" "${command[@]}" > "$work/out")
  end=$(date +%s%N)
  walls+=("$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.4f", (b - a) / 1e9 }')")
  rss+=("$(tail -n 1 "$work/rss")")
  learning+=("$(grep '^stats:' "$work/out" | sed -E 's/.*wall_seconds=([0-9.e-]+).*/\1/')")
done
median() { printf '%s\n' "$@" | sort -g | sed -n 3p; }
wall=$(median "${walls[@]}")
peak=$(median "${rss[@]}")
learn=$(median "${learning[@]}")
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
machine="$(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME")"
load_after=$(cut -d' ' -f1 /proc/loadavg)
echo "wall (s): ${walls[*]}"
echo "peak RSS (KiB): ${rss[*]}"
echo "learning (s): ${learning[*]}"
printf '| %s | %s | %s, %s | `cocotte %s` | %.1f ms | %.1f MiB | %.1f ms |\n' \
  "$(date -u +%Y-%m-%d)" "$machine" "$load_before" "$load_after" \
  "${command[*]/$work\/model.json/MODEL.json}" \
  "$(awk -v s="$wall" 'BEGIN { print 1000 * s }')" "$(awk -v k="$peak" 'BEGIN { print k / 1024 }')" \
  "$(awk -v s="$learn" 'BEGIN { print 1000 * s }')"
echo "(columns: date | machine | load before, after | command | process wall, median of 5 |" \
  "process peak RSS, median | learning, --stats wall_seconds, median; targets 60 ms, 25 MB, 25 ms)"
