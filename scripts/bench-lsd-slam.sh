#!/usr/bin/env bash
# LSD-SLAM itself (in its image, through slam-run --image) beside the built-in `orb` in monocular mode, in
# one run on this machine, on the TUM fr3/teddy slice (157 frames, monocular: the RGB camera only),
# REPEATS times each (default 3; both are multi-threaded and not deterministic): poses tracked (those
# slam-eval evaluates: the final ones when a run has them), the ATE after Sim(3) (monocular scale is
# arbitrary), per-frame compute (median, p95: slam-run's timing records), CPU per frame, peak memory.
# Then a synthetic RGB-D loop (its camera only; 100 frames at 2 m/s, 20 Hz: 10 m of a 30 m-radius loop),
# once each: poses and the ATE after Sim(3).
# Speed as ratios in the same run: orb median / lsd-slam median (below 1: orb is faster).
# Usage: scripts/bench-lsd-slam.sh BUILD_DIR -> bench/results/lsd-slam.json and a table on stdout.
# Needs the image (make image-lsd-slam).
. "$(dirname "$0")/bench-common.sh"
DOCKER_HOST=$("$root/scripts/docker/host.sh" "$build/docker")
export DOCKER_HOST
repeats=${REPEATS:-3}
teddy=$(need_data tum/rgbd_dataset_freiburg3_teddy)
"$bin/slam-convert" tum "$teddy" -o "$tmp/teddy.slf" 2> /dev/null
for r in $(seq 1 "$repeats"); do
  echo "bench-lsd-slam: lsd-slam on teddy, repeat $r of $repeats" >&2
  "$bin/slam-run" lsd-slam --image slamfuse/lsd-slam --quiet < "$tmp/teddy.slf" > "$tmp/lsd-slam.$r.slf"
  echo "bench-lsd-slam: orb (mono) on teddy, repeat $r of $repeats" >&2
  "$bin/slam-run" orb --param mode=mono --quiet < "$tmp/teddy.slf" > "$tmp/orb.$r.slf"
  for a in lsd-slam orb; do
    "$bin/slam-eval" --json --align sim3 -i "$tmp/$a.$r.slf" > "$tmp/$a.$r.json" 2> /dev/null || true
  done
done
"$bin/slam-convert" synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3 --quiet \
  -o "$tmp/synth.slf"
echo "bench-lsd-slam: lsd-slam and orb (mono) on the synthetic loop" >&2
"$bin/slam-run" lsd-slam --image slamfuse/lsd-slam --quiet < "$tmp/synth.slf" > "$tmp/synth.lsd-slam.slf"
"$bin/slam-run" orb --param mode=mono --quiet < "$tmp/synth.slf" > "$tmp/synth.orb.slf"
for a in lsd-slam orb; do
  "$bin/slam-eval" --json --align sim3 -i "$tmp/synth.$a.slf" > "$tmp/synth.$a.json" 2> /dev/null || true
done
python3 - "$tmp" "$root/bench/results/lsd-slam.json" "$repeats" <<'PY'
import json, os, sys
from bench_stats import get, spread
tmp, out, repeats = sys.argv[1], sys.argv[2], int(sys.argv[3])
runs = {}
for a in ["lsd-slam", "orb"]:
    js = []
    for r in range(1, repeats + 1):
        try:
            js.append(json.load(open(os.path.join(tmp, f"{a}.{r}.json"))))
        except (OSError, ValueError):
            js.append({})
    runs[a] = {key: spread([get(j, *path) for j in js]) for key, path in {
        "poses_evaluated": ("pairs",), "ate_sim3_m": ("ape", "trans", "rmse"),
        "compute_ms_median": ("timing", "compute_ms", "median"), "compute_ms_p95": ("timing", "compute_ms", "p95"),
        "cpu_ms_median": ("timing", "cpu_ms", "median"), "peak_rss_mb": ("memory", "peak_rss_mb")}.items()}
def ratio(key):
    o, l = runs["orb"][key], runs["lsd-slam"][key]
    return o["median"] / l["median"] if o and l and l["median"] else None
synth = {}
for a in ["lsd-slam", "orb"]:
    try:
        j = json.load(open(os.path.join(tmp, f"synth.{a}.json")))
    except (OSError, ValueError):
        j = {}
    synth[a] = {"poses_evaluated": get(j, "pairs"), "ate_sim3_m": get(j, "ape", "trans", "rmse")}
result = {"synthetic": {"sequence": "slam-convert synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3, camera only",
                        "runs": synth},
          "dataset": "tum rgbd_dataset_freiburg3_teddy (the shared slice, 157 frames), monocular", "repeats": repeats,
          "runs": runs, "compute_ratio_orb_over_lsd_slam": ratio("compute_ms_median"),
          "cpu_ratio_orb_over_lsd_slam": ratio("cpu_ms_median"), "nproc": os.cpu_count(),
          "load_average_1min_at_end": os.getloadavg()[0]}
json.dump(result, open(out, "w"), indent=2)
def sp(s, fmt="{:.3f}"):
    return f"{fmt.format(s['median'])} ({fmt.format(s['min'])}-{fmt.format(s['max'])})" if s else "-"
print(f"TUM fr3/teddy, monocular, {repeats} repeats: median (min-max)")
print(f"{'algorithm':<10} {'poses':>16} {'ATE sim3 m':>22} {'compute ms':>22} {'p95 ms':>22} {'CPU ms':>22} {'RSS MiB':>18}")
for a, r in runs.items():
    print(f"{a:<10} {sp(r['poses_evaluated'], '{:.0f}'):>16} {sp(r['ate_sim3_m']):>22} {sp(r['compute_ms_median'], '{:.1f}'):>22}"
          f" {sp(r['compute_ms_p95'], '{:.1f}'):>22} {sp(r['cpu_ms_median'], '{:.1f}'):>22} {sp(r['peak_rss_mb'], '{:.0f}'):>18}")
f = lambda x: f"{x:.2f}" if x is not None else "-"
print(f"ratio orb/lsd-slam: compute (wall) {f(result['compute_ratio_orb_over_lsd_slam'])}, CPU {f(result['cpu_ratio_orb_over_lsd_slam'])}")
for a, r in synth.items():
    print(f"synthetic loop {a:<10} poses {r['poses_evaluated']}, ATE sim3 {r['ate_sim3_m']:.3f} m" if r["ate_sim3_m"] is not None
          else f"synthetic loop {a:<10} no trajectory")
print(f"load average (1 min) at the end: {result['load_average_1min_at_end']:.1f} on {os.cpu_count()} cores")
PY
