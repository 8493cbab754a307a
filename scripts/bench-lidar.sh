#!/usr/bin/env bash
# LiDAR odometry benchmark.
# 1. The 40-frame KITTI raw slice: accuracy of kiss, loam and the PCL baselines against the OXTS ground truth, and
#    frames/s from slam-run's Timing records, all in the same run; the speed baseline is PCL GICP frame to
#    frame on the same scans.
# 2. Synthetic 1 km sequences (slam-convert synthetic, corridor at 10 m/s, 1000 frames; HDL-64-like and
#    16-beam): KITTI segment errors (slam-eval --kitti) of kiss, loam and ndt.
# 3. Perturbations of the KITTI slice (slam-fuzz): ATE after SE(3) alignment of kiss, loam and ndt as LiDAR point
#    dropout and range noise grow.
# Usage: scripts/bench-lidar.sh BUILD_DIR  -> bench/results/lidar.json and tables on stdout.
# SYNTH_FRAMES (default 1000) shortens the synthetic sequences for a quick check.
. "$(dirname "$0")/bench-common.sh"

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
run loam loam
run gicp_map gicp
run ndt_map ndt
run gicp_frame gicp --param target=frame

# Synthetic 1 km: the generator's exact trajectory is the ground truth (same stamps: frame association).
frames=${SYNTH_FRAMES:-1000}
synth() { # NAME [slam-convert synthetic args...]
    local name=$1
    shift
    "$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames "$frames" "$@" \
        > "$tmp/$name.slam"
    for alg in kiss loam ndt; do
        "$bin/slam-run" "$alg" < "$tmp/$name.slam" > "$tmp/$name.$alg.slam"
        "$bin/slam-eval" --json --kitti --align se3 < "$tmp/$name.$alg.slam" > "$tmp/$name.$alg.json"
    done
}
synth hdl64 --beams 64 --fov-up 2 --fov-down -24.8
synth vlp16 --beams 16

# Perturbations of the KITTI slice.
perturb() { # NAME KIND PARAM VALUE
    printf '{"seed": 7, "rules": [{"kinds": "lidar", "perturb": [{"kind": "%s", "%s": %s}]}]}\n' "$2" "$3" "$4" \
        > "$tmp/$1.fuzz.json"
    "$bin/slam-fuzz" -c "$tmp/$1.fuzz.json" < "$tmp/kitti.slam" > "$tmp/$1.slam"
    for alg in kiss loam ndt; do
        "$bin/slam-run" "$alg" < "$tmp/$1.slam" > "$tmp/$1.$alg.slam"
        "$bin/slam-eval" --json --associate nearest --max-dt 0.03 --align se3 < "$tmp/$1.$alg.slam" \
            > "$tmp/$1.$alg.json"
    done
}
for p in 0.3 0.6 0.9; do perturb "dropout_$p" dropout probability "$p"; done
for s in 0.05 0.1 0.2; do perturb "range_noise_$s" range_noise stddev_m "$s"; done

python3 - "$tmp" "$root/bench/results/lidar.json" <<'PY'
import json, os, sys
tmp, out = sys.argv[1], sys.argv[2]
rows = {}
for name in ["kiss", "loam", "gicp_map", "ndt_map", "gicp_frame"]:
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
def metrics(name):  # None where a run left no trajectory to evaluate (every scan lost)
    j = json.load(open(os.path.join(tmp, name + ".json")))
    k = j.get("kitti") or {}
    return {"frames": j.get("pairs", 0), "ate_se3_m": (j.get("ape") or {}).get("trans", {}).get("rmse"),
            "t_err_pct": k.get("t_err_pct"), "r_err_deg_per_100m": k.get("r_err_deg_per_100m"),
            "segments": k.get("segments"), "fps": j["timing"]["fps"]}
def fmt(x, f="{:.3f}"):
    return f.format(x) if x is not None else "-"
synthetic = {s: {a: metrics(f"{s}.{a}") for a in ["kiss", "loam", "ndt"]} for s in ["hdl64", "vlp16"]}
perturbations = {}
for name in ["dropout_0.3", "dropout_0.6", "dropout_0.9", "range_noise_0.05", "range_noise_0.1", "range_noise_0.2"]:
    perturbations[name] = {a: metrics(f"{name}.{a}")["ate_se3_m"] for a in ["kiss", "loam", "ndt"]}
result = {"dataset": "kitti raw 2011_09_26_drive_0013_sync, 40 frames", "nproc": os.cpu_count(), "runs": rows,
          "synthetic": {"sequence": "slam-convert synthetic --trajectory corridor --speed 10", "runs": synthetic},
          "perturbations_ate_se3_m": perturbations}
json.dump(result, open(out, "w"), indent=2)
print(f"{'run':<12} {'frames':>6} {'ATE se3 m':>10} {'ATE raw m':>10} {'RPE m':>8} {'RPE deg':>8} {'fps':>7} {'x gicp-f2f':>10}")
for name, r in rows.items():
    print(f"{name:<12} {r['frames']:>6} {r['ate_se3_m']:>10.3f} {r['ate_unaligned_m']:>10.3f} {r['rpe_trans_m']:>8.3f}"
          f" {r['rpe_rot_deg']:>8.3f} {r['fps']:>7.1f} {r['fps_vs_gicp_frame']:>10.2f}")
print()
print(f"{'synthetic':<14} {'frames':>6} {'ATE se3 m':>10} {'t_err %':>8} {'r deg/100m':>10} {'fps':>6}")
for seq, algs in synthetic.items():
    for alg, r in algs.items():
        t = f"{r['t_err_pct']:.3f}" if r["t_err_pct"] is not None else "-"
        rr = f"{r['r_err_deg_per_100m']:.3f}" if r["r_err_deg_per_100m"] is not None else "-"
        print(f"{seq + ' ' + alg:<14} {r['frames']:>6} {fmt(r['ate_se3_m']):>10} {t:>8} {rr:>10} {r['fps']:>6.1f}")
print()
print(f"{'perturbation':<18} {'kiss ATE m':>10} {'loam ATE m':>10} {'ndt ATE m':>10}")
print(f"{'none':<18} {rows['kiss']['ate_se3_m']:>10.3f} {rows['loam']['ate_se3_m']:>10.3f} {rows['ndt_map']['ate_se3_m']:>10.3f}")
for name, r in perturbations.items():
    print(f"{name:<18} {fmt(r['kiss']):>10} {fmt(r['loam']):>10} {fmt(r['ndt']):>10}")
PY
