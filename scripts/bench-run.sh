#!/usr/bin/env bash
# make bench-run: the per-frame overhead of slam-run over calling the algorithm directly, in-process,
# through --exec slam-adapter and through docker exec (when dockerd can run here), all in one run.
# Overhead per frame = (wall time of the whole slam-run process - the direct calls' time) / frames.
# The percentage of compute time is printed only when the algorithm computes something measurable
# (null computes nothing: its figure is the absolute cost of the plumbing).
# Usage: scripts/bench-run.sh BUILD_DIR [ALGO]   env: FRAMES (300), WIDTH x HEIGHT (640 x 480)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(cd "$1" && pwd)
bin="$build/bin"
algo="${2:-null}"
frames="${FRAMES:-300}" width="${WIDTH:-640}" height="${HEIGHT:-480}"
work=$(mktemp -d /tmp/slamfuse-bench-run.XXXXXX)
docker_dir="$work/d"
cleanup() {
  docker rm -f slamfuse-bench-box > /dev/null 2>&1 || true
  [ -f "$docker_dir/dockerd.pid" ] && scripts/docker/dockerd-stop.sh "$docker_dir"
  rm -rf "$work"
}
trap cleanup EXIT
"$bin/stream-fixture" make --frames "$frames" --width "$width" --height "$height" > "$work/in.slf"
bytes=$(stat -c %s "$work/in.slf")

now() { date +%s%N; }
read -r direct_frames direct_ns < <("$bin/run-bench" "$algo" "$work/in.slf")
# Sum of the recorded compute (wall) and transport times of a slam-run output.
timings() {
  python3 - "$1" << 'PY'
import struct, sys
d = open(sys.argv[1], "rb").read(); p = 64; w = t = 0
while p + 64 <= len(d):
    ty, _, n = struct.unpack_from("<IIQ", d, p)
    if ty == 0x8002:
        a, _, c, _ = struct.unpack_from("<qqqq", d, p + 64); w += a; t += c
    p += 64 + (n + 63) // 64 * 64
print(w, t)
PY
}
rows=()
measure() { # measure NAME slam-run-args...
  local t0 t1 compute transport
  "$bin/slam-run" "$algo" "${@:2}" < "$work/in.slf" > "$work/out.slf" # warm the page cache and the image
  t0=$(now)
  "$bin/slam-run" "$algo" "${@:2}" < "$work/in.slf" > "$work/out.slf"
  t1=$(now)
  read -r compute transport < <(timings "$work/out.slf")
  rows+=("$1 $((t1 - t0)) $compute $transport")
}
measure in-process
measure exec --exec "$bin/slam-adapter"
docker_note="measured"
if [ "$(id -u)" = 0 ] && command -v dockerd > /dev/null && host=$(scripts/docker/dockerd-start.sh "$docker_dir" 2> /dev/null); then
  export DOCKER_HOST="$host"
  scripts/docker/build-image.sh "$bin/slam-adapter" slamfuse-adapter:bench > /dev/null
  docker run -d --network none --name slamfuse-bench-box slamfuse-adapter:bench > /dev/null
  measure docker-exec --container slamfuse-bench-box
else
  docker_note="skipped: no root or no dockerd"
fi

mkdir -p bench/results
python3 - "$algo" "$frames" "$bytes" "$direct_ns" "$docker_note" "${rows[@]}" > bench/results/run.json << 'PY'
import json, sys
algo, frames, size, direct, note = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4]), sys.argv[5]
out = {"benchmark": "run", "algorithm": algo, "frames": frames, "stream_bytes": size,
       "bytes_per_frame": size // frames, "direct_us_per_frame": direct / frames / 1e3, "docker": note, "modes": []}
for row in sys.argv[6:]:
    name, wall, compute, transport = row.split()
    wall, compute, transport = int(wall), int(compute), int(transport)
    overhead = (wall - direct) / frames
    m = {"mode": name, "wall_ms": wall / 1e6, "overhead_us_per_frame": overhead / 1e3,
         "recorded_compute_us_per_frame": compute / frames / 1e3,
         "recorded_transport_us_per_frame": transport / frames / 1e3,
         "throughput_mib_s": size / (wall / 1e9) / 2**20}
    per_frame_compute = compute / frames
    m["overhead_percent_of_compute"] = 100 * overhead / per_frame_compute if per_frame_compute > 1e5 else None
    out["modes"].append(m)
json.dump(out, sys.stdout, indent=2)
print()
PY
python3 - << 'PY'
import json
r = json.load(open("bench/results/run.json"))
print(f"slam-run {r['algorithm']}: {r['frames']} frames of {r['bytes_per_frame'] / 2**20:.2f} MiB; "
      f"direct calls {r['direct_us_per_frame']:.3f} us/frame; docker: {r['docker']}")
print(f"{'mode':<12} {'overhead us/frame':>18} {'compute us/frame':>17} {'transport us/frame':>19} {'MiB/s':>8} {'% of compute':>13}")
for m in r["modes"]:
    pct = "n/a" if m["overhead_percent_of_compute"] is None else f"{m['overhead_percent_of_compute']:.1f}"
    print(f"{m['mode']:<12} {m['overhead_us_per_frame']:>18.1f} {m['recorded_compute_us_per_frame']:>17.2f} "
          f"{m['recorded_transport_us_per_frame']:>19.1f} {m['throughput_mib_s']:>8.0f} {pct:>13}")
PY
