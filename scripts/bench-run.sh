#!/usr/bin/env bash
# make bench-run: the per-frame overhead of slam-run over calling the algorithm directly (run-bench), for
# `null` on 640 x 480 RGB-D frames and for `kiss` on 300 synthetic HDL-64-like LiDAR scans (KISS_INPUT=kitti:
# the 40 KITTI raw scans), in-process, through --exec slam-adapter over pipes and over shared memory, and
# through docker exec over pipes and over shared memory (when a docker daemon is reachable or a private
# one can be started here, as scripts/docker/ does), all in one run.
# Three figures per mode, each per frame and as a percentage of the compute per frame:
#   beyond compute = (wall of the slam-run run - its start-up - the algorithm's recorded compute) / frames:
#     reading, forwarding and writing the stream, moving payloads to the adapter and answers back;
#   beyond direct = beyond compute - what calling the algorithm directly spends outside its compute (run-bench
#     reading the same stream file, measured the same way): slam-run's own cost, the issue's overhead;
#   the same in CPU time (user + system of slam-run and its adapter: scripts/run_measured.py), which a loaded
#     machine inflates far less than wall time; not for docker exec (the adapter in the container is no
#     descendant of slam-run); the docker daemons' CPU during the run is reported apart, as an upper bound.
# The compute is the sum of the per-frame times slam-run recorded in that same run (around the algorithm's
# call alone, as run-bench measures the direct calls: their ratio is reported as a check), so noise in a
# heavy algorithm's compute does not swamp the overhead; the start-up is the same command on a stream of no
# frames (process start, docker exec, handshake; reported apart). Each figure comes from the run with the
# least wall beyond its compute of REPS runs. Streams and outputs live in /dev/shm.
# slam-run's output goes into a pipe read by a separate process (`cat` into a file), as in a pipeline; the
# direct calls write nothing.
# Usage: scripts/bench-run.sh BUILD_DIR   env: FRAMES (300), WIDTH x HEIGHT (640 x 480), REPS (2),
#   KISS_INPUT (synthetic, or kitti: the 40-scan slice), KISS_FRAMES (300 synthetic scans)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "$1" && pwd)
bin="$build/bin"
frames="${FRAMES:-300}" width="${WIDTH:-640}" height="${HEIGHT:-480}" reps="${REPS:-2}"
kiss_source="${KISS_INPUT:-synthetic}" kiss_frames="${KISS_FRAMES:-300}"
data="${SLAM_DATA:-../shared/data}"
work=$(mktemp -d /dev/shm/slamfuse-bench-run.XXXXXX)
shm="$work/shm" # the shared folder, bind-mounted into the box
mkdir -p "$shm"
docker_dir="$work/d"
docker_note="not measured: no docker daemon reachable and none could be started (needs root and dockerd)"
box=slamfuse-bench-box
own_daemon=0
cleanup() {
  if [ "$docker_note" = measured ]; then docker rm -f "$box" > /dev/null 2>&1 || true; fi
  [ "$own_daemon" = 1 ] && scripts/docker/dockerd-stop.sh "$docker_dir"
  rm -rf "$work"
}
trap cleanup EXIT

# Inputs: RGB-D frames for null; LiDAR scans for kiss.
"$bin/stream-fixture" make --frames "$frames" --width "$width" --height "$height" > "$work/null.slf"
"$bin/stream-fixture" make --frames 0 > "$work/empty.slf"
kitti="$data/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync"
algos="null"
if "$bin/slam-run" --list | grep -q '^kiss:'; then
  algos="null kiss"
  # Enough frames that a run's wall clock, not a few preempted frames, decides the figures: 300 synthetic
  # HDL-64-like scans (2048 columns, about KITTI's 120k points a scan) along a 10 m/s corridor.
  if [ "$kiss_source" = kitti ] && [ -d "$kitti" ]; then
    "$bin/slam-convert" kitti --no-images "$kitti" > "$work/kiss.slf"
    kiss_input="KITTI raw 2011_09_26_drive_0013 (40 scans)"
  else
    "$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames "$kiss_frames" \
      --beams 64 --columns 2048 --fov-up 2 --fov-down -24.8 --seed 1 -o "$work/kiss.slf"
    kiss_input="synthetic HDL-64-like LiDAR ($kiss_frames scans, 2048 columns)"
  fi
fi

if [ -z "${DOCKER_HOST:-}" ] || ! docker version > /dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v dockerd > /dev/null && host=$(scripts/docker/dockerd-start.sh "$docker_dir" 2> /dev/null); then
    export DOCKER_HOST="$host"
    own_daemon=1
  else
    unset DOCKER_HOST
  fi
fi
if [ -n "${DOCKER_HOST:-}" ] || docker version > /dev/null 2>&1; then
  scripts/docker/build-image.sh "$bin/slam-adapter" slamfuse-adapter:bench > /dev/null
  docker rm -f "$box" > /dev/null 2>&1 || true
  docker run -d --network none -v "$shm:/shm" --name "$box" slamfuse-adapter:bench > /dev/null
  docker_note="measured"
fi

measured() { python3 scripts/run_measured.py "$@"; } # INPUT OUTPUT CMD...: "wall cpu relay-cpu" in ns
recorded() { # the sums of the recorded compute wall and CPU times of a slam-run output, the median transport
  python3 - "$1" << 'PY'
import struct, sys
d = open(sys.argv[1], "rb").read(); p = 64; w = c = 0; t = []
while p + 64 <= len(d):
    ty, _, n = struct.unpack_from("<IIQ", d, p)
    if ty == 0x8002:
        a, b, tr, _ = struct.unpack_from("<qqqq", d, p + 64); w += a; c += b; t.append(tr)
    p += 64 + (n + 63) // 64 * 64
t.sort()
print(w, c, t[len(t) // 2] if t else 0)
PY
}
# best_run INPUT slam-run-args...: "wall cpu relay compute-wall compute-cpu transport" of the run with the
# least wall beyond its recorded compute
best_run() {
  local best="" best_overhead m c w cw
  for _ in $(seq 1 "$reps"); do
    m=$(measured "$1" "|$work/out.slf" "$bin/slam-run" "${@:2}")
    c=$(recorded "$work/out.slf")
    read -r w _ _ <<< "$m"
    read -r cw _ _ <<< "$c"
    if [ -z "$best" ] || [ $((w - cw)) -lt "$best_overhead" ]; then best="$m $c" best_overhead=$((w - cw)); fi
  done
  echo "$best"
}
# best_direct ALGO INPUT: "wall cpu frames compute-wall compute-cpu" of run-bench with the least wall beyond
# its compute
best_direct() {
  local best="" best_overhead m d w cw
  for _ in $(seq 1 "$reps"); do
    m=$(measured /dev/null "$work/direct.txt" "$bin/run-bench" "$1" "$2")
    d=$(cat "$work/direct.txt")
    read -r w _ _ <<< "$m"
    read -r _ cw _ <<< "$d"
    if [ -z "$best" ] || [ $((w - cw)) -lt "$best_overhead" ]; then
      best="$(cut -d' ' -f1-2 <<< "$m") $d" best_overhead=$((w - cw))
    fi
  done
  echo "$best"
}
rows=()
load_start=$(cut -d' ' -f1 /proc/loadavg) # recorded: wall times on a loaded machine are only upper bounds
for algo in $algos; do
  in="$work/$algo.slf"
  cat "$in" > /dev/null # the page cache
  read -r dwall dcpu n dcompute dcompute_cpu < <(best_direct "$algo" "$in")
  read -r dstart dstart_cpu _ _ _ < <(best_direct "$algo" "$work/empty.slf")
  direct="$dwall $dcpu $dcompute $dcompute_cpu $dstart $dstart_cpu"
  modes=("in-process|" "exec-pipe|--transport pipe --exec $bin/slam-adapter"
    "exec-shm|--transport shm --shm-dir $shm --exec $bin/slam-adapter")
  if [ "$docker_note" = measured ]; then
    modes+=("docker-pipe|--transport pipe --container $box"
      "docker-shm|--transport shm --shm-dir $shm:/shm --container $box")
  fi
  for m in "${modes[@]}"; do
    name=${m%%|*} args=${m#*|}
    # shellcheck disable=SC2086 # args are words
    read -r start start_cpu start_relay _ _ _ < <(best_run "$work/empty.slf" "$algo" $args)
    # shellcheck disable=SC2086
    read -r wall cpu relay cwall ccpu transport < <(best_run "$in" "$algo" $args)
    rows+=("$algo $n $(stat -c %s "$in") $direct $name $start $start_cpu $start_relay $wall $cpu $relay $cwall $ccpu $transport")
  done
done

mkdir -p bench/results
load_end=$(cut -d' ' -f1 /proc/loadavg)
python3 - "$docker_note" "${kiss_input:-}" "$load_start" "$load_end" "$(nproc)" "${rows[@]}" > bench/results/run.json << 'PY'
import json, sys
note, kiss_input = sys.argv[1], sys.argv[2]
out = {"benchmark": "run", "docker": note, "cpus": int(sys.argv[5]),
       "load_average_1min": {"start": float(sys.argv[3]), "end": float(sys.argv[4])}, "algorithms": {}}
for row in sys.argv[6:]:
    f = row.split()
    algo, mode = f[0], f[9]
    frames, size, dwall, dcpu, dcompute, dcompute_cpu, dstart, dstart_cpu = map(int, f[1:9])
    start, start_cpu, start_relay, wall, cpu, relay, cwall, ccpu, transport = map(int, f[10:19])
    # What calling the algorithm directly costs beyond its compute (run-bench reading the stream file).
    direct_other_wall = (dwall - dstart - dcompute) / frames
    direct_other_cpu = (dcpu - dstart_cpu - dcompute_cpu) / frames
    a = out["algorithms"].setdefault(algo, {
        "input": kiss_input if algo == "kiss" else "stream-fixture RGB-D frames",
        "frames": frames, "bytes_per_frame": size // frames,
        "direct_compute_ms_per_frame": dcompute / frames / 1e6,
        "direct_compute_cpu_ms_per_frame": dcompute_cpu / frames / 1e6,
        "direct_other_us_per_frame": direct_other_wall / 1e3,
        "direct_other_cpu_us_per_frame": direct_other_cpu / 1e3, "modes": []})
    compute_wall, compute_cpu = cwall / frames, ccpu / frames
    other_wall = (wall - start - cwall) / frames  # everything the run spends beyond the compute
    other_cpu = (cpu - start_cpu - ccpu) / frames  # the docker daemons' relay apart: see relay_cpu
    in_box = mode.startswith("docker")
    # null computes (next to) nothing: a percentage of it would mean nothing
    pct = lambda v, of: 100 * v / of if of > 1e6 else None
    a["modes"].append({
        "mode": mode, "wall_ms": wall / 1e6, "startup_ms": start / 1e6,
        "compute_ms_per_frame": compute_wall / 1e6, "compute_cpu_ms_per_frame": compute_cpu / 1e6,
        "compute_vs_direct": cwall / dcompute if dcompute else None,
        "overhead_us_per_frame": other_wall / 1e3,
        "overhead_percent_of_compute": pct(other_wall, compute_wall),
        # beyond what calling the algorithm directly spends outside its compute: slam-run's own cost
        "over_direct_us_per_frame": (other_wall - direct_other_wall) / 1e3,
        "over_direct_percent_of_compute": pct(other_wall - direct_other_wall, compute_wall),
        # in a container the adapter is no descendant of slam-run: its CPU is out of reach of wait4's rusage
        "over_direct_cpu_us_per_frame": None if in_box else (other_cpu - direct_other_cpu) / 1e3,
        "over_direct_cpu_percent_of_compute": None if in_box else pct(other_cpu - direct_other_cpu, compute_cpu),
        # what the docker daemons spent during the run, per frame: the session's relay, its set-up, and any
        # background work of the daemons (seconds of it at times: an upper bound, never subtracted)
        "relay_cpu_us_per_frame": relay / frames / 1e3,
        # the recorded round trip to the adapter minus its compute, median over frames: the transport alone,
        # robust to the preemptions of a loaded machine
        "transport_median_us_per_frame": transport / 1e3,
        "transport_median_percent_of_compute": pct(transport, compute_wall),
        "throughput_mib_s": size / ((wall - start) / 1e9) / 2**20})
json.dump(out, sys.stdout, indent=2)
print()
PY
python3 - << 'PY'
import json
r = json.load(open("bench/results/run.json"))
print(f"docker: {r['docker']}; load average {r['load_average_1min']['start']} .. "
      f"{r['load_average_1min']['end']} on {r['cpus']} CPUs")
for algo, a in r["algorithms"].items():
    print(f"\n{algo} on {a['input']}: {a['frames']} frames of {a['bytes_per_frame'] / 2**20:.2f} MiB; direct: "
          f"compute {a['direct_compute_ms_per_frame']:.3f} ms/frame, reading {a['direct_other_us_per_frame']:.0f} us")
    print(f"{'mode':<12} {'beyond compute us':>18} {'%':>6} {'beyond direct us':>17} {'%':>6} {'cpu us':>7} "
          f"{'%':>6} {'transport us':>13} {'%':>6} {'compute ms':>11} {'vs direct':>10} {'start-up ms':>12}")
    pct = lambda v: "n/a" if v is None else f"{v:.2f}"
    for m in a["modes"]:
        print(f"{m['mode']:<12} {m['overhead_us_per_frame']:>18.1f} {pct(m['overhead_percent_of_compute']):>6} "
              f"{m['over_direct_us_per_frame']:>17.1f} {pct(m['over_direct_percent_of_compute']):>6} "
              f"{pct(m['over_direct_cpu_us_per_frame']):>7} {pct(m['over_direct_cpu_percent_of_compute']):>6} "
              f"{m['transport_median_us_per_frame']:>13.1f} {pct(m['transport_median_percent_of_compute']):>6} "
              f"{m['compute_ms_per_frame']:>11.3f} {m['compute_vs_direct']:>10.2f} {m['startup_ms']:>12.1f}")
PY
