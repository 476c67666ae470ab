#!/bin/sh
# Installs the build into a scratch prefix and runs the installed `cocotte render` from another
# folder: it must find the theme font installed beside it and write frames.
# Usage: check_install.sh BUILD_DIR
set -eu
build=$1
scratch=$(mktemp -d "${TMPDIR:-/tmp}/cocotte-install.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

cmake --install "$build" --prefix "$scratch/prefix" >"$scratch/install.log" 2>&1 ||
  { cat "$scratch/install.log"; exit 1; }
for file in bin/cocotte bin/cocotte-render bin/cocotte-studio share/cocotte-studio/fonts/DejaVuSans.ttf; do
  [ -e "$scratch/prefix/$file" ] || { echo "not installed: $file"; exit 1; }
done

mkdir "$scratch/elsewhere"
cd "$scratch/elsewhere"
"$scratch/prefix/bin/cocotte" render --scene step --points 20 --size 160x120 --every 1000000 \
  --out frames
frames=$(find frames -name 'step_*.png' | wc -l)
[ "$frames" -eq 2 ] || { echo "expected 2 frames, found $frames"; exit 1; }
[ -f frames/frames.csv ] || { echo "no frames/frames.csv beside the frames"; exit 1; }

# Where strace can trace, prove the font came from the prefix, not from the source tree.
if command -v strace >/dev/null 2>&1 && strace -o /dev/null true >/dev/null 2>&1; then
  # LeakSanitizer cannot run under ptrace: a sanitizer build checks its leaks in the run above.
  ASAN_OPTIONS=detect_leaks=0 strace -f -e trace=openat -o "$scratch/opened.txt" \
    "$scratch/prefix/bin/cocotte" render \
    --scene step --points 20 --size 160x120 --every 1000000 --out frames2 >/dev/null 2>&1
  grep -q "\"$scratch/prefix/share/cocotte-studio/fonts/DejaVuSans.ttf\"" "$scratch/opened.txt" ||
    { echo "the installed render read another font:"; grep -i dejavu "$scratch/opened.txt"; exit 1; }
fi
echo "installed render read its fonts from $scratch/prefix/share/cocotte-studio/fonts"
