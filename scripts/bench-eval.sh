#!/bin/sh
# Benchmark of slam-eval file mode (issue 4): fr2_desk_ORB.txt against the full fr2/desk ground truth
# (20957 poses), APE + RPE in metres with --all-pairs; KITTI 00 with --kitti. The baseline, measured in the
# same run, is the time to just parse the two files. Writes bench/results/eval.json and prints a table.
# Usage: scripts/bench-eval.sh BUILD_DIR
set -eu
BUILD=${1:-build}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
DATA=${SLAM_DATA:-$ROOT/../shared/data}
OUT=$ROOT/bench/results/eval.json
mkdir -p "$ROOT/bench/results"
cmake --build "$BUILD" --target slam-eval slam-eval-bench >/dev/null

CASES=$("$BUILD/bin/slam-eval-bench" "$DATA" 21)

# The whole tool, process start included: median of 11 runs.
cli_ms() {
    python3 - "$@" <<'PY'
import subprocess, sys, time
t = []
for _ in range(11):
    s = time.perf_counter()
    subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t.append((time.perf_counter() - s) * 1000)
print("%.3f" % sorted(t)[len(t) // 2])
PY
}
TUM_CLI=$(cli_ms "$BUILD/bin/slam-eval" --json --gt "$DATA/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt" \
    --est "$DATA/estimates/fr2_desk_ORB.txt" --rpe-delta 1 --rpe-unit m --all-pairs)
KITTI_CLI=$(cli_ms "$BUILD/bin/slam-eval" --json --gt "$DATA/kitti/odometry/dataset/poses/00.txt" \
    --est "$DATA/estimates/KITTI_00_ORB.txt" --kitti)
TRUE_CLI=$(cli_ms /bin/true)

python3 - "$OUT" "$TUM_CLI" "$KITTI_CLI" "$TRUE_CLI" "$CASES" <<'PY'
import json, sys
out, tum_cli, kitti_cli, true_cli, cases = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4]), json.loads(sys.argv[5])
cases[0]["cli_ms"], cases[1]["cli_ms"] = tum_cli, kitti_cli
result = {"benchmark": "eval", "target": "fr2/desk case under 50 ms (evo documents 0.735 s for APE alone)",
          "process_start_ms": true_cli, "cases": cases}
json.dump(result, open(out, "w"), indent=1)
print("%-42s %9s %9s %9s %11s %9s %8s" % ("case", "parse ms", "metric ms", "total ms", "total/parse", "cli ms", "pairs"))
for c in cases:
    print("%-42s %9.2f %9.2f %9.2f %11.2f %9.2f %8d" % (c["case"], c["parse_ms"], c["metrics_ms"], c["total_ms"],
          c["total_over_parse"], c["cli_ms"], c["rpe_pairs"]))
print("(process start of /bin/true: %.2f ms; results in %s)" % (true_cli, out))
PY
