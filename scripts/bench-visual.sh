#!/usr/bin/env bash
# Visual odometry benchmark of orb: ATE per dataset and mode against each dataset's ground truth, frames/s
# from slam-run's per-frame compute time, and the response to brightness shifts and box blur (slam-fuzz)
# on TUM fr3/teddy. The baseline, measured in the same run, is orb without its bundle adjustment
# (ba_window=0): accuracy and speed are also given as ratios to it.
# Then the dark-window case of issue 22 (teddy, frames 60-89 darkened by -250; RGB-D): frames posed, the
# lost and relocalised events, and the per-frame time of lost frames against tracked frames of the same
# run (scripts/bench_lost_frames.py), over BENCH_REPEATS runs (default 3); keys "dark_window" and
# "noise_window" (the same frames under heavy noise instead).
# Usage: scripts/bench-visual.sh BUILD_DIR  -> bench/results/visual.json and a table on stdout.
# BENCH_VISUAL_ONLY=dark-window runs only that part (merged into an existing visual.json).
. "$(dirname "$0")/bench-common.sh"

dark_window() {
    [ -f "$tmp/teddy.slam" ] || "$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" > "$tmp/teddy.slam" 2> /dev/null
    # dark_window: frames 60-89 black (no ORB feature: lost frames only extract); noise_window: the same
    # frames under Gaussian noise of sd 120 (features everywhere, none of the scene's: every lost frame
    # tries its relocalisation candidates and fails).
    local name perturb
    for name in dark_window noise_window; do
        perturb='{"kind": "brightness", "delta": -250}'
        [ $name = noise_window ] && perturb='{"kind": "noise", "stddev": 120}'
        echo "{\"schema\": \"slamfuse.fuzz/1\", \"seed\": 1, \"rules\": [{\"kinds\": [\"camera\"],
               \"frames\": {\"ranges\": [[60, 89]]}, \"perturb\": [$perturb]}]}" > "$tmp/$name.json"
        "$bin/slam-fuzz" -c "$tmp/$name.json" < "$tmp/teddy.slam" > "$tmp/$name.slam"
        local outs=()
        for i in $(seq "${BENCH_REPEATS:-3}"); do
            $cores "$bin/slam-run" orb --param mode=rgbd < "$tmp/$name.slam" > "$tmp/${name}_$i.slam"
            outs+=("$tmp/${name}_$i.slam")
        done
        python3 "$root/scripts/bench_lost_frames.py" "$root/bench/results/visual.json" $name "${outs[@]}"
        rm -f "$tmp/$name.slam" "${outs[@]}"
    done
}
if [ "${BENCH_VISUAL_ONLY:-}" = dark-window ]; then
    dark_window
    exit 0
fi

"$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" > "$tmp/teddy.slam" 2> /dev/null
v101="$data/euroc/V1_01_easy"
"$bin/slam-convert" euroc "$v101" --groundtruth "$v101/mav0/state_groundtruth_estimate0/groundtruth_tum.txt" \
    > "$tmp/v101.slam" 2> /dev/null
"$bin/slam-convert" kitti "$data/kitti/odometry/dataset/sequences/03" > "$tmp/kitti03.slam" 2> /dev/null
# 600 frames at 20 Hz and 4 m/s: 120 m around a loop of radius 30 m (KITTI segments of 100 m).
"$bin/slam-convert" synthetic --sensors rgbd,stereo --frames 600 --trajectory loop --speed 4 --rate 20 \
    > "$tmp/synthetic.slam"

run() { # NAME STREAM ALIGN [slam-run args...]
    local name=$1 in=$2 align=$3
    shift 3
    $cores "$bin/slam-run" orb "$@" < "$tmp/$in.slam" > "$tmp/$name.slam"
    "$bin/slam-eval" --json --no-fail-events --align "$align" < "$tmp/$name.slam" > "$tmp/$name.json" || true
    "$bin/slam-eval" --json --no-fail-events --align origin < "$tmp/$name.slam" > "$tmp/$name.origin.json" || true
    if [ "$in" = synthetic ]; then
        "$bin/slam-eval" --json --no-fail-events --kitti < "$tmp/$name.slam" > "$tmp/$name.kitti.json" || true
    fi
}
for ba in 5 0; do
    run "teddy_rgbd_ba$ba" teddy se3 --param mode=rgbd --param ba_window=$ba
    run "teddy_mono_ba$ba" teddy sim3 --param mode=mono --param ba_window=$ba
    run "v101_stereo_ba$ba" v101 se3 --param mode=stereo --param ba_window=$ba
    run "kitti03_stereo_ba$ba" kitti03 se3 --param mode=stereo --param ba_window=$ba
    run "synthetic_rgbd_ba$ba" synthetic se3 --param mode=rgbd --param ba_window=$ba
    run "synthetic_stereo_ba$ba" synthetic se3 --param mode=stereo --param ba_window=$ba
done
run v101_mono_ba5 v101 sim3 --param mode=mono

# Perturbation response on teddy (RGB-D): brightness shift and box blur on the colour images.
for delta in -120 -60 60 120; do
    echo "{\"rules\": [{\"kinds\": [\"camera\"], \"perturb\": [{\"kind\": \"brightness\", \"delta\": $delta}]}]}" > "$tmp/f.json"
    "$bin/slam-fuzz" -c "$tmp/f.json" < "$tmp/teddy.slam" > "$tmp/teddy_b$delta.slam"
    run "brightness_$delta" "teddy_b$delta" se3 --param mode=rgbd
    rm "$tmp/teddy_b$delta.slam"
done
for k in 5 9 15; do
    echo "{\"rules\": [{\"kinds\": [\"camera\"], \"perturb\": [{\"kind\": \"blur\", \"k\": $k}]}]}" > "$tmp/f.json"
    "$bin/slam-fuzz" -c "$tmp/f.json" < "$tmp/teddy.slam" > "$tmp/teddy_k$k.slam"
    run "blur_$k" "teddy_k$k" se3 --param mode=rgbd
    rm "$tmp/teddy_k$k.slam"
done

python3 - "$tmp" "$root/bench/results/visual.json" <<'PY'
import json, os, sys
tmp, out = sys.argv[1], sys.argv[2]

def load(name, suffix=""):
    try:
        return json.load(open(os.path.join(tmp, name + suffix + ".json")))
    except (OSError, ValueError):
        return None

def row(name):
    j, o, k = load(name), load(name, ".origin"), load(name, ".kitti")
    if j is None or "ape" not in j:
        return {"poses": 0}
    r = {"poses": j["pairs"], "ate_m": j["ape"]["trans"]["rmse"], "align": j["alignment"]["method"],
         "scale": j["alignment"].get("scale"),
         "max_from_start_m": o["ape"]["trans"]["max"] if o and "ape" in o else None,
         "fps": j["timing"]["fps"], "compute_ms_median": j["timing"]["compute_ms"]["median"],
         "lost": sum(1 for e in j.get("events", []) if e["kind"] == "tracking-lost"),
         "keyframes": sum(1 for e in j.get("events", []) if e["kind"] == "keyframe")}
    if k and "kitti" in k:
        r["drift_pct"] = k["kitti"]["t_err_pct"]
        r["drift_deg_per_100m"] = k["kitti"]["r_err_deg_per_100m"]
    return r

runs = {}
for base in ["teddy_rgbd", "teddy_mono", "v101_stereo", "kitti03_stereo", "synthetic_rgbd", "synthetic_stereo"]:
    with_ba, without = row(base + "_ba5"), row(base + "_ba0")
    if with_ba.get("ate_m") and without.get("ate_m"):
        with_ba["ate_vs_no_ba"] = with_ba["ate_m"] / without["ate_m"]
        with_ba["fps_vs_no_ba"] = with_ba["fps"] / without["fps"]
    runs[base] = with_ba
    runs[base + "_no_ba"] = without
runs["v101_mono"] = row("v101_mono_ba5")
clean = runs["teddy_rgbd"].get("ate_m")
response = {}
for name in ["brightness_-120", "brightness_-60", "brightness_60", "brightness_120", "blur_5", "blur_9", "blur_15"]:
    r = row(name)
    if clean and r.get("ate_m"):
        r["ate_vs_clean"] = r["ate_m"] / clean
    response[name] = r
result = {"nproc": os.cpu_count(), "load_avg": os.getloadavg(), "runs": runs, "teddy_rgbd_response": response}
json.dump(result, open(out, "w"), indent=2)

def f(v, fmt):
    return format(v, fmt) if isinstance(v, (int, float)) else "-"

print(f"{'run':<24} {'poses':>5} {'ATE m':>8} {'align':>5} {'max0 m':>7} {'drift %':>7} {'fps':>6} {'lost':>4} {'kf':>4}")
for name, r in list(runs.items()) + list(response.items()):
    print(f"{name:<24} {r.get('poses', 0):>5} {f(r.get('ate_m'), '8.4f')} {r.get('align', '-'):>5}"
          f" {f(r.get('max_from_start_m'), '7.4f')} {f(r.get('drift_pct'), '7.2f')} {f(r.get('fps'), '6.1f')}"
          f" {r.get('lost', '-'):>4} {r.get('keyframes', '-'):>4}")
PY
dark_window
