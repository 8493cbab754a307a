#!/usr/bin/env bash
# `make test-upstream`: third-party systems in their own images (images/NAME/), driven by slam-run --image
# exactly as a user drives them, on the KITTI raw slice and on a synthetic LiDAR sequence of the matching
# sensor (LSD-SLAM, a camera system: the TUM fr3/teddy slice, monocular). Per system: a pose for every frame, a complete output stream, a timing record per frame, the
# accuracy bounds of images/NAME/bounds (derived in its README), and the container removed after the run,
# also after a failure. Then the faults: a crash inside the container (SIGSEGV sent to the adapter), a
# hang (--frame-timeout shorter than a frame's work) and a missing image give the events and exit codes
# of built-ins (4, 4, 5) and a complete output stream.
# Usage: scripts/docker/test-upstream.sh BUILD_DIR NAME...   (needs the images: make image-NAME)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$(cd "${1:?usage: test-upstream.sh BUILD_DIR NAME...}" && pwd)
shift
bin="$build/bin"
data=${SLAM_DATA:-../shared/data}
DOCKER_HOST=$(scripts/docker/host.sh "$build/docker")
export DOCKER_HOST
dir=$(mktemp -d /tmp/slamfuse-upstream.XXXXXX)
trap 'rm -rf "$dir"' EXIT
kitti="$data/kitti/raw/2011_09_26/2011_09_26_drive_0013_sync"
[ -d "$kitti" ] || { echo "test-upstream: the KITTI raw slice is not in $data (SLAM_DATA)" >&2; exit 1; }
"$bin/slam-convert" kitti --no-images "$kitti" -o "$dir/kitti.slf"

fails=0
check() { # check NAME COMMAND...
  if "${@:2}"; then echo "ok    $1"; else echo "FAIL  $1"; fails=$((fails + 1)); fi
}
# Containers of slam-run are named slamfuse-run-HOST-PID-RANDOM (lib/run/docker.cpp): one whose slam-run
# has ended is left over. Runs of others on the same daemon (their slam-run alive) are not this test's.
no_leftover() {
  local name pid
  for name in $(docker ps -a --filter label=slamfuse.run --format '{{.Names}}'); do
    pid=${name%-*} && pid=${pid##*-}
    kill -0 "$pid" 2> /dev/null || { echo "  left over: $name"; return 1; }
  done
}
# complete OUT FRAMES: the stream is complete, with FRAMES online estimated poses and FRAMES timing records
complete() {
  "$bin/slam-convert" info --json -i "$1" | python3 -c '
import json, sys
counts = {c["type"]: c["records"] for c in json.load(sys.stdin)["counts"]}
want = int(sys.argv[1])
poses, timings = counts.get("estimated-pose", 0), counts.get("timing", 0)
ok = poses >= want and timings == want
print(f"  {poses} estimated poses (online and final), {timings} timing records, {want} frames")
sys.exit(0 if ok else 1)' "$2"
}
# ate OUT ALIGN MAX [slam-eval args]: APE RMSE (m) after ALIGN within MAX
ate() {
  local out=$1 align=$2 max=$3
  shift 3
  "$bin/slam-eval" --json --align "$align" "$@" -i "$out" 2> /dev/null | python3 -c '
import json, sys
rmse = json.load(sys.stdin)["ape"]["trans"]["rmse"]
print(f"  ATE ({sys.argv[1]}) {rmse:.3f} m, bound {sys.argv[2]} m")
sys.exit(0 if rmse <= float(sys.argv[2]) else 1)' "$align" "$max"
}
# run_ok NAME ALGORITHM IN OUT [slam-run args]
run_ok() {
  "$bin/slam-run" "$2" --image "slamfuse/$1" "${@:5}" --quiet < "$3" > "$4" 2> "$4.err" || { cat "$4.err"; return 1; }
}
bound() { awk -v key="$2" '$1 == key {print $2}' "images/$1/bounds"; }
event() { # event OUT KIND TEXT: slam-eval's failure is that event, its message has TEXT
  "$bin/slam-eval" --json -i "$1" 2> /dev/null | python3 -c '
import json, sys
reason = json.load(sys.stdin)["failure"].get("reason", "")
print("  failure:", reason)
sys.exit(0 if reason.startswith("event " + sys.argv[1]) and sys.argv[2] in reason else 1)' "$2" "$3"
}
expect_exit() { # expect_exit CODE TEXT COMMAND...: stderr has TEXT, exit CODE
  local code=0
  "${@:3}" 2> "$dir/err" || code=$?
  [ "$code" = "$1" ] && grep -qF "$2" "$dir/err" || { echo "  got exit $code: $(cat "$dir/err")"; return 1; }
}

system() { # system NAME ALGORITHM BEAMS [slam-run args]
  local name=$1 algorithm=$2 beams=$3 fov=""
  [ "$beams" = 64 ] && fov="--fov-up 2 --fov-down -24.8" # the HDL-64E's, as KITTI's
  shift 3
  local args=("$@")
  docker image inspect "slamfuse/$name" > /dev/null 2>&1 || {
    echo "FAIL  slamfuse/$name is not built (make image-$name)"
    fails=$((fails + 1))
    return
  }
  echo "== $name ($algorithm) in slamfuse/$name"
  check "$name: the KITTI raw slice through --image" run_ok "$name" "$algorithm" "$dir/kitti.slf" "$dir/$name.kitti.slf" "${args[@]}"
  check "  a complete stream, a pose and a timing record for each of the 40 frames" complete "$dir/$name.kitti.slf" 40
  check "  ATE after SE(3) within its bound" ate "$dir/$name.kitti.slf" se3 "$(bound "$name" kitti_se3)" --associate nearest --max-dt 0.03
  check "  ATE unaligned within its bound" ate "$dir/$name.kitti.slf" none "$(bound "$name" kitti_none)" --associate nearest --max-dt 0.03
  check "  slam-eval reports the transport to the container and back" bash -c "'$bin/slam-eval' --json -i '$dir/$name.kitti.slf' 2> /dev/null | python3 -c 'import json, sys; t = json.load(sys.stdin)[\"timing\"][\"transport_ms\"]; print(\"  transport ms/frame: median\", t[\"median\"]); sys.exit(0 if t[\"median\"] > 0 else 1)'"
  check "  its container is removed" no_leftover
  "$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames 100 --beams "$beams" $fov \
    --seed 3 -o "$dir/synth$beams.slf"
  check "$name: a synthetic $beams-beam corridor (100 frames)" run_ok "$name" "$algorithm" "$dir/synth$beams.slf" "$dir/$name.synth.slf" "${args[@]}"
  check "  a complete stream, a pose and a timing record for each of the 100 frames" complete "$dir/$name.synth.slf" 100
  if [ -n "$(bound "$name" synth_se3)" ]; then
    check "  ATE after SE(3) within its bound" ate "$dir/$name.synth.slf" se3 "$(bound "$name" synth_se3)"
  else
    echo "note    no accuracy bound on the synthetic corridor: images/$name/README.md says why"
    ate "$dir/$name.synth.slf" se3 1e9 || true
  fi
  faults "$name" "$algorithm" "$dir/kitti.slf" "${args[@]}"
}

# faults NAME ALGORITHM IN [slam-run args], as for built-ins: a crash (exit 4, the signal named), a hang
# (exit 4), a missing image (exit 5). IN must keep the adapter busy for a few seconds.
faults() {
  local name=$1 algorithm=$2 in=$3
  shift 3
  local args=("$@")
  "$bin/slam-run" "$algorithm" --image "slamfuse/$name" "${args[@]}" --quiet < "$in" > "$dir/crash.slf" 2> "$dir/crash.err" &
  local run=$! pid=""
  for _ in $(seq 1 100); do
    box=$(docker ps -q --filter label=slamfuse.run --filter "name=-$run-" | head -1) # this run's own
    [ -n "$box" ] && pid=$(docker top "$box" -eo pid,args 2> /dev/null | awk '/slam-adapter/ && !/--idle/ {print $1; exit}')
    [ -n "$pid" ] && break
    sleep 0.1
  done
  sleep 1.5 # past the handshake, inside the frames
  [ -n "$pid" ] && kill -SEGV "$pid" 2> /dev/null || true
  local code=0
  wait "$run" || code=$?
  check "$name: a crash inside the container: exit 4, the signal named" bash -c "[ $code = 4 ] && grep -q 'killed by signal 11 (SIGSEGV) inside the container' '$dir/crash.err' || { echo '  exit $code:' \$(cat '$dir/crash.err'); exit 1; }"
  check "  a complete stream with the input and the failure event" event "$dir/crash.slf" crashed "SIGSEGV"
  check "  its container is removed" no_leftover
  check "$name: a hang (--frame-timeout 0.005): exit 4" expect_exit 4 "no answer within" \
    "$bin/slam-run" "$algorithm" --image "slamfuse/$name" "${args[@]}" --frame-timeout 0.005 --quiet -i "$in" -o "$dir/hang.slf"
  check "  a complete stream with the timeout event" event "$dir/hang.slf" timeout "no answer within"
  check "  its container is removed" no_leftover
  check "$name: a missing image: exit 5" expect_exit 5 "no image 'slamfuse/$name:no-such-tag'" \
    "$bin/slam-run" "$algorithm" --image "slamfuse/$name:no-such-tag" --quiet -i "$in" -o "$dir/missing.slf"
}

# kiss-icp: single-threaded (bit-reproducible). Its pose moved to the record's stamp is nearer the OXTS
# ground truth at that stamp than upstream's own pose (the sweep's end, ~50 ms later), unaligned.
kiss_icp() {
  system kiss-icp kiss-icp 64 --param max_num_threads=1
  run_ok kiss-icp kiss-icp "$dir/kitti.slf" "$dir/kiss-end.slf" --param max_num_threads=1 --param pose_time=end
  check "kiss-icp: pose_time=stamp is nearer the truth than upstream's end-of-sweep pose" python3 - \
    "$("$bin/slam-eval" --json --align none --associate nearest --max-dt 0.03 -i "$dir/kiss-icp.kitti.slf" 2> /dev/null)" \
    "$("$bin/slam-eval" --json --align none --associate nearest --max-dt 0.03 -i "$dir/kiss-end.slf" 2> /dev/null)" <<'PY'
import json, sys
stamp, end = (json.loads(a)["ape"]["trans"]["rmse"] for a in sys.argv[1:3])
print(f"  unaligned ATE: {stamp:.3f} m at the stamp, {end:.3f} m at the end of the sweep")
sys.exit(0 if stamp < 0.8 * end else 1)
PY
}

# floam: deterministic (one thread: Ceres is run single-threaded by upstream), on a 16-beam corridor.
floam() { system floam floam 16; }

# lsd-slam: a camera system (monocular, direct). Multi-threaded (mapping and the constraint search run
# beside tracking), so runs differ: the bounds in images/lsd-slam/bounds are the spread of repeated runs
# (README). Monocular scale is arbitrary: the ATE after Sim(3), of the final poses (after finalize()).
# lsd_seq KEY IN FRAMES TITLE: IN through --image, a complete stream with a timing record a frame and at
# least KEY_online online and KEY_final final poses (bounds), the ATE after Sim(3) within KEY_sim3.
lsd_seq() {
  local key=$1 in=$2 frames=$3 title=$4 out="$dir/lsd-slam.$1.slf"
  check "lsd-slam: $title through --image" run_ok lsd-slam lsd-slam "$in" "$out"
  check "  a complete stream, a timing record for each of the $frames frames" complete "$out" "$frames"
  check "  online and final poses: at least $(bound lsd-slam "${key}_online") and $(bound lsd-slam "${key}_final")" \
    lsd_poses "$out" "$(bound lsd-slam "${key}_online")" "$(bound lsd-slam "${key}_final")"
  check "  ATE after Sim(3) within its bound" ate "$out" sim3 "$(bound lsd-slam "${key}_sim3")"
  check "  its container is removed" no_leftover
}
lsd_poses() { # lsd_poses OUT ONLINE FINAL: at least ONLINE online and FINAL final estimated poses
  python3 - "$2" "$3" "$("$bin/slam-convert" info --json -i "$1")" "$("$bin/slam-eval" --json -i "$1" 2> /dev/null)" <<'PY'
import json, re, sys
counts = {c["type"]: c["records"] for c in json.loads(sys.argv[3])["counts"]}
# slam-eval evaluates the final poses when there are any, and says how many
said = [re.match(r"evaluating the (\d+) final", w) for w in json.loads(sys.argv[4])["warnings"]]
final = next((int(m.group(1)) for m in said if m), 0)
online = counts.get("estimated-pose", 0) - final
print(f"  {online} online, {final} final poses")
sys.exit(0 if online >= int(sys.argv[1]) and final >= int(sys.argv[2]) else 1)
PY
}
lsd_slam() {
  docker image inspect slamfuse/lsd-slam > /dev/null 2>&1 || {
    echo "FAIL  slamfuse/lsd-slam is not built (make image-lsd-slam)"
    fails=$((fails + 1))
    return
  }
  echo "== lsd-slam (lsd-slam) in slamfuse/lsd-slam"
  "$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" -o "$dir/teddy.slf" 2> /dev/null
  lsd_seq teddy "$dir/teddy.slf" 157 "TUM fr3/teddy, monocular"
  faults lsd-slam lsd-slam "$dir/teddy.slf"
}

for name in "$@"; do
  case "$name" in
  kiss-icp) kiss_icp ;;
  floam) floam ;;
  lsd-slam) lsd_slam ;;
  *) echo "FAIL  no test for $name"; fails=$((fails + 1)) ;;
  esac
done
echo "test-upstream: $fails failure(s)"
[ "$fails" = 0 ]
