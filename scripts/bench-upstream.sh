#!/usr/bin/env bash
# The seed LiDAR systems themselves (in their images, through slam-run --image) beside their built-in
# counterparts, in one run on this machine: kiss vs KISS-ICP, loam vs F-LOAM, vs A-LOAM and vs LeGO-LOAM
# (loam runs once), and kiss and loam with one deskew pass and registration a scan (`kiss:deskew_passes=0`,
# `loam:deskew_passes=0`, ALGORITHM:PARAM=VALUE variants; upstream KISS-ICP registers once) vs KISS-ICP and
# F-LOAM. A system that returns a final trajectory (LeGO-LOAM's key poses) is evaluated on it
# (slam-eval's default) and on its per-scan poses (`--poses online`); the corridors' segment errors are
# always of the per-scan poses.
# 1. The 40-frame KITTI raw slice, REPEATS times (default 3): ATE after SE(3) and unaligned (nearest
#    association within 30 ms: the Velodyne stamps trail the OXTS ones by ~18 ms), per-frame compute
#    (median, p95: slam-run's timing records, the algorithm's own processing alone), peak memory (of the
#    adapter in its container, of slam-run for built-ins), and for images the transport per frame (the
#    frame to the container and the answer back, through shared memory).
# 2. Synthetic 1 km corridors (1000 frames at 10 m/s, 64 and 16 beams), once: ATE after SE(3) and the
#    KITTI segment errors.
# Speed is a ratio in the same run: built-in median compute / upstream median compute (below 1: the
# built-in is faster), of the wall time and of the CPU time per frame (every thread of the process: on a
# machine shared with other work the wall time of a multi-threaded system suffers more than that of a
# single-threaded one, its CPU time hardly). Both run on the same 2 cores (the container is not pinned;
# neither is slam-run).
# Usage: scripts/bench-upstream.sh BUILD_DIR -> bench/results/upstream.json and tables on stdout.
# Needs the images (make image-kiss-icp image-floam image-aloam image-lego-loam). SYNTH_FRAMES shortens the corridors for a
# quick check.
. "$(dirname "$0")/bench-common.sh"
DOCKER_HOST=$("$root/scripts/docker/host.sh" "$build/docker")
export DOCKER_HOST
repeats=${REPEATS:-3}
frames=${SYNTH_FRAMES:-1000}
pairs=("kiss kiss-icp" "kiss:deskew_passes=0 kiss-icp" "loam floam" "loam:deskew_passes=0 floam" "loam aloam" "loam lego-loam")
algorithms=$(printf '%s\n' "${pairs[@]}" | tr ' ' '\n' | awk '!seen[$0]++')
"$bin/slam-convert" kitti --no-images "$data/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync" -o "$tmp/kitti.slf"
"$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames "$frames" --beams 64 \
  --fov-up 2 --fov-down -24.8 --quiet -o "$tmp/hdl64.slf"
"$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames "$frames" --beams 16 \
  --quiet -o "$tmp/vlp16.slf"
run() { # run ALGORITHM[:PARAM=VALUE] INPUT OUTPUT: a built-in, or an image of that name
  local name=${1%%:*} args=()
  [ "$name" != "$1" ] && args=(--param "${1#*:}")
  docker image inspect "slamfuse/$name" > /dev/null 2>&1 && args+=(--image "slamfuse/$name")
  "$bin/slam-run" "$name" "${args[@]}" --quiet < "$2" > "$3"
}
for algorithm in $algorithms; do
  for r in $(seq 1 "$repeats"); do
    echo "bench-upstream: $algorithm on KITTI, repeat $r of $repeats" >&2
    run "$algorithm" "$tmp/kitti.slf" "$tmp/kitti.$algorithm.$r.slf"
    for align in se3 none; do
      "$bin/slam-eval" --json --associate nearest --max-dt 0.03 --align "$align" -i "$tmp/kitti.$algorithm.$r.slf" \
        > "$tmp/kitti.$algorithm.$r.$align.json"
    done
    "$bin/slam-eval" --json --associate nearest --max-dt 0.03 --poses online -i "$tmp/kitti.$algorithm.$r.slf" \
      > "$tmp/kitti.$algorithm.$r.online.json"
  done
  for seq in hdl64 vlp16; do
    echo "bench-upstream: $algorithm on the $seq corridor ($frames frames)" >&2
    run "$algorithm" "$tmp/$seq.slf" "$tmp/$seq.$algorithm.slf"
    "$bin/slam-eval" --json --kitti --align se3 --poses online -i "$tmp/$seq.$algorithm.slf" \
      > "$tmp/$seq.$algorithm.json" || true
    "$bin/slam-eval" --json --align se3 -i "$tmp/$seq.$algorithm.slf" > "$tmp/$seq.$algorithm.final.json" || true
  done
done

python3 - "$tmp" "$root/bench/results/upstream.json" "$repeats" "$frames" "${pairs[@]}" <<'PY'
import json, os, sys
from bench_stats import get, load_json, spread
tmp, out, repeats, frames, pairs = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4]), sys.argv[5:]
def load(name):
    return load_json(tmp, name)
def has_final(j):  # slam-eval evaluated the system's final (optimised) trajectory, not its per-scan poses
    return any("final (optimised)" in w for w in j.get("warnings", []))
kitti, synthetic = {}, {}
for a in dict.fromkeys(a for pair in pairs for a in pair.split()):
    runs = [(load(f"kitti.{a}.{r}.se3.json"), load(f"kitti.{a}.{r}.none.json")) for r in range(1, repeats + 1)]
    online = [load(f"kitti.{a}.{r}.online.json") for r in range(1, repeats + 1)]
    kitti[a] = {
        "frames": get(runs[0][0], "pairs"),
        "final_trajectory": has_final(runs[0][0]),
        "ate_se3_m": spread([get(s, "ape", "trans", "rmse") for s, _ in runs]),
        "ate_unaligned_m": spread([get(n, "ape", "trans", "rmse") for _, n in runs]),
        "online_frames": get(online[0], "pairs"),
        "online_ate_se3_m": spread([get(o, "ape", "trans", "rmse") for o in online]),
        "compute_ms_median": spread([get(s, "timing", "compute_ms", "median") for s, _ in runs]),
        "compute_ms_p95": spread([get(s, "timing", "compute_ms", "p95") for s, _ in runs]),
        "cpu_ms_median": spread([get(s, "timing", "cpu_ms", "median") for s, _ in runs]),
        "peak_rss_mb": spread([get(s, "memory", "peak_rss_mb") for s, _ in runs]),
        "transport_ms_median": spread([get(s, "timing", "transport_ms", "median") for s, _ in runs]),
    }
    for seq in ["hdl64", "vlp16"]:
        j, final = load(f"{seq}.{a}.json"), load(f"{seq}.{a}.final.json")
        synthetic.setdefault(seq, {})[a] = {
            "frames": get(j, "pairs"), "ate_se3_m": get(j, "ape", "trans", "rmse"),
            "final_ate_se3_m": get(final, "ape", "trans", "rmse") if has_final(final) else None,
            "t_err_pct": get(j, "kitti", "t_err_pct"), "r_err_deg_per_100m": get(j, "kitti", "r_err_deg_per_100m"),
            "compute_ms_median": get(j, "timing", "compute_ms", "median"),
            "compute_ms_p95": get(j, "timing", "compute_ms", "p95")}
def ratio(key, builtin, upstream):
    b, u = kitti[builtin][key], kitti[upstream][key]
    return b["median"] / u["median"] if b and u and u["median"] else None
ratios = {f"{b}/{u}": ratio("compute_ms_median", b, u) for b, u in (p.split() for p in pairs)}
cpu_ratios = {f"{b}/{u}": ratio("cpu_ms_median", b, u) for b, u in (p.split() for p in pairs)}
loadavg = os.getloadavg()[0]
result = {"kitti": {"dataset": "kitti raw 2011_09_26_drive_0013_sync, 40 frames", "repeats": repeats, "runs": kitti},
          "synthetic": {"sequence": f"slam-convert synthetic --trajectory corridor --speed 10 --frames {frames}",
                        "runs": synthetic},
          "compute_ratio_builtin_over_upstream": ratios, "cpu_ratio_builtin_over_upstream": cpu_ratios,
          "nproc": os.cpu_count(), "load_average_1min_at_end": loadavg}
json.dump(result, open(out, "w"), indent=2)
def f(x, fmt="{:.3f}"):
    return fmt.format(x) if x is not None else "-"
def sp(s, fmt="{:.3f}"):
    return f"{fmt.format(s['median'])} ({fmt.format(s['min'])}-{fmt.format(s['max'])})" if s else "-"
print(f"KITTI raw slice, {repeats} repeats: median (min-max)")
print(f"{'algorithm':<22} {'ATE se3 m':>22} {'ATE raw m':>22} {'compute ms':>22} {'p95 ms':>22} {'CPU ms':>22}"
      f" {'RSS MiB':>10} {'transport ms':>13}")
for a, r in kitti.items():
    print(f"{a:<22} {sp(r['ate_se3_m']):>22} {sp(r['ate_unaligned_m']):>22} {sp(r['compute_ms_median'], '{:.1f}'):>22}"
          f" {sp(r['compute_ms_p95'], '{:.1f}'):>22} {sp(r['cpu_ms_median'], '{:.1f}'):>22}"
          f" {f(get(r, 'peak_rss_mb', 'median'), '{:.0f}'):>10} {f(get(r, 'transport_ms_median', 'median'), '{:.2f}'):>13}")
for a, r in kitti.items():
    if r["final_trajectory"]:
        print(f"{a}: the ATE above is of its final trajectory ({r['frames']} poses); its per-scan poses"
              f" ({r['online_frames']}): ATE se3 {sp(r['online_ate_se3_m'])} m")
for k in ratios:
    print(f"ratio {k}: compute (wall) {f(ratios[k], '{:.2f}')}, CPU {f(cpu_ratios[k], '{:.2f}')}")
print(f"load average (1 min) at the end: {loadavg:.1f} on {os.cpu_count()} cores")
print()
print(f"synthetic corridor ({frames} frames)")
print(f"{'sequence':<30} {'ATE se3 m':>10} {'t_err %':>8} {'r deg/100m':>10} {'compute ms':>10} {'final ATE m':>11}")
for seq, algs in synthetic.items():
    for a, r in algs.items():
        print(f"{seq + ' ' + a:<30} {f(r['ate_se3_m']):>10} {f(r['t_err_pct']):>8} {f(r['r_err_deg_per_100m']):>10}"
              f" {f(r['compute_ms_median'], '{:.1f}'):>10} {f(r['final_ate_se3_m']):>11}")
PY
