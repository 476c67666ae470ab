#!/usr/bin/env bash
# Measures the set-distance settings on arm-2016 by 5-fold cross-validation (fold k holds out
# the rows whose index is k mod 5): the figures behind the default distance (README).
# Usage: tests/bench/distance_choice.sh [BUILD_DIR]
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
cli="${1:-$top/build}/headless/cocotte"
arm="$top/../shared/datasets/arm-2016"
[ -f "$arm/training.csv" ] || { echo "arm-2016 data not found at $arm" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

folds=5
for k in $(seq 0 $((folds - 1))); do
  awk -v k=$k -v n=$folds 'NR == 1 || (NR - 2) % n != k' "$arm/training.csv" > "$work/train$k.csv"
  awk -v k=$k -v n=$folds 'NR == 1 || (NR - 2) % n == k' "$arm/training.csv" > "$work/test$k.csv"
done

printf '%-44s %7s %22s %22s\n' "distance" "models" "complexity x/y/z" "held-out error x/y/z"
while IFS='|' read -r label options; do
  models=0; cx=0; cy=0; cz=0; ex=0; ey=0; ez=0; points=0
  for k in $(seq 0 $((folds - 1))); do
    # shellcheck disable=SC2086
    "$cli" learn --data "$work/train$k.csv" --structure "$arm/structure.txt" \
      -o "$work/model.json" $options > /dev/null
    json=$("$cli" evaluate --json --model "$work/model.json" --data "$work/test$k.csv" \
      --structure "$arm/structure.txt")
    read -r m c1 c2 c3 e1 e2 e3 p < <(echo "$json" | awk '{
      match($0, /"models":[0-9]+/); m = substr($0, RSTART + 9, RLENGTH - 9)
      s = $0; i = 0
      while (match(s, /"total_complexity":[0-9]+,"errors":[0-9]+,"points":[0-9]+/)) {
        split(substr(s, RSTART, RLENGTH), f, /[:,]/); i++; c[i] = f[2]; e[i] = f[4]; p = f[6]
        s = substr(s, RSTART + RLENGTH)
      }
      print m, c[1], c[2], c[3], e[1], e[2], e[3], p }')
    models=$((models + m)); cx=$((cx + c1)); cy=$((cy + c2)); cz=$((cz + c3))
    ex=$((ex + e1)); ey=$((ey + e2)); ez=$((ez + e3)); points=$((points + p))
  done
  awk -v l="$label" -v m=$models -v cx=$cx -v cy=$cy -v cz=$cz -v ex=$ex -v ey=$ey -v ez=$ez \
      -v p=$points -v f=$folds 'BEGIN {
    printf "%-44s %7.1f %22s %22s\n", l, m / f, sprintf("%.1f/%.1f/%.1f", cx / f, cy / f, cz / f),
      sprintf("%.1f%%/%.1f%%/%.1f%%", 100 * ex / p, 100 * ey / p, 100 * ez / p) }'
done <<'SETTINGS'
euclidean, inputs only|--metric euclidean --inputs-only-distance
manhattan, inputs only|--metric manhattan --inputs-only-distance
euclidean, inputs and outputs|--metric euclidean --distance-outputs
manhattan, inputs and outputs (default)|--metric manhattan --distance-outputs
SETTINGS
