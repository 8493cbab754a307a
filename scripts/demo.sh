#!/usr/bin/env bash
# make demo: built-in synthetic data through the whole pipeline, ending in a printed evaluation and a
# diagnosis report. Usage: scripts/demo.sh BUILD_DIR   (output in BUILD_DIR/demo/)
set -euo pipefail
build=${1:-build}
bin=$build/bin
out=$build/demo
mkdir -p "$out"
step() { printf '\n== %s\n' "$*" >&2; }

# The algorithm: PCL's NDT LiDAR odometry (built in), else the ground-truth oracle. (kiss is the faster
# one on KITTI, but does not yet track the synthetic scenes: see docs/algorithms-lidar.md.)
algo=gt
sensors=rgbd
if "$bin/slam-run" --list 2>/dev/null | grep -qE '^ndt\b'; then algo=ndt; sensors=lidar; fi

step "slam-convert synthetic: 200 frames of a figure-eight drive ($sensors), exact ground truth"
"$bin/slam-convert" synthetic --sensors "$sensors" --frames 200 --trajectory figure-eight --seed 1 -o "$out/synthetic.slf"
"$bin/slam-convert" info < "$out/synthetic.slf"

step "slam-fuzz -c examples/demo-fuzz.json | slam-run $algo | slam-eval (perturbed frames 120-180)"
"$bin/slam-fuzz" -c examples/demo-fuzz.json < "$out/synthetic.slf" \
  | "$bin/slam-run" "$algo" \
  | "$bin/slam-eval" --per-frame "$out/per-frame.csv" --emit-stream "$out/enriched.slf" --fail-rpe 0.3

step "slam-diagnose: failure windows, correlations, plots, report"
"$bin/slam-diagnose" -o "$out/diagnosis" < "$out/enriched.slf"

step "done"
echo "stream:      $out/synthetic.slf"
echo "per frame:   $out/per-frame.csv"
echo "report:      $out/diagnosis/report.html (open it in a browser)"
