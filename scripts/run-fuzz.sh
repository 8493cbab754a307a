#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (one per parser of outside input) for a bounded time:
#   scripts/run-fuzz.sh BUILD_DIR SECONDS                        SECONDS in all, shared evenly (>= 10 s each);
#                                                                exit 1 when any target finds a crash
#   scripts/run-fuzz.sh BUILD_DIR SECONDS --campaign OUT.json    SECONDS per target; each target's final
#                                                                figures go to OUT.json and a table
# Seeds are the first lines of the real files (../shared/data, SLAM_DATA; SLAMFuse's configs in
# ../shared/upstream; examples/) and fuzz/seeds/TARGET/, so each fuzzer begins inside its format. They are
# copied into BUILD_DIR/seeds/ at each run; what a target learns stays in BUILD_DIR/corpus/TARGET/ (a
# campaign starts from the seeds alone, in BUILD_DIR/campaign-corpus/).
# A finding (crash, sanitizer report, out-of-memory, leak, a unit slower than 10 s) is kept as
# BUILD_DIR/fuzz_TARGET-crash-* (or -oom-, -leak-, -timeout-).
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
campaign=""
if [ "${3:-}" = "--campaign" ]; then campaign=${4:?--campaign needs an output file}; fi
root=$(cd "$(dirname "$0")/.." && pwd)
data=${SLAM_DATA:-$root/../shared/data}
upstream=$root/../shared/upstream/slamfuse-configs
targets=(reader config trajectory dataset_text protocol calibration)

seeds=$build/seeds
corpora=$build/corpus
if [ -n "$campaign" ]; then corpora=$build/campaign-corpus; rm -rf "$corpora"; fi # from the seeds alone
rm -rf "$seeds"
for t in "${targets[@]}"; do
  mkdir -p "$seeds/$t" "$corpora/$t"
  if [ -d "$root/fuzz/seeds/$t" ]; then cp "$root/fuzz/seeds/$t"/* "$seeds/$t/" 2>/dev/null || true; fi
done
n=0
# seed TARGET LINES FILE...: the first LINES lines of each file that exists (0: the whole file).
seed() {
  local target=$1 lines=$2 f
  shift 2
  for f in "$@"; do
    [ -f "$f" ] || continue
    n=$((n + 1))
    if [ "$lines" = 0 ]; then cp "$f" "$seeds/$target/$n-$(basename "$f")"
    else head -n "$lines" "$f" > "$seeds/$target/$n-$(basename "$f")"; fi
  done
}
seed config 0 "$root"/examples/fuzz-*.json "$root"/examples/demo-fuzz.json "$upstream"/*.json
seed trajectory 40 "$data"/tum/*/groundtruth.txt "$data"/estimates/*.txt \
  "$data"/euroc/*/mav0/state_groundtruth_estimate0/data.csv "$data"/euroc/*/groundtruth_full_tum.txt \
  "$data"/kitti/odometry/dataset/poses/*.txt "$data"/uzh-fpv/*/*_with_gt.txt
poses=$data/kitti/odometry/dataset/poses/00.txt times=$data/kitti/odometry/dataset/sequences/00/times.txt
if [ -f "$poses" ] && [ -f "$times" ]; then # a KITTI file and its times file, as fuzz_trajectory.cpp reads them
  { head -n 40 "$poses"; echo "#times"; head -n 40 "$times"; } > "$seeds/trajectory/kitti-00-with-times.txt"
fi
seed dataset_text 40 "$data"/kitti/odometry/dataset/sequences/*/times.txt \
  "$data"/kitti/raw/*/*/oxts/timestamps.txt "$data"/kitti/raw/*/*/velodyne_points/timestamps*.txt \
  "$data"/euroc/*/mav0/imu0/data.csv "$data"/euroc/*/mav0/cam0/data.csv "$data"/tum/*/rgb.txt
seed calibration 0 "$data"/euroc/*/mav0/*/sensor.yaml "$data"/euroc/*/mav0/body.yaml \
  "$data"/kitti/raw/*/calib_*.txt "$data"/kitti/odometry/dataset/sequences/*/calib.txt
fixture=build/bin/stream-fixture
if [ -x "$fixture" ]; then
  "$fixture" make --frames 2 --width 4 --height 2 --points 3 > "$seeds/reader/small.slf"
  "$fixture" make --frames 1 --width 3 --height 3 --points 1 --no-end > "$seeds/reader/truncated.slf"
fi

if [ -n "$campaign" ]; then
  per_target=$seconds
else
  per_target=$((seconds / ${#targets[@]}))
  [ "$per_target" -ge 10 ] || per_target=10
fi
echo "fuzzing ${#targets[@]} targets for ${per_target}s each (seeds: $seeds, corpora: $corpora)"
failed=()
summaries=()
for t in "${targets[@]}"; do
  log=$build/fuzz_$t.log
  max_len=16384
  [ "$t" = reader ] && max_len=65536
  before=$(ls "$build" | grep -c "^fuzz_$t-" || true)
  status=0
  TIMEFORMAT="%U %S" # CPU seconds of the fuzzer: on a shared machine, exec/s of wall time understates it
  { time "$build/bin/fuzz_$t" -max_total_time="$per_target" -max_len="$max_len" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$build/fuzz_$t-" \
    "$corpora/$t" "$seeds/$t" > "$log" 2>&1; } 2> "$log.cpu" || status=$?
  after=$(ls "$build" | grep -c "^fuzz_$t-" || true)
  summaries+=("$t $status $((after - before)) $(awk '{print $1 + $2}' "$log.cpu") $(cut -d' ' -f1 /proc/loadavg) $log")
  if [ "$status" -ne 0 ]; then
    failed+=("$t")
    grep -E "^(SUMMARY|==[0-9]+==ERROR)|runtime error|uncaught|Test unit written" "$log" | head -n 8 || true
  fi
done

# One line per target from libFuzzer's final stats (and its last coverage line), as JSON.
python3 - "$per_target" "$campaign" "${summaries[@]}" <<'EOF'
import json, re, sys
seconds, out, rows = int(sys.argv[1]), sys.argv[2], []
for summary in sys.argv[3:]:
    target, status, findings, cpu, load, log = summary.split(" ", 5)
    text = open(log, errors="replace").read()
    stat = {k: int(v) for k, v in re.findall(r"^stat::(\w+):\s+(\d+)", text, re.M)}
    cov = re.findall(r"^#(\d+)\s+\w+\s+cov: (\d+) ft: (\d+) corp: (\d+)/", text, re.M)
    last = cov[-1] if cov else ("0", "0", "0", "0")
    rows.append({"target": "fuzz_" + target, "seconds": seconds,
                 "executions": stat.get("number_of_executed_units", int(last[0])),
                 "exec_per_s": stat.get("average_exec_per_sec", 0), "cpu_s": float(cpu),
                 "load_average": float(load),
                 "cov": int(last[1]), "ft": int(last[2]), "corpus": int(last[3]),
                 "new_units": stat.get("new_units_added", 0), "peak_rss_mb": stat.get("peak_rss_mb", 0),
                 "crashes": int(findings), "exit": int(status)})
for r in rows:
    r["exec_per_cpu_s"] = round(r["executions"] / r["cpu_s"]) if r["cpu_s"] > 0 else 0
print(f"{'target':<18} {'executions':>10} {'exec/s':>7} {'CPU s':>6} {'exec/CPU s':>10} {'cov':>5} {'ft':>6} "
      f"{'corpus':>6} {'crashes':>7}")
for r in rows:
    print(f"{r['target']:<18} {r['executions']:>10} {r['exec_per_s']:>7} {r['cpu_s']:>6.1f} "
          f"{r['exec_per_cpu_s']:>10} {r['cov']:>5} {r['ft']:>6} {r['corpus']:>6} {r['crashes']:>7}")
if out:
    with open(out, "w") as f:
        json.dump({"benchmark": "fuzz-campaign", "seconds_per_target": seconds, "targets": rows}, f, indent=1)
        f.write("\n")
    print("written:", out)
EOF

if [ "${#failed[@]}" -ne 0 ]; then
  echo "fuzzing: FAILED in ${failed[*]}; the inputs are $build/fuzz_<target>-crash-* (or -oom-, -leak-, -timeout-), logs $build/fuzz_<target>.log"
  exit 1
fi
echo "fuzzing: no crash in ${#targets[@]} targets"
