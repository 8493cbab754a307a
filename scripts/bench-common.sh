# Sourced by the bench scripts (after their usage comment): strict mode, the build folder (the script's
# first argument, default build) and its bin/, the project root, the data folder (SLAM_DATA, default
# ../shared/data beside the root), bench/results/ made, a temporary folder `tmp` removed at exit, `cores`,
# the prefix that pins a command to 2 cores (empty without taskset), scripts/ on PYTHONPATH (bench_stats.py)
# and `need_data REL`, which prints $data/REL or stops the script when that folder is not there.
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
data=${SLAM_DATA:-$root/../shared/data}
bin=$build/bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cores="taskset -c 0,1" # frames/s on 2 cores
command -v taskset > /dev/null || cores=""
mkdir -p "$root/bench/results"
export PYTHONPATH="$root/scripts${PYTHONPATH:+:$PYTHONPATH}"
need_data() {
  [ -d "$data/$1" ] || { echo "$(basename "$0" .sh): $data/$1 is missing (README, 'Data')" >&2; exit 1; }
  echo "$data/$1"
}
