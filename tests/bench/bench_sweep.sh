#!/usr/bin/env bash
# Times the learning-curve sweep of BENCHMARKS.md ("Learning curves") on arm-2016 with
# /usr/bin/time: wall, user + sys and peak RSS of the whole process, each run in a fresh folder
# (a folder swept before is resumed, not swept again). Given a second build, the two take turns
# (before, after, before, ...) so a drift in the machine's load falls on both; the 1-minute load
# average is printed before and after, since on a shared machine it decides the wall time.
# Usage: tests/bench/bench_sweep.sh [BUILD_DIR] [BEFORE_BUILD_DIR] [RUNS]   (RUNS: default 3)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
after="${1:-$top/build}/headless/cocotte"
before="${2:+$2/headless/cocotte}"
runs="${3:-3}"
arm="$top/../shared/datasets/arm-2016"
for cli in "$after" ${before:+"$before"}; do
  [ -x "$cli" ] || { echo "build first: $cli not found" >&2; exit 1; }
done
[ -f "$arm/dev.csv" ] || { echo "arm-2016 data (with dev.csv) not found at $arm" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "/usr/bin/time not found (Debian package: time)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

sweep=(sweep --data "$arm/training.csv" --structure "$arm/structure.txt" --test "$arm/dev.csv"
       --test-structure "$arm/dev-structure.txt" --points 50,100,150,200,250,300 --repeats 10
       --variant euclidean="--metric euclidean" --baseline nearest-neighbour
       --baseline global-polynomial --baseline forest-regression --jobs 2)

# One sweep: prints "wall user+sys peak_MiB".
time_one() {
  rm -rf "$work/dir"
  /usr/bin/time -o "$work/time" -f '%e %U %S %M' "$1" "${sweep[@]}" -o "$work/dir" >/dev/null 2>&1
  awk '{ printf "%.1f %.1f %.0f\n", $1, $2 + $3, $4 / 1024 }' "$work/time"
}

median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

echo "load before: $(cut -d' ' -f1 /proc/loadavg)"
for ((k = 1; k <= runs; ++k)); do
  if [ -n "$before" ]; then echo "before $(time_one "$before")" | tee -a "$work/all"; fi
  echo "after $(time_one "$after")" | tee -a "$work/all"
done
echo "load after: $(cut -d' ' -f1 /proc/loadavg)"
for version in ${before:+before} after; do
  rows=$(grep "^$version " "$work/all")
  echo "$version (median of $runs): wall $(echo "$rows" | cut -d' ' -f2 | median) s," \
    "user + sys $(echo "$rows" | cut -d' ' -f3 | median) s," \
    "peak RSS $(echo "$rows" | cut -d' ' -f4 | median) MiB"
done
