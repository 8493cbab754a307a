#!/usr/bin/env bash
# The flat-ground diagnosis of images/kiss-icp/README.md: builds flat_ground.cpp inside slamfuse/kiss-icp,
# generates the synthetic sequences with slam-convert and prints every figure of the README's table.
# Usage: images/kiss-icp/diagnosis/run.sh BUILD_DIR   (needs the image: make image-kiss-icp; ~5 min, 1 core)
set -euo pipefail
cd "$(dirname "$0")"
bin=$(cd "${1:?usage: run.sh BUILD_DIR}" && pwd)/bin
DOCKER_HOST=$(../../../scripts/docker/host.sh "$bin/../docker")
export DOCKER_HOST
work=$(mktemp -d /tmp/kiss-flat-ground.XXXXXX)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/build" && chmod -R a+rwX "$work"
in_image() { docker run --rm --network none --cpus 1 -v "$PWD:/diag:ro" -v "$work:/work" slamfuse/kiss-icp "$@"; }
in_image bash -c 'cmake -S /diag -B /work/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=/opt/slamfuse \
  -DUSE_CCACHE=OFF > /work/build.log && cmake --build /work/build -j1 >> /work/build.log' ||
  { tail -20 "$work/build.log" >&2; exit 1; }
synthetic() { # NAME slam-convert-synthetic-args...
  "$bin/slam-convert" synthetic --sensors lidar --frames 100 --seed 3 "${@:2}" -o "$work/$1.slf" 2> /dev/null
  chmod a+r "$work/$1.slf"
}
synthetic corridor64 --trajectory corridor --speed 10 --beams 64 --fov-up 2 --fov-down -24.8
synthetic corridor16 --trajectory corridor --speed 10 --beams 16
synthetic loop64 --beams 64
synthetic corridor64-up --trajectory corridor --speed 10 --beams 64 --fov-up 15 --fov-down 0
run() { printf '%-40s ' "$1 ${*:2}"; in_image /work/build/flat_ground "/work/$1.slf" "${@:2}"; }
run corridor64 library
run corridor64
for variant in ground_cut=-1.3 kernel=0.3333 nodeskew sigma=1 sigma=5 max_range=30 voxel=2 oracle; do
  run corridor64 "$variant"
done
run corridor16
run corridor16 ground_cut=-1.3
run loop64
run loop64 ground_cut=-1.3
run corridor64-up
run corridor64 pair=10
run corridor64 pair=10 ground_cut=-1.3
