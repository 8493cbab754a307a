# Sourced by the bench scripts (after their usage comment): strict mode, the build folder (the script's
# first argument, default build) and its bin/, the project root, the data folder (SLAM_DATA, default
# ../shared/data beside the root), a temporary folder `tmp` removed at exit, and `cores`, the prefix that
# pins a command to 2 cores (empty without taskset).
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
data=${SLAM_DATA:-$root/../shared/data}
bin=$build/bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cores="taskset -c 0,1" # frames/s on 2 cores
command -v taskset > /dev/null || cores=""
