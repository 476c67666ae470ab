#!/usr/bin/env bash
# COCOTTE on pusher-table over scene seeds 1-10: 300 training points of seed S, scored on 2000
# points of seed S+100 (an independent set). Prints per seed the models, the total complexity and
# the error rate, then the range; exits 1 when a seed does not find exactly three skills.
# Usage: tests/bench/bench_pusher_seeds.sh [BUILD_DIR] [LEARN OPTION]...
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build="${1:-$top/build}"
shift || true
cli="$build/headless/cocotte"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

echo "| seed | models | x_object complexity | error rate on 2000 points of seed S+100 |"
echo "|---|---|---|---|"
status=0
rates=()
for seed in $(seq 1 10); do
  "$cli" generate --scene pusher-table --points 300 --seed "$seed" -o "$work/train$seed" > /dev/null
  "$cli" generate --scene pusher-table --points 2000 --seed $((seed + 100)) -o "$work/test$seed" > /dev/null
  "$cli" learn --data "$work/train$seed/data.csv" --structure "$work/train$seed/structure.txt" \
    -o "$work/model$seed.json" "$@" > /dev/null
  json=$("$cli" evaluate --model "$work/model$seed.json" --data "$work/test$seed/data.csv" \
    --structure "$work/test$seed/structure.txt" --json)
  read -r models complexity rate < <(python3 -c '
import json, sys
group = json.loads(sys.argv[1])["groups"][0]
dimension = group["dimensions"][0]
print(group["models"], dimension["total_complexity"], dimension["error_rate"])' "$json")
  percent=$(awk -v r="$rate" 'BEGIN { printf "%.2f %%", 100 * r }')
  echo "| $seed | $models | $complexity | $percent |"
  rates+=("$rate")
  [ "$models" -eq 3 ] || status=1
done
range=$(printf '%s\n' "${rates[@]}" | sort -g | awk 'NR == 1 { low = $1 } { high = $1 } END { printf "%.2f-%.2f %%", 100 * low, 100 * high }')
echo "error range over the ten seeds: $range"
[ "$status" -eq 0 ] || echo "a seed did not find exactly three skills" >&2
exit "$status"
