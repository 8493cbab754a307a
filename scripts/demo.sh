#!/usr/bin/env bash
# make demo: built-in synthetic data through the whole pipeline, ending in a printed evaluation and a
# diagnosis report. Usage: scripts/demo.sh BUILD_DIR   (output in BUILD_DIR/demo/)
set -euo pipefail
build=${1:-build}
bin=$build/bin
out=$build/demo
mkdir -p "$out"
step() { printf '\n== %s\n' "$*" >&2; }

# The algorithm: a real LiDAR odometry when it is built in, else the ground-truth oracle.
algo=gt
if "$bin/slam-run" --list 2>/dev/null | grep -qE '^kiss\b'; then algo=kiss; fi
sensors=lidar
[ "$algo" = gt ] && sensors=rgbd

step "slam-convert synthetic: 300 frames of a figure-eight drive ($sensors), exact ground truth"
"$bin/slam-convert" synthetic --sensors "$sensors" --frames 300 --trajectory figure8 --seed 1 -o "$out/synthetic.slf"
"$bin/slam-convert" info < "$out/synthetic.slf"

step "slam-fuzz -c examples/demo-fuzz.json | slam-run $algo | slam-eval (perturbed frames 120-180)"
"$bin/slam-fuzz" -c examples/demo-fuzz.json < "$out/synthetic.slf" \
  | "$bin/slam-run" "$algo" \
  | "$bin/slam-eval" --per-frame "$out/per-frame.csv" --emit-stream "$out/enriched.slf" --fail-ape 1.0

step "slam-diagnose: failure windows, correlations, plots, report"
"$bin/slam-diagnose" -o "$out/diagnosis" < "$out/enriched.slf"

step "done"
echo "stream:      $out/synthetic.slf"
echo "per frame:   $out/per-frame.csv"
echo "report:      $out/diagnosis/report.html (open it in a browser)"
