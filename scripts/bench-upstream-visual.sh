#!/usr/bin/env bash
# The visual seed systems themselves (in their images, through slam-run --image) beside the built-in `orb`,
# in one run on this machine: ORB-SLAM2 vs orb in each mode, LSD-SLAM vs orb mono.
#   teddy_rgbd       TUM fr3/teddy slice (157 frames), RGB-D, ATE after SE(3)
#   teddy_mono       the same, its RGB camera only (LSD-SLAM too), ATE after Sim(3) (monocular scale)
#   euroc_stereo     EuRoC V1_01 slice (30 pairs, the drone at rest), stereo, SE(3)
#   kitti03_stereo   KITTI odometry 03 slice (5 pairs, 3.85 m), stereo, SE(3)
#   synthetic_rgbd   `slam-convert synthetic --sensors rgbd,stereo --trajectory loop --speed 4 --rate 20`,
#   synthetic_stereo SYNTH_FRAMES frames (default 600: 120 m of a 30 m-radius loop), SE(3), and the drift:
#                    slam-eval --kitti's segment errors (translation % and rotation deg per 100 m, over the
#                    100 m segments: needs SYNTH_FRAMES >= 500)
#   synthetic_mono   the same loop, its RGB camera only (--sensors rgbd): ORB-SLAM2, LSD-SLAM and orb in mono,
#                    Sim(3), the drift after Sim(3) (one scale for the whole run)
#   synthetic_side   the same 120 m with the camera looking sideways (--camera-yaw 90, into the loop) at
#                    40 Hz (2 x SYNTH_FRAMES frames, 0.1 m a frame): the motion LSD-SLAM's initialisation
#                    wants (images/lsd-slam/README.md), mono as synthetic_mono
# Every run REPEATS times (default 3: ORB-SLAM2 and LSD-SLAM run mapping in threads of their own and are not
# deterministic; orb's figures repeat too, for its timing spread). Per run: poses evaluated (the final,
# keyframe-optimised ones when a run has them), ATE, per-frame compute (median, p95: slam-run's timing
# records, the algorithm's processing alone), CPU ms a frame (every thread), peak memory (an image's: its
# adapter in the container; a built-in's: slam-run's whole process, the mapped input included: not
# comparable). Speed as ratios in the same run: orb median / upstream median (below 1: orb is faster).
# Usage: scripts/bench-upstream-visual.sh BUILD_DIR -> bench/results/upstream-visual.json and tables on
# stdout (Markdown). Needs the images (make image-orb-slam2 image-lsd-slam).
. "$(dirname "$0")/bench-common.sh"
DOCKER_HOST=$("$root/scripts/docker/host.sh" "$build/docker")
export DOCKER_HOST
repeats=${REPEATS:-3}
frames=${SYNTH_FRAMES:-600}
teddy=$(need_data tum/rgbd_dataset_freiburg3_teddy)
euroc=$(need_data euroc/V1_01_easy)
kitti=$(need_data kitti/odometry/dataset/sequences/03)
"$bin/slam-convert" tum "$teddy" -o "$tmp/teddy.slf" 2> /dev/null
"$bin/slam-convert" euroc "$euroc" --groundtruth "$euroc/mav0/state_groundtruth_estimate0/groundtruth_tum.txt" \
  -o "$tmp/euroc.slf" 2> /dev/null
"$bin/slam-convert" kitti "$kitti" -o "$tmp/kitti03.slf" 2> /dev/null
"$bin/slam-convert" synthetic --sensors rgbd,stereo --frames "$frames" --trajectory loop --speed 4 --rate 20 \
  --quiet -o "$tmp/synthetic.slf"
"$bin/slam-convert" synthetic --sensors rgbd --frames "$frames" --trajectory loop --speed 4 --rate 20 \
  --quiet -o "$tmp/synthetic_mono.slf"
"$bin/slam-convert" synthetic --sensors rgbd --frames $((2 * frames)) --trajectory loop --speed 4 --rate 40 \
  --camera-yaw 90 --quiet -o "$tmp/synthetic_side.slf"

# CASE INPUT ALIGN, then per algorithm LABEL=slam-run arguments (an image's name: its image is used).
cases=(
  "teddy_rgbd teddy se3|orb-slam2=orb-slam2 --param mode=rgbd|orb=orb --param mode=rgbd"
  "teddy_mono teddy sim3|orb-slam2=orb-slam2 --param mode=mono|lsd-slam=lsd-slam|orb=orb --param mode=mono"
  "euroc_stereo euroc se3|orb-slam2=orb-slam2 --param mode=stereo|orb=orb --param mode=stereo"
  "kitti03_stereo kitti03 se3|orb-slam2=orb-slam2 --param mode=stereo|orb=orb --param mode=stereo"
  "synthetic_rgbd synthetic se3|orb-slam2=orb-slam2 --param mode=rgbd|orb=orb --param mode=rgbd"
  "synthetic_stereo synthetic se3|orb-slam2=orb-slam2 --param mode=stereo|orb=orb --param mode=stereo"
  "synthetic_mono synthetic_mono sim3|orb-slam2=orb-slam2 --param mode=mono|lsd-slam=lsd-slam|orb=orb --param mode=mono"
  "synthetic_side synthetic_side sim3|orb-slam2=orb-slam2 --param mode=mono|lsd-slam=lsd-slam|orb=orb --param mode=mono"
)
for r in $(seq 1 "$repeats"); do
  for c in "${cases[@]}"; do
    IFS='|' read -r -a parts <<< "$c"
    read -r name input align <<< "${parts[0]}"
    for a in "${parts[@]:1}"; do
      label=${a%%=*}
      read -r -a args <<< "${a#*=}"
      image=()
      docker image inspect "slamfuse/${args[0]}" > /dev/null 2>&1 && image=(--image "slamfuse/${args[0]}")
      echo "bench-upstream-visual: $label on $name, repeat $r of $repeats" >&2
      out="$tmp/$name.$label.$r"
      "$bin/slam-run" "${args[@]}" "${image[@]}" --quiet < "$tmp/$input.slf" > "$out.slf" 2> "$out.err" ||
        echo "bench-upstream-visual: $label on $name: $(tail -n 1 "$out.err")" >&2
      "$bin/slam-eval" --json --no-fail-events --align "$align" -i "$out.slf" > "$out.json" 2> /dev/null || true
      if [[ "$input" == synthetic* ]]; then
        "$bin/slam-eval" --json --no-fail-events --kitti --align "$align" -i "$out.slf" > "$out.kitti.json" 2> /dev/null || true
      fi
    done
  done
done

python3 - "$tmp" "$root/bench/results/upstream-visual.json" "$repeats" "$frames" "${cases[@]}" <<'PY'
import json, os, sys
from bench_stats import get, load_json, spread
tmp, out, repeats, frames, cases = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:]
def load(name):
    return load_json(tmp, name)
metrics = {"poses_evaluated": ("pairs",), "ate_m": ("ape", "trans", "rmse"),
           "compute_ms_median": ("timing", "compute_ms", "median"), "compute_ms_p95": ("timing", "compute_ms", "p95"),
           "cpu_ms_median": ("timing", "cpu_ms", "median"), "peak_rss_mb": ("memory", "peak_rss_mb")}
drift = {"t_err_pct": ("kitti", "t_err_pct"), "r_err_deg_per_100m": ("kitti", "r_err_deg_per_100m"),
         "kitti_segments": ("kitti", "segments")}
result = {"datasets": {"teddy": "tum rgbd_dataset_freiburg3_teddy (the shared slice, 157 frames)",
                       "euroc": "euroc V1_01_easy (the shared slice, 30 pairs)",
                       "kitti03": "kitti odometry sequence 03 (the shared slice, 5 pairs)",
                       "synthetic": f"slam-convert synthetic --sensors rgbd,stereo --frames {frames} --trajectory loop "
                                    f"--speed 4 --rate 20 ({frames / 20 * 4:.0f} m)",
                       "synthetic_mono": f"slam-convert synthetic --sensors rgbd --frames {frames} --trajectory loop "
                                         f"--speed 4 --rate 20 (its RGB camera)",
                       "synthetic_side": f"slam-convert synthetic --sensors rgbd --frames {2 * frames} --trajectory loop "
                                         f"--speed 4 --rate 40 --camera-yaw 90 (its RGB camera, looking sideways)"},
          "repeats": repeats, "cases": {}, "nproc": os.cpu_count()}
for c in cases:
    head, *algs = c.split("|")
    name, data, align = head.split()
    runs = {}
    for a in (x.split("=")[0] for x in algs):
        js = [load(f"{name}.{a}.{r}.json") for r in range(1, repeats + 1)]
        runs[a] = {k: spread([get(j, *p) for j in js]) for k, p in metrics.items()}
        if data.startswith("synthetic"):
            ks = [load(f"{name}.{a}.{r}.kitti.json") for r in range(1, repeats + 1)]
            runs[a].update({k: spread([get(j, *p) for j in ks]) for k, p in drift.items()})
    ratios = {}
    for a in runs:
        if a != "orb":
            for k in ("compute_ms_median", "cpu_ms_median"):
                o, u = runs["orb"][k], runs[a][k]
                ratios.setdefault(k, {})[f"orb/{a}"] = o["median"] / u["median"] if o and u and u["median"] else None
    result["cases"][name] = {"dataset": data, "align": align, "runs": runs, "ratios": ratios}
result["load_average_1min_at_end"] = os.getloadavg()[0]
json.dump(result, open(out, "w"), indent=2)
def sp(s, fmt="{:.3f}"):
    if not s:
        return "-"
    if s["min"] == s["max"]:
        return fmt.format(s["median"])
    return f"{fmt.format(s['median'])} ({fmt.format(s['min'])}-{fmt.format(s['max'])})"
print(f"{repeats} repeats: median (min-max); ATE after SE(3), Sim(3) for mono; RSS: not comparable (see the script)")
print("| case | algorithm | poses | ATE m | compute ms/frame | p95 ms | CPU ms/frame | RSS MiB | drift %/100 m | deg/100 m |")
print("|---|---|---|---|---|---|---|---|---|---|")
for name, c in result["cases"].items():
    for a, r in c["runs"].items():
        print(f"| {name} | {a} | {sp(r['poses_evaluated'], '{:.0f}')} | {sp(r['ate_m'], '{:.4f}')} | "
              f"{sp(r['compute_ms_median'], '{:.1f}')} | {sp(r['compute_ms_p95'], '{:.1f}')} | "
              f"{sp(r['cpu_ms_median'], '{:.1f}')} | {sp(r['peak_rss_mb'], '{:.0f}')} | "
              f"{sp(r.get('t_err_pct'), '{:.2f}')} | {sp(r.get('r_err_deg_per_100m'), '{:.2f}')} |")
f = lambda x: f"{x:.2f}" if x is not None else "-"
for name, c in result["cases"].items():
    for pair, v in c["ratios"].get("compute_ms_median", {}).items():
        print(f"{name} {pair}: compute (wall) {f(v)}, CPU {f(c['ratios']['cpu_ms_median'][pair])}")
print(f"load average (1 min) at the end: {result['load_average_1min_at_end']:.1f} on {os.cpu_count()} cores")
PY
