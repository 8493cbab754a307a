#!/usr/bin/env bash
# RGB-D benchmark of rgbd-odometry and kinfu: ATE after SE(3) alignment on TUM fr3/teddy and a 200 m
# synthetic RGB-D sequence against each one's ground truth (and drift per 100 m on the latter), frames/s on 2 cores from slam-run's per-frame compute
# time, and rgbd-odometry's response to brightness shifts and box blur (slam-fuzz) on teddy.
# The baseline, measured in the same run on the same frames, is the same OpenCV odometry frame to frame
# (kf_translation=0 kf_rotation=0: every frame a keyframe): accuracy and speed are also given as ratios to it.
# Usage: scripts/bench-rgbd.sh BUILD_DIR  -> bench/results/rgbd.json and a table on stdout.
. "$(dirname "$0")/bench-common.sh"

"$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" > "$tmp/teddy.slam" 2> /dev/null
# 3000 frames at 30 Hz and 2 m/s: 200 m around a loop of radius 30 m (a lap and a twelfth), for ATE and
# the drift per 100 m (KITTI segment errors over its 100 m segments).
synthetic_args="synthetic --sensors rgbd --frames 3000 --speed 2 --rate 30 --size 30"
"$bin/slam-convert" $synthetic_args > "$tmp/synthetic.slam"

run() { # NAME STREAM ALGORITHM [slam-run args...]
    local name=$1 in=$2
    shift 2
    $cores "$bin/slam-run" "$@" < "$tmp/$in.slam" > "$tmp/$name.slam"
    "$bin/slam-eval" --json --no-fail-events --align se3 < "$tmp/$name.slam" > "$tmp/$name.json" || true
    if [ "$in" = synthetic ]; then
        "$bin/slam-eval" --json --no-fail-events --kitti < "$tmp/$name.slam" > "$tmp/$name.kitti.json" || true
        "$bin/slam-eval" --json --no-fail-events --align origin < "$tmp/$name.slam" > "$tmp/$name.origin.json" || true
    fi
    rm -f "$tmp/$name.slam"
}
for method in rgbd icp rgbd-icp fast-icp; do
    run "teddy_$method" teddy rgbd-odometry --param method=$method
    run "teddy_${method}_f2f" teddy rgbd-odometry --param method=$method --param kf_translation=0 \
        --param kf_rotation=0
done
run synthetic_rgbd synthetic rgbd-odometry
run synthetic_rgbd_f2f synthetic rgbd-odometry --param kf_translation=0 --param kf_rotation=0
run teddy_kinfu teddy kinfu
run synthetic_kinfu synthetic kinfu
rm -f "$tmp/synthetic.slam"

fuzz() { # NAME PERTURBATION-JSON
    printf '{"rules": [{"kinds": ["camera"], "perturb": [%s]}]}\n' "$2" > "$tmp/$1.fuzz.json"
    "$bin/slam-fuzz" -c "$tmp/$1.fuzz.json" < "$tmp/teddy.slam" > "$tmp/$1.in.slam"
    $cores "$bin/slam-run" rgbd-odometry < "$tmp/$1.in.slam" > "$tmp/$1.slam"
    "$bin/slam-eval" --json --no-fail-events --align se3 < "$tmp/$1.slam" > "$tmp/$1.json" || true
}
for d in -100 -50 50 100; do fuzz "brightness_$d" "{\"kind\": \"brightness\", \"delta\": $d}"; done
for k in 3 7 15 31; do fuzz "blur_$k" "{\"kind\": \"blur\", \"k\": $k}"; done

python3 - "$tmp" "$root/bench/results/rgbd.json" "$synthetic_args" <<'PY'
import json, os, sys
tmp, out = sys.argv[1], sys.argv[2]
def row(name):
    try:
        j = json.load(open(os.path.join(tmp, name + ".json")))
    except (OSError, ValueError):
        return {"frames": 0, "ate_se3_m": None, "fps": None, "lost_events": None, "keyframes": None}
    ev = j.get("events", [])
    return {
        "frames": j.get("pairs", 0),
        "ate_se3_m": j["ape"]["trans"]["rmse"] if "ape" in j else None,
        "rpe_trans_m": j["rpe"]["trans"]["rmse"] if "rpe" in j else None,
        "fps": j["timing"]["fps"],
        "compute_ms_median": j["timing"]["compute_ms"]["median"],
        "lost_events": sum(1 for e in ev if e["kind"] == "tracking-lost"),
        "keyframes": sum(1 for e in ev if e["kind"] == "keyframe"),
        **drift(name),
    }
def drift(name):
    # Synthetic runs only: KITTI segment errors over the 100 m segments (translation % and deg per 100 m)
    # and the largest distance from the ground truth without alignment (both start at the first body).
    try:
        k = json.load(open(os.path.join(tmp, name + ".kitti.json")))["kitti"]["per_length"][0]
        o = json.load(open(os.path.join(tmp, name + ".origin.json")))["ape"]["trans"]["max"]
    except (OSError, ValueError, KeyError, IndexError, TypeError):
        return {}
    return {"drift_pct_per_100m": k["t_err_pct"], "drift_deg_per_100m": k["r_err_deg_per_100m"],
            "segments_100m": k["segments"], "max_unaligned_m": o}
def ratio(a, b):
    return a / b if a is not None and b else None
runs = {}
for seq, methods in [("teddy", ["rgbd", "icp", "rgbd-icp", "fast-icp"]), ("synthetic", ["rgbd"])]:
    for m in methods:
        r, base = row(f"{seq}_{m}"), row(f"{seq}_{m}_f2f")
        r["baseline_f2f"] = base
        r["ate_vs_f2f"] = ratio(r["ate_se3_m"], base["ate_se3_m"])
        r["fps_vs_f2f"] = ratio(r["fps"], base["fps"])
        runs[f"{seq} rgbd-odometry {m}"] = r
k = row("teddy_kinfu")
k["fps_vs_rgbd_f2f"] = ratio(k["fps"], runs["teddy rgbd-odometry rgbd"]["baseline_f2f"]["fps"])
k["ate_vs_rgbd_f2f"] = ratio(k["ate_se3_m"], runs["teddy rgbd-odometry rgbd"]["baseline_f2f"]["ate_se3_m"])
runs["teddy kinfu"] = k
k = row("synthetic_kinfu")
k["ate_vs_rgbd_f2f"] = ratio(k["ate_se3_m"], runs["synthetic rgbd-odometry rgbd"]["baseline_f2f"]["ate_se3_m"])
k["fps_vs_rgbd_f2f"] = ratio(k["fps"], runs["synthetic rgbd-odometry rgbd"]["baseline_f2f"]["fps"])
runs["synthetic kinfu"] = k
clean = runs["teddy rgbd-odometry rgbd"]
perturb = {"brightness delta 0 / blur k 1": clean}
for d in [-100, -50, 50, 100]:
    perturb[f"brightness delta {d}"] = row(f"brightness_{d}")
for kk in [3, 7, 15, 31]:
    perturb[f"blur k {kk}"] = row(f"blur_{kk}")
for r in perturb.values():
    r["ate_vs_clean"] = ratio(r["ate_se3_m"], clean["ate_se3_m"])
result = {"teddy": "TUM fr3/teddy slice (157 frames)", "synthetic": "slam-convert " + sys.argv[3],
          "drift": "KITTI segment errors over the 100 m segments of the synthetic runs",
          "nproc": os.cpu_count(), "runs": runs,
          "perturbation_rgbd_odometry": perturb}
json.dump(result, open(out, "w"), indent=2)
f = lambda x, p=4: "-" if x is None else f"{x:.{p}f}"
print(f"{'run':<30} {'frames':>6} {'ATE m':>8} {'lost':>5} {'kf':>4} {'fps':>6} {'ATE/f2f':>8} {'fps/f2f':>8}"
      f" {'%/100m':>7} {'deg/100m':>8}")
for name, r in runs.items():
    print(f"{name:<30} {r['frames']:>6} {f(r['ate_se3_m'])} {r['lost_events']!s:>5} {r['keyframes']!s:>4} "
          f"{f(r['fps'], 1):>6} {f(r.get('ate_vs_f2f', r.get('ate_vs_rgbd_f2f')), 2):>8} "
          f"{f(r.get('fps_vs_f2f', r.get('fps_vs_rgbd_f2f')), 2):>8} {f(r.get('drift_pct_per_100m'), 2):>7} "
          f"{f(r.get('drift_deg_per_100m'), 2):>8}")
print(f"\n{'rgbd-odometry on teddy, perturbed':<34} {'frames':>6} {'ATE m':>8} {'lost':>5} {'ATE/clean':>9}")
for name, r in perturb.items():
    print(f"{name:<34} {r['frames']:>6} {f(r['ate_se3_m'])} {r['lost_events']!s:>5} {f(r['ate_vs_clean'], 2):>9}")
PY
