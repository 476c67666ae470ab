#!/usr/bin/env bash
# Measures `cocotte render` frames per second at 1280x720 (target 30), drawing + PNG encoding +
# writing, and prints a row for BENCHMARKS.md (machine, load, command, frames/s).
# Usage: tests/bench/bench_render.sh [BUILD_DIR]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cli="${1:-$top/build}/headless/cocotte"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command=(render --scene pusher-table-1d --points 300 --seed 1 --size 1280x720 --out "$work/frames")
best=""
detail=""
for _ in 1 2 3; do
  rm -rf "$work/frames"
  # The renderer's own clock covers the frame loop only (not the learning before it).
  line=$("$cli" "${command[@]}" 2>&1 >/dev/null | grep 'frames/s')
  fps=$(echo "$line" | sed -E 's/.*; ([0-9.]+) frames\/s.*/\1/')
  if [ -z "$best" ] || awk -v a="$fps" -v b="$best" 'BEGIN { exit !(a > b) }'; then
    best=$fps
    detail=$(echo "$line" | sed -E 's/.*: (drawing [0-9.]+ ms, PNG [0-9.]+ ms per frame, CPU [0-9.]+ ms) per frame.*/\1/')
  fi
done
frames=$(echo "$line" | sed -E 's/.*render: ([0-9]+) frames.*/\1/')
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
machine="$(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME")"
load=$(cut -d' ' -f1 /proc/loadavg)
echo "| $(date -u +%Y-%m-%d) | $machine | $load | \`cocotte ${command[*]/$work\/frames/DIR}\` | $frames | $detail | $(printf '%.1f' "$best") |"
