#!/usr/bin/env bash
# Start-up and small-job benchmark (issue 19; docs/benchmarks.md, "Start-up"). Usage:
#   scripts/bench-startup.sh [BUILD_DIR]      (PAIRS=N pairs per case, default 41)
# Every case is timed as whole processes in pairs, the command and its baseline alternating, one ratio per
# pair; the table gives the median ratio and its spread (25th..75th percentile), all in this one run:
#  1. `TOOL --version` of every tool against /bin/true (target: within 5x);
#  2. `slam-eval --gt GT --est EST` on fr2/desk (20957 ground-truth poses, the 2893 of fr2_desk_ORB)
#     against tests/eval/reference_metrics.py --one GT EST, the numpy reference of the same metrics, as a
#     whole process (target: at least 10x faster);
#  3. in process: read_trajectory per data line of those two files against a plain std::from_chars loop
#     over the same files' numbers (trajectory-parse-bench).
# Also records how many shared libraries each tool links (ldd). Writes bench/results/startup.json.
source "$(dirname "$0")/bench-common.sh"
PAIRS=${PAIRS:-41}
tools="slam-convert slam-fuzz slam-run slam-eval slam-diagnose slam-adapter"
# shellcheck disable=SC2086
cmake --build "$build" -j 2 --target $tools trajectory-parse-bench > /dev/null
gt=$data/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt
est=$data/estimates/fr2_desk_ORB.txt
for f in "$gt" "$est"; do
    [ -s "$f" ] || { echo "bench-startup: $f missing (SLAM_DATA=$data)" >&2; exit 1; }
done
cat "$gt" "$est" > /dev/null # page cache
parse=$("$bin/trajectory-parse-bench" "$gt" "$est" --repeats 21)

export PAIRS bin gt est root tools parse
python3 - "$root/bench/results/startup.json" <<'PY'
import json, os, subprocess, sys, time

pairs, bin_dir, gt, est, root = int(os.environ["PAIRS"]), os.environ["bin"], os.environ["gt"], os.environ["est"], os.environ["root"]


def run(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def quantile(v, q):
    v = sorted(v)
    return v[round(q * (len(v) - 1))]


def paired(cmd, baseline):
    """Alternates baseline and cmd; per pair the ratio cmd / baseline."""
    run(cmd), run(baseline)  # warm-up
    t_cmd, t_base, ratios = [], [], []
    for _ in range(pairs):
        b, c = run(baseline), run(cmd)
        t_base.append(b), t_cmd.append(c), ratios.append(c / b)
    return {"cmd_ms": 1000 * quantile(t_cmd, 0.5), "baseline_ms": 1000 * quantile(t_base, 0.5),
            "ratio": quantile(ratios, 0.5), "ratio_p25": quantile(ratios, 0.25), "ratio_p75": quantile(ratios, 0.75)}


def libraries(tool):
    out = subprocess.run(["ldd", tool], check=True, capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if line.strip())


versions = []
for name in os.environ["tools"].split():
    tool = os.path.join(bin_dir, name)
    r = paired([tool, "--version"], ["/bin/true"])
    r.update({"tool": name, "shared_libraries": libraries(tool), "target": 5.0})
    versions.append(r)
evaluate = paired([os.path.join(bin_dir, "slam-eval"), "--gt", gt, "--est", est],
                  ["/usr/bin/python3", os.path.join(root, "tests/eval/reference_metrics.py"), "--one", gt, est])
# cmd = slam-eval, baseline = numpy: speed-up = baseline / cmd (per pair: 1 / ratio)
speed = {"slam_eval_ms": evaluate["cmd_ms"], "numpy_ms": evaluate["baseline_ms"], "speedup": 1 / evaluate["ratio"],
         "speedup_p25": 1 / evaluate["ratio_p75"], "speedup_p75": 1 / evaluate["ratio_p25"], "target": 10.0}
parse = json.loads(os.environ["parse"])
result = {"benchmark": "startup", "pairs": pairs, "load_average": os.getloadavg()[0], "version": versions,
          "eval_fr2_desk": speed, "parse": parse}
json.dump(result, open(sys.argv[1], "w"), indent=1)

print("%-14s %6s %10s %10s %8s %14s" % ("--version", "libs", "tool ms", "true ms", "ratio", "p25..p75"))
for r in versions:
    print("%-14s %6d %10.2f %10.2f %8.2f %6.2f..%-6.2f" % (r["tool"], r["shared_libraries"], r["cmd_ms"],
          r["baseline_ms"], r["ratio"], r["ratio_p25"], r["ratio_p75"]))
print("slam-eval fr2/desk %.1f ms, numpy reference %.1f ms: %.1fx faster (p25..p75 %.1f..%.1f)" % (
    speed["slam_eval_ms"], speed["numpy_ms"], speed["speedup"], speed["speedup_p25"], speed["speedup_p75"]))
print("parse: %d lines, read_trajectory %.0f ns/line, from_chars loop %.0f ns/line (%.2fx)" % (
    parse["lines"], parse["parse_ns_per_line"], parse["from_chars_ns_per_line"], parse["parse_over_from_chars"]))
print("(%d pairs each; load average %.1f; results in %s)" % (pairs, result["load_average"], sys.argv[1]))
PY
