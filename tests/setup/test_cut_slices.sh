#!/usr/bin/env bash
# scripts/data/cut-slices.py, cutting the slices out of the slices themselves, gives them back unchanged
# (every window and frame range it applies holds exactly the frames the slices keep).
set -uo pipefail
data=${SLAM_DATA:-$1/../shared/data}
[ -d "$data" ] || { echo "skipped: needs $data (the dataset slices; set SLAM_DATA, see README \"Data\")"; exit 77; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 "$1/scripts/data/cut-slices.py" "$data" "$out/slices" || exit 1
diff -r -x README.md "$data" "$out/slices" && echo "ok    the slices cut from themselves are unchanged"
