#!/usr/bin/env bash
# Active exploration on pusher-table with a 1 m context (x_initial in [1, 2], x_edge in
# [5.3, 6.3]; the scene's default is 0.2 m): `cocotte explore --strategy both` over seeds 1-5,
# each scored on the same 2000-point test set (scene seed 1000). Prints the mean error rate of
# both strategies at every experiments count, then whether frontier reaches random's final mean
# error with at most 60 % of the budget (the issue's target); exits 1 when it does not.
# Usage: tests/bench/bench_explore.sh [BUILD_DIR] [EXPLORE OPTION]...
#   (default options: --budget 300 --start 50 --batch 25; options given are added after them)
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
build="${1:-$top/build}"
shift || true
cli="$build/headless/cocotte"
[ -x "$cli" ] || { echo "build first (make build): $cli not found" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

wide=(--set x_initial_min=1.0 --set x_initial_max=2.0 --set x_edge_min=5.3 --set x_edge_max=6.3)
start_time=$(date +%s)
for seed in 1 2 3 4 5; do
  "$cli" explore --scene pusher-table "${wide[@]}" --budget 300 --start 50 --batch 25 \
    --strategy both --seed "$seed" --test-points 2000 --test-seed 1000 "$@" \
    -o "$work/seed$seed" > /dev/null 2> "$work/seed$seed.log"
done
echo "5 seeds explored in $(( $(date +%s) - start_time )) s"
python3 - "$work" <<'PY'
import csv, sys, statistics
work = sys.argv[1]
curves = {}  # (strategy, experiments) -> [(error, models, complexity)] over seeds
for seed in range(1, 6):
    with open(f"{work}/seed{seed}/curve.csv") as f:
        for row in csv.DictReader(f):
            key = (row["strategy"], int(row["experiments"]))
            curves.setdefault(key, []).append(
                (float(row["x_object_error_rate"]), int(row["models"]),
                 int(row["x_object_complexity"])))
sizes = sorted({n for _, n in curves})
mean = lambda strategy, n, k: statistics.mean(v[k] for v in curves[(strategy, n)])
print("| experiments | random: error | frontier: error | random: models / complexity | frontier: models / complexity |")
print("|---|---|---|---|---|")
for n in sizes:
    print(f"| {n} | {100 * mean('random', n, 0):.2f} % | {100 * mean('frontier', n, 0):.2f} % "
          f"| {mean('random', n, 1):.1f} / {mean('random', n, 2):.1f} "
          f"| {mean('frontier', n, 1):.1f} / {mean('frontier', n, 2):.1f} |")
budget = sizes[-1]
target = mean("random", budget, 0)
reached = next((n for n in sizes if mean("frontier", n, 0) <= target), None)
print(f"random's final mean error at {budget} experiments: {100 * target:.2f} %")
per_seed = []
for seed in range(5):
    seed_target = curves[("random", budget)][seed][0]
    seed_reached = next((n for n in sizes if curves[("frontier", n)][seed][0] <= seed_target), None)
    per_seed.append(f"seed {seed + 1}: {seed_reached if seed_reached else 'never'}")
print("per seed, frontier's first count at or below random's final error: " + ", ".join(per_seed))
stays = next((n for n in sizes if all(mean("frontier", m, 0) <= target for m in sizes if m >= n)), None)
if stays is not None:
    print(f"frontier's mean error stays at or below it from {stays} experiments on: "
          f"{100 * stays / budget:.0f} % of the budget")
if reached is None:
    print("frontier's mean error never reaches it: target missed")
    sys.exit(1)
share = reached / budget
print(f"frontier's mean error first reaches it at {reached} experiments: {100 * share:.0f} % of the budget"
      + (" (target met: at most 60 %)" if share <= 0.6 else " (target missed: more than 60 %)"))
sys.exit(0 if share <= 0.6 else 1)
PY
