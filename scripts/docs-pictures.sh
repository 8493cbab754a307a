#!/usr/bin/env bash
# The pictures in README.md, docs/diagnose.md and docs/metrics.md, into docs/images/: the demo's report.html
# as headless Chromium shows it (the top of the page: headline numbers and the first plot), two of its
# plots, and two of `slam-eval --plot`'s figures for ORB-SLAM2 on TUM fr2/desk (the shared slices).
# Usage: scripts/docs-pictures.sh [BUILD_DIR]   (runs `make demo` first when the demo's report is missing)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
report=$build/demo/diagnosis/report.html
[ -f "$report" ] || make demo BUILD="$build"
command -v chromium > /dev/null || { echo "docs-pictures: error: chromium not found (scripts/deps.sh browser)" >&2; exit 1; }
out=docs/images
mkdir -p "$out"
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
chromium --headless --no-sandbox --disable-gpu --no-first-run --disable-background-networking \
  --disable-component-update --disable-sync --disable-extensions --user-data-dir="$profile" \
  --hide-scrollbars --virtual-time-budget=5000 --window-size=1280,1500 \
  --screenshot="$(pwd)/$out/report.png" "file://$(cd "$(dirname "$report")" && pwd)/report.html" 2> /dev/null
for plot in timeline trajectory; do
  cp "$build/demo/diagnosis/plots/$plot.png" "$out/diagnose-$plot.png"
done
data=${SLAM_DATA:-../shared/data}
"$build/bin/slam-eval" --gt "$data/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt" \
  --est "$data/estimates/fr2_desk_ORB.txt" --plot "$profile/eval" > /dev/null
for plot in ape_on_path errors_over_time; do
  cp "$profile/eval/$plot.png" "$out/eval-$plot.png"
done
ls -l "$out"/report.png "$out"/diagnose-*.png "$out"/eval-*.png
