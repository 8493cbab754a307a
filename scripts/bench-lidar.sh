#!/usr/bin/env bash
# LiDAR odometry benchmark on the 40-frame KITTI raw slice: accuracy of kiss and the PCL baselines against
# the OXTS ground truth, and frames/s from slam-run's Timing records, all in the same run; the speed
# baseline is PCL GICP frame to frame on the same scans.
# Usage: scripts/bench-lidar.sh BUILD_DIR  -> bench/results/lidar.json and a table on stdout.
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
data=${SLAM_DATA:-$root/../shared/data}
bin=$build/bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bin/slam-convert" kitti --no-images "$data/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync" > "$tmp/kitti.slam"

# The Velodyne stamps of this drive trail the OXTS ones by ~18 ms: pair each scan with its own frame.
run() { # NAME ALGORITHM [slam-run args...]
    local name=$1
    shift
    "$bin/slam-run" "$@" < "$tmp/kitti.slam" > "$tmp/$name.slam"
    "$bin/slam-eval" --json --associate nearest --max-dt 0.03 --align se3 < "$tmp/$name.slam" > "$tmp/$name.se3.json"
    "$bin/slam-eval" --json --associate nearest --max-dt 0.03 --align none < "$tmp/$name.slam" > "$tmp/$name.none.json"
}
run kiss kiss
run gicp_map gicp
run ndt_map ndt
run gicp_frame gicp --param target=frame

mkdir -p "$root/bench/results"
python3 - "$tmp" "$root/bench/results/lidar.json" <<'PY'
import json, os, sys
tmp, out = sys.argv[1], sys.argv[2]
rows = {}
for name in ["kiss", "gicp_map", "ndt_map", "gicp_frame"]:
    se3 = json.load(open(os.path.join(tmp, name + ".se3.json")))
    raw = json.load(open(os.path.join(tmp, name + ".none.json")))
    rows[name] = {
        "frames": se3["pairs"],
        "ate_se3_m": se3["ape"]["trans"]["rmse"],
        "ate_unaligned_m": raw["ape"]["trans"]["rmse"],
        "rpe_trans_m": se3["rpe"]["trans"]["rmse"],
        "rpe_rot_deg": se3["rpe"]["rot_deg"]["rmse"],
        "fps": se3["timing"]["fps"],
        "compute_ms_median": se3["timing"]["compute_ms"]["median"],
        "lost_events": sum(1 for e in se3.get("events", []) if e["kind"] == "tracking-lost"),
    }
base = rows["gicp_frame"]["fps"]
for r in rows.values():
    r["fps_vs_gicp_frame"] = r["fps"] / base if base else None
result = {"dataset": "kitti raw 2011_09_26_drive_0013_sync, 40 frames", "nproc": os.cpu_count(), "runs": rows}
json.dump(result, open(out, "w"), indent=2)
print(f"{'run':<12} {'frames':>6} {'ATE se3 m':>10} {'ATE raw m':>10} {'RPE m':>8} {'RPE deg':>8} {'fps':>7} {'x gicp-f2f':>10}")
for name, r in rows.items():
    print(f"{name:<12} {r['frames']:>6} {r['ate_se3_m']:>10.3f} {r['ate_unaligned_m']:>10.3f} {r['rpe_trans_m']:>8.3f}"
          f" {r['rpe_rot_deg']:>8.3f} {r['fps']:>7.1f} {r['fps_vs_gicp_frame']:>10.2f}")
PY
