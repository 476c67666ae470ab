#!/usr/bin/env bash
# Reference outputs: the SHA-256 of the model and trace files and of a short render's frames,
# compared with tests/golden/CASE.sha256. `--update` rewrites the reference instead (a commit
# that does so must say why the outputs changed).
# Usage: check_golden.sh CLI SHARED_DIR ASSETS_DIR CASE [--update]
set -euo pipefail
cli=$1 shared=$2 assets=$3 case=$4 mode=${5:-check}
here=$(cd "$(dirname "$0")" && pwd)
reference="$here/$case.sha256"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
arm="$shared/datasets/arm-2016"

need_arm() {
  if [ ! -f "$arm/training.csv" ]; then
    echo "SKIP: $arm/training.csv is absent (the arm data lives beside the repository)"
    exit 77
  fi
}

learn() {  # learn DATA STRUCTURE [options...]: writes model.json and trace.json
  local data=$1 structure=$2
  shift 2
  "$cli" learn --data "$data" --structure "$structure" -o "$work/model.json" \
    --trace "$work/trace.json" "$@" >/dev/null
}

case "$case" in
  arm-default) need_arm; learn "$arm/training.csv" "$arm/structure.txt" ;;
  # The paper's COCOTTE: the forest alone predicts. Its files are arm-default's before the
  # neighbour rule became the default, byte for byte.
  arm-paper) need_arm; learn "$arm/training.csv" "$arm/structure.txt" --paper ;;
  arm-euclidean) need_arm; learn "$arm/training.csv" "$arm/structure.txt" --metric euclidean ;;
  # The variants, with every batch's model: their speed-ups must leave every byte as it was.
  arm-plus) need_arm; learn "$arm/training.csv" "$arm/structure.txt" --mode cocotte-plus ;;
  arm-batches-10)
    need_arm; mkdir "$work/batches"
    learn "$arm/training.csv" "$arm/structure.txt" --batches 10 --batch-models "$work/batches" ;;
  arm-plus-batches-3)
    need_arm; mkdir "$work/batches"
    learn "$arm/training.csv" "$arm/structure.txt" --mode cocotte-plus --batches 3 \
      --batch-models "$work/batches" ;;
  pusher-table)
    "$cli" generate --scene pusher-table --points 300 --seed 1 -o "$work/scene" >/dev/null
    learn "$work/scene/data.csv" "$work/scene/structure.txt" ;;
  step) learn "$assets/examples/step/data.csv" "$assets/examples/step/structure.txt" ;;
  render-pusher-table)
    "$cli" render --scene pusher-table --points 40 --seed 1 --size 320x180 --every 15 \
      --captions --out "$work/frames" >/dev/null 2>&1
    mv "$work/frames"/* "$work/" && rmdir "$work/frames" ;;
  *) echo "unknown case '$case'" >&2; exit 2 ;;
esac

actual=$(cd "$work" && find . -type f | sed 's|^\./||' | LC_ALL=C sort | xargs sha256sum)
if [ "$mode" = "--update" ]; then
  printf '%s\n' "$actual" > "$reference"
  echo "wrote $reference"
  exit 0
fi
if [ ! -f "$reference" ]; then
  echo "no reference $reference: run with --update" >&2
  exit 1
fi
if ! diff <(cat "$reference") <(printf '%s\n' "$actual"); then
  echo "FAIL: the outputs of '$case' differ from $reference (lines < are the reference)" >&2
  exit 1
fi
echo "'$case': $(printf '%s\n' "$actual" | wc -l) files match their reference checksums"
