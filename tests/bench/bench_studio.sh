#!/usr/bin/env bash
# Measures Cocotte Studio's frame time while it learns 2400 points (target: 60 frames/s, i.e.
# 16.7 ms) in an Xvfb window, and appends a row to BENCHMARKS.md: machine, load, command,
# frame times of the frames drawn while learning, and how they divide.
# Usage: tests/bench/bench_studio.sh [BUILD_DIR]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
studio="${1:-$top/build}/app/studio/cocotte-studio"
[ -x "$studio" ] || { echo "build first (make build): $studio not found" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "needs xvfb-run (apt-get install xvfb xauth)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# A private config folder: the benchmark neither reads nor changes a person's settings.
# 300 frames, all drawn while the worker learns (2400 points take minutes), then quit.
args=(--scene pusher-table --points 2400 --seed 1 --width 1280 --height 720
      --max-frames 300 --frame-stats)
load_before=$(cut -d' ' -f1 /proc/loadavg)
out=$(cd "$top" && XDG_CONFIG_HOME="$work" \
      xvfb-run -a -s '-screen 0 1280x720x24' "$studio" "${args[@]}")
echo "$out"
learning=$(echo "$out" | grep '^frames while learning')
after=$(echo "$out" | grep '^frames after learning')
field() { echo "$1" | sed -E "s/.*$2 ([0-9.]+) ms.*/\1/"; }
frames=$(echo "$learning" | sed -E 's/^frames while learning: ([0-9]+),.*/\1/')
parts=$(echo "$learning" | sed -E 's/^[^;]*; //')
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
machine="$(nproc) cores, $cpu, $(. /etc/os-release && echo "$PRETTY_NAME"), Xvfb + Mesa llvmpipe"
row="| $(date -u +%Y-%m-%d) | $machine | $load_before | \`xvfb-run cocotte-studio ${args[*]}\` | $frames | $(field "$learning" mean) ms | $(field "$learning" p95) ms | $parts | $(field "$after" mean) ms |"
echo "$row"
bench="$top/BENCHMARKS.md"
if ! grep -q '^## Studio frame time while learning' "$bench" 2>/dev/null; then
  {
    echo
    echo "## Studio frame time while learning 2400 points"
    echo
    echo "Written by \`tests/bench/bench_studio.sh\`: Cocotte Studio in a 1280x720 Xvfb window"
    echo "(software OpenGL, Mesa llvmpipe) learns pusher-table with 2400 points on its worker"
    echo "thread while the UI thread keeps drawing; \`--frame-stats\` prints the time between"
    echo "frames drawn during learning (mean, 95th percentile), split into waiting (the studio caps"
    echo "itself at 60 frames/s so it leaves the worker its core), building the ImGui draw lists,"
    echo "rendering them and swapping. Target: 60 frames/s (16.7 ms). The load column is the"
    echo "1-minute load average before the run: the cores are shared with other work. The last"
    echo "column is the same for the frames after learning ends (of the 300), which draw all 2400"
    echo "points with their models and the timeline's markers (about 130 000 vertices)."
    echo
    echo "| date | machine | load | command | frames while learning | mean | p95 | mean per part | mean after learning |"
    echo "|---|---|---|---|---|---|---|---|---|"
  } >> "$bench"
fi
echo "$row" >> "$bench"
