#!/usr/bin/env bash
# Benchmark of slam-eval file mode (issue 4): fr2_desk_ORB.txt against the full fr2/desk ground truth
# (20957 poses), APE + RPE in metres with --all-pairs; KITTI 00 with --kitti. In process (slam-eval-bench,
# 21 runs): parse, metrics, and both; the baseline, in the same run, is the time to just parse the two
# files. The whole command (process start included, 11 runs) against /bin/true. Each time is the median
# with the 25th..75th percentiles. Writes bench/results/eval.json and prints a table.
# Usage: scripts/bench-eval.sh BUILD_DIR
. "$(dirname "$0")/bench-common.sh"
cmake --build "$build" --target slam-eval slam-eval-bench > /dev/null
tum=$(need_data tum/rgbd_dataset_freiburg2_desk)
kitti=$(need_data kitti/odometry/dataset/poses)
estimates=$(need_data estimates)
"$bin/slam-eval-bench" "$data" 21 > "$tmp/cases.json"

python3 - "$root/bench/results/eval.json" "$tmp/cases.json" "$bin/slam-eval" "$tum" "$kitti" "$estimates" <<'PY'
import json, statistics, sys
from bench_stats import timed
out, cases_path, slam_eval, tum, kitti, estimates = sys.argv[1:]
cases = json.load(open(cases_path))

def whole(cmd):
    """ms of the whole command over 11 runs: median, p25, p75."""
    t = sorted(1000 * timed(cmd) for _ in range(11))
    q = statistics.quantiles(t, n=4, method="inclusive")
    return {"ms": q[1], "p25_ms": q[0], "p75_ms": q[2]}

commands = [f"{slam_eval} --json --gt {tum}/groundtruth.txt --est {estimates}/fr2_desk_ORB.txt --rpe-delta 1 "
            "--rpe-unit m --all-pairs",
            f"{slam_eval} --json --gt {kitti}/00.txt --est {estimates}/KITTI_00_ORB.txt --kitti"]
for case, cmd in zip(cases, commands):
    case["cli"] = whole(cmd)
true = whole("/bin/true")
result = {"benchmark": "eval", "target": "fr2/desk case under 50 ms (evo documents 0.735 s for APE alone)",
          "process_start": true, "cases": cases}
json.dump(result, open(out, "w"), indent=1)

def t(c, name):
    return f'{c[name + "_ms"]:.2f} ({c[name + "_p25_ms"]:.2f}..{c[name + "_p75_ms"]:.2f})'

print("| case | parse (baseline) | metrics | parse + metrics | / baseline | whole command |")
print("|---|---|---|---|---|---|")
for c in cases:
    cli = c["cli"]
    print(f'| {c["case"]} ({c["est_poses"]} poses, {c["rpe_pairs"]} RPE pairs) | {t(c, "parse")} | '
          f'{t(c, "metrics")} | {t(c, "total")} | {c["total_over_parse"]:.2f} | '
          f'{cli["ms"]:.1f} ({cli["p25_ms"]:.1f}..{cli["p75_ms"]:.1f}) |')
print(f'(ms: median (p25..p75); /bin/true {true["ms"]:.1f} ms; results in {out})')
PY
