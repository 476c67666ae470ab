#!/usr/bin/env bash
# Measures Cocotte Studio's frame time after learning 40 000 points (target: 30 frames/s on
# llvmpipe), at the first step (every point alone, 40 000 sets) and at the last (the skills and
# their domains), in a 1280x720 Xvfb window. Prints one row per step for BENCHMARKS.md.
# Usage: tests/bench/bench_studio_points.sh [BUILD_DIR] [POINTS]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build="${1:-$top/build}"
points="${2:-40000}"
studio="$build/app/studio/cocotte-studio"
# The data comes from this tree's cocotte when BUILD_DIR (an older build, for a comparison)
# has only the studio.
cli="$build/headless/cocotte"
[ -x "$cli" ] || cli="$top/build/headless/cocotte"
[ -x "$studio" ] && [ -x "$cli" ] || { echo "build first (make build): $build" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "needs xvfb-run (apt-get install xvfb xauth)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The step function learns 40 000 points in seconds; the frames after learning are what counts.
"$cli" generate --scene step --points "$points" -o "$work/data" >/dev/null
echo "1 key End" > "$work/end.script"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
machine="$(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME"), Xvfb + Mesa llvmpipe"
for at in first last; do
  script=()
  [ "$at" = last ] && script=(--script "$work/end.script")
  args=(--data data.csv --structure structure.txt --width 1280 --height 720
        --quit-after-frames 100 --frame-stats)
  load=$(cut -d' ' -f1 /proc/loadavg)
  # A private config folder: the benchmark neither reads nor changes a person's settings.
  line=$(cd "$work/data" && XDG_CONFIG_HOME="$work/config" \
         xvfb-run -a -s '-screen 0 1280x720x24' "$studio" "${args[@]}" "${script[@]}" |
         grep '^frames after learning')
  mean=$(echo "$line" | sed -E 's/.*mean ([0-9.]+) ms \(([0-9]+) fps\).*/\1 ms (\2 frames\/s)/')
  parts=$(echo "$line" | sed -E 's/^[^;]*; //')
  echo "| $(date -u +%Y-%m-%d) | $machine | $load | $points step points, $at step | \`xvfb-run cocotte-studio ${args[*]}\` | $mean | $parts |"
done
