#!/usr/bin/env bash
# Makes the pictures the README shows, with the program itself: the window with three
# controllers overlaid at a projector's 1280 × 800 (resources/screenshot-window.png) and the
# two comparison figures
# (resources/figure-compare-trajectory.png, resources/figure-compare-accelerations.png), and
# the buffer view of the adaptive run's last cycle (resources/figure-buffer.png).
# Needs the default build (cmake --preset default && cmake --build --preset default);
# FPISIM=path/to/fpisim runs another build.
set -euo pipefail
cd "$(dirname "$0")/.."
fpisim=${FPISIM:-build/default/app/fpisim}
if [ ! -x "$fpisim" ]; then
  echo "make-readme-images: $fpisim is not built (cmake --preset default && cmake --build --preset default)" >&2
  exit 1
fi

QT_QPA_PLATFORM=offscreen "$fpisim" --screenshot resources/screenshot-window.png --screenshot-size 1280x800 \
  --preset beyond-kick --compare nonadaptive,abstract-rotation,rfpt

out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$fpisim" --headless --preset paper-L5-adaptive --compare --out "$out" --formats png --image-size 1000x620 >/dev/null
cp "$out/compare-trajectory.png" resources/figure-compare-trajectory.png
cp "$out/compare-accelerations.png" resources/figure-compare-accelerations.png
cp "$out/adaptive/buffer.png" resources/figure-buffer.png
echo "make-readme-images: wrote resources/screenshot-window.png, resources/figure-compare-trajectory.png," \
     "resources/figure-compare-accelerations.png and resources/figure-buffer.png"
