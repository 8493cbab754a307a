#!/usr/bin/env bash
# The adapter package out of tree: configure slamfuse with SLAMFUSE_ADAPTER_ONLY (nothing but the adapter
# library: no CLI11, OpenCV or PCL is found), install it, build examples/adapter against it with
# find_package(slamfuse), and drive that adapter with slam-run: its poses are the ground truth (lag 0), so
# slam-eval's APE is 0; lag=3 gives a non-zero error; a bad parameter is refused with its reason.
# Usage: adapter_package.sh SOURCE_DIR BIN_DIR
set -euo pipefail
src=$1 bin=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake -S "$src" -B "$work/build" -DSLAMFUSE_ADAPTER_ONLY=ON -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_INSTALL_PREFIX="$work/prefix" > "$work/configure.log"
if grep -qiE 'opencv|pcl|cli11' "$work/build/CMakeCache.txt"; then
  echo "FAIL: the adapter-only configure looked for OpenCV, PCL or CLI11"; exit 1
fi
cmake --build "$work/build" -j "$(nproc)" > "$work/build.log"
cmake --install "$work/build" > "$work/install.log"
test -f "$work/prefix/lib/cmake/slamfuse/slamfuseConfig.cmake"
test -f "$work/prefix/include/slamfuse/run/adapter.hpp"
cmake -S "$src/examples/adapter" -B "$work/example" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/example-configure.log"
cmake --build "$work/example" > "$work/example-build.log"
adapter="$work/example/echo-adapter"
"$adapter" --list | grep -q '^echo-gt: '
"$adapter" --list | grep -q 'lag = 0 (integer in \[0, 1000\])'

"$bin/slam-convert" synthetic --sensors imu --frames 40 --seed 5 -o "$work/in.slf"
"$bin/slam-run" echo-gt --exec "$adapter" -i "$work/in.slf" -o "$work/out.slf"
"$bin/slam-eval" --json -i "$work/out.slf" > "$work/eval.json"
# lag 0: the ground truth itself (APE 0); lag 3: each pose is three frames late (a real error).
ape() { python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["ape"]["trans"]["rmse"])' "$1"; }
python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) < 1e-9 else 1)' "$(ape "$work/eval.json")" \
  || { echo "FAIL: APE $(ape "$work/eval.json") through echo-gt lag=0"; exit 1; }
"$bin/slam-run" echo-gt --exec "$adapter" --param lag=3 -i "$work/in.slf" -o "$work/lag.slf"
"$bin/slam-eval" --json -i "$work/lag.slf" > "$work/lag.json"
python3 -c 'import sys; sys.exit(0 if float(sys.argv[1]) > 1e-3 else 1)' "$(ape "$work/lag.json")" \
  || { echo "FAIL: APE $(ape "$work/lag.json") through echo-gt lag=3"; exit 1; }
set +e
"$bin/slam-run" echo-gt --exec "$adapter" --param lag=-1 -i "$work/in.slf" -o "$work/bad.slf" 2> "$work/bad.err"
code=$?
set -e
grep -q "parameter lag = '-1' is out of range \[0, 1000\]" "$work/bad.err" || { cat "$work/bad.err"; exit 1; }
[ "$code" -ne 0 ] || { echo "FAIL: a bad parameter was accepted"; exit 1; }
echo "adapter package: built out of tree, served echo-gt, APE 0; bad parameter refused (exit $code)"
