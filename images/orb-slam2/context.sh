#!/usr/bin/env bash
# Adds to the build context (scripts/docker/build-upstream.sh runs this with the context folder):
# - training/: the images the vocabulary is trained on when no vocabulary is given: the KITTI raw slice's
#   grey stereo images (image_00, image_01: 2 x 40 street scenes), which no orb-slam2 test or benchmark
#   evaluates on (they use TUM fr3/teddy, EuRoC V1_01, KITTI odometry 03 and synthetic sequences);
# - vocabulary/ORBvoc.txt: the file $ORB_VOCABULARY names (for example upstream's original ORBvoc.txt,
#   unpacked), which the image then uses instead of training one.
set -euo pipefail
context=${1:?usage: context.sh CONTEXT}
data=${SLAM_DATA:-../shared/data}
drive="$data/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync"
mkdir -p "$context/training" "$context/vocabulary"
for camera in image_00 image_01; do
  [ -d "$drive/$camera/data" ] || { echo "orb-slam2 context: no training images in $drive/$camera/data (SLAM_DATA)" >&2; exit 1; }
  for png in "$drive/$camera/data"/*.png; do cp "$png" "$context/training/${camera}_$(basename "$png")"; done
done
if [ -n "${ORB_VOCABULARY:-}" ]; then
  [ -f "$ORB_VOCABULARY" ] || { echo "orb-slam2 context: ORB_VOCABULARY=$ORB_VOCABULARY is not a file" >&2; exit 1; }
  cp "$ORB_VOCABULARY" "$context/vocabulary/ORBvoc.txt"
fi
