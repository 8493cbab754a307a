#!/usr/bin/env bash
# `make test-upstream`: third-party systems in their own images (images/NAME/), driven by slam-run --image
# exactly as a user drives them: the LiDAR systems on the KITTI raw slice and on a synthetic LiDAR sequence
# of the matching sensor, ORB-SLAM2 on the TUM fr3/teddy slice (RGB-D, mono), EuRoC V1_01 and KITTI
# odometry 03 (stereo) and a synthetic RGB-D loop, LSD-SLAM on teddy (monocular) and a synthetic loop seen sideways. Per system: a pose for every frame, a complete output stream, a timing record per frame, the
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

fails=0
check() { # check NAME COMMAND...
  if "${@:2}"; then echo "ok    $1"; else echo "FAIL  $1"; fails=$((fails + 1)); fi
}
# The daemon may be shared (other checkouts' runs, other tests): only our own slam-run's containers count.
# slam-run names each container slamfuse-run-HOST-PID-RANDOM (lib/run/docker.cpp), PID its own.
host=$(hostname | tr -c 'A-Za-z0-9_.\n-' '-' | cut -c1-40)
last_run="" # the pid of the last slam-run started by run_ok or expect_exit
containers_of() { docker ps -aq --filter "name=slamfuse-run-$host-$1-"; }
no_leftover() { [ -n "$last_run" ] && [ -z "$(containers_of "$last_run")" ]; }
# complete OUT FRAMES [POSES]: the stream is complete, with FRAMES timing records and at least POSES
# (default FRAMES) estimated poses, online and final
complete() {
  "$bin/slam-convert" info --json -i "$1" | python3 -c '
import json, sys
counts = {c["type"]: c["records"] for c in json.load(sys.stdin)["counts"]}
want, want_poses = int(sys.argv[1]), int(sys.argv[2])
poses, timings = counts.get("estimated-pose", 0), counts.get("timing", 0)
ok = poses >= want_poses and timings == want
print(f"  {poses} estimated poses (online and final), {timings} timing records, {want} frames")
sys.exit(0 if ok else 1)' "$2" "${3:-$2}"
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
  "$bin/slam-run" "$2" --image "slamfuse/$1" "${@:5}" --quiet < "$3" > "$4" 2> "$4.err" &
  last_run=$!
  wait "$last_run" || { cat "$4.err"; return 1; }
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
  "${@:3}" 2> "$dir/err" &
  last_run=$!
  wait "$last_run" || code=$?
  [ "$code" = "$1" ] && grep -qF "$2" "$dir/err" || { echo "  got exit $code: $(cat "$dir/err")"; return 1; }
}

# The per-system settings the helpers below read: run_args (slam-run's, e.g. --param), eval_args
# (slam-eval's association with the ground truth), min_poses (fewer poses than frames expected: a
# monocular system's initialisation; empty: a pose a frame).
run_args=()
eval_args=()
min_poses=""
built() { # built NAME: the image exists
  docker image inspect "slamfuse/$1" > /dev/null 2>&1 && return
  echo "FAIL  slamfuse/$1 is not built (make image-$1)"
  fails=$((fails + 1))
  return 1
}
# sequence NAME ALGORITHM KEY IN FRAMES TITLE: IN through --image; a complete stream with a pose and a timing
# record a frame, the ATE bounds KEY_se3, KEY_none, KEY_sim3 of images/NAME/bounds (those there are), and
# the container removed. The output: $dir/NAME.KEY.slf.
sequence() {
  local name=$1 algorithm=$2 key=$3 in=$4 frames=$5 title=$6 out="$dir/$1.$3.slf" align bounded=""
  check "$name: $title through --image" run_ok "$name" "$algorithm" "$in" "$out" "${run_args[@]}"
  if [ -z "$min_poses" ]; then
    check "  a complete stream, a pose and a timing record for each of the $frames frames" complete "$out" "$frames"
  else
    check "  a complete stream, a timing record for each of the $frames frames, $min_poses poses or more" \
      complete "$out" "$frames" "$min_poses"
  fi
  for align in se3 none sim3 origin; do
    [ -n "$(bound "$name" "${key}_$align")" ] || continue
    bounded=1
    check "  ATE ($align) within its bound" ate "$out" "$align" "$(bound "$name" "${key}_$align")" "${eval_args[@]}"
  done
  if [ -z "$bounded" ]; then
    echo "note    no accuracy bound on $title: images/$name/README.md says why"
    ate "$out" se3 1e9 "${eval_args[@]}" || true
  fi
  check "  its container is removed" no_leftover
}
transport() { # transport OUT: slam-eval reports the transport to the container and back
  "$bin/slam-eval" --json -i "$1" 2> /dev/null | python3 -c '
import json, sys
t = json.load(sys.stdin)["timing"]["transport_ms"]
print("  transport ms/frame: median", t["median"])
sys.exit(0 if t["median"] > 0 else 1)'
}
# faults NAME ALGORITHM IN, as for built-ins: a crash (exit 4, the signal named), a hang (exit 4), a
# missing image (exit 5), each with a complete output stream. IN must take the adapter a few seconds.
faults() {
  local name=$1 algorithm=$2 in=$3
  "$bin/slam-run" "$algorithm" --image "slamfuse/$name" "${run_args[@]}" --quiet < "$in" > "$dir/crash.slf" 2> "$dir/crash.err" &
  local run=$! pid=""
  last_run=$run
  for _ in $(seq 1 100); do
    box=$(containers_of "$run" | head -1)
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
    "$bin/slam-run" "$algorithm" --image "slamfuse/$name" "${run_args[@]}" --frame-timeout 0.005 --quiet -i "$in" -o "$dir/hang.slf"
  check "  a complete stream with the timeout event" event "$dir/hang.slf" timeout "no answer within"
  check "  its container is removed" no_leftover
  check "$name: a missing image: exit 5" expect_exit 5 "no image 'slamfuse/$name:no-such-tag'" \
    "$bin/slam-run" "$algorithm" --image "slamfuse/$name:no-such-tag" --quiet -i "$in" -o "$dir/missing.slf"
}

# [synth_fov="--fov-up U --fov-down D"] lidar NAME ALGORITHM BEAMS [slam-run args]: the KITTI raw slice, a
# synthetic corridor of BEAMS beams (the HDL-64E's field of view for 64, or synth_fov), faults.
lidar() {
  local name=$1 algorithm=$2 beams=$3 fov=${synth_fov:-}
  [ -z "$fov" ] && [ "$beams" = 64 ] && fov="--fov-up 2 --fov-down -24.8" # the HDL-64E's, as KITTI's
  shift 3
  run_args=("$@")
  built "$name" || return 0
  echo "== $name ($algorithm) in slamfuse/$name"
  [ -f "$dir/kitti.slf" ] || "$bin/slam-convert" kitti --no-images "$kitti" -o "$dir/kitti.slf"
  eval_args=(--associate nearest --max-dt 0.03)
  sequence "$name" "$algorithm" kitti "$dir/kitti.slf" 40 "the KITTI raw slice"
  check "  slam-eval reports the transport to the container and back" transport "$dir/$name.kitti.slf"
  "$bin/slam-convert" synthetic --sensors lidar --trajectory corridor --speed 10 --frames 100 --beams "$beams" $fov \
    --seed 3 -o "$dir/synth$beams.slf"
  eval_args=()
  sequence "$name" "$algorithm" synth "$dir/synth$beams.slf" 100 "a synthetic $beams-beam corridor (100 frames${fov:+, $fov})"
  faults "$name" "$algorithm" "$dir/kitti.slf"
}

# ATE after SE(3) (m) of OUT against the truth at each stamp + OFFSET s (interpolated: the synthetic truth
# is smooth), e.g. ate_at out.slf 0.1: the estimate taken as the truth 0.1 s after its stamp.
ate_at() {
  "$bin/slam-eval" --json --align se3 --associate interpolate --t-offset="$2" -i "$1" 2> /dev/null |
    python3 -c 'import json, sys; print(json.load(sys.stdin)["ape"]["trans"]["rmse"])'
}
# best_offset OUT WANT: of the offsets -0.1, 0, 0.1 s, the truth at stamp + WANT fits OUT best.
best_offset() {
  python3 - "$2" "$(ate_at "$1" -0.1)" "$(ate_at "$1" 0)" "$(ate_at "$1" 0.1)" <<'PY'
import sys
want, ates = float(sys.argv[1]), dict(zip((-0.1, 0.0, 0.1), map(float, sys.argv[2:5])))
print("  ATE after SE(3) against the truth at stamp + -0.1 / 0 / +0.1 s:", " / ".join(f"{a:.3f}" for a in ates.values()), "m")
sys.exit(0 if min(ates, key=ates.get) == want else 1)
PY
}

# kiss-icp: single-threaded (bit-reproducible). Its pose moved to the record's stamp is nearer the OXTS
# ground truth at that stamp than upstream's own pose (the sweep's end, ~50 ms later), unaligned. The
# synthetic corridor without ground returns (beams 0 to +15 deg): on a flat ground upstream's point-to-point
# ICP locks onto the scan rings and stays put (images/kiss-icp/README.md, "Flat ground").
kiss_icp() {
  synth_fov="--fov-up 15 --fov-down 0" lidar kiss-icp kiss-icp 64 --param max_num_threads=1
  run_ok kiss-icp kiss-icp "$dir/kitti.slf" "$dir/kiss-end.slf" --param max_num_threads=1 --param pose_time=end
  check "kiss-icp: pose_time=stamp is nearer the truth than upstream's end-of-sweep pose" python3 - \
    "$("$bin/slam-eval" --json --align none --associate nearest --max-dt 0.03 -i "$dir/kiss-icp.kitti.slf" 2> /dev/null)" \
    "$("$bin/slam-eval" --json --align none --associate nearest --max-dt 0.03 -i "$dir/kiss-end.slf" 2> /dev/null)" <<'PY'
import json, sys
stamp, end = (json.loads(a)["ape"]["trans"]["rmse"] for a in sys.argv[1:3])
print(f"  unaligned ATE: {stamp:.3f} m at the stamp, {end:.3f} m at the end of the sweep")
sys.exit(0 if stamp < 0.8 * end else 1)
PY
  run_ok kiss-icp kiss-icp "$dir/synth64.slf" "$dir/kiss-synth-end.slf" --param max_num_threads=1 --param pose_time=end
  check "kiss-icp: on the synthetic corridor (truth at every instant) its pose is the stamp's" best_offset "$dir/kiss-icp.synth.slf" 0
  check "  and pose_time=end's is the sweep's end, 0.1 s later" best_offset "$dir/kiss-synth-end.slf" 0.1
}

# floam: deterministic (one thread: Ceres is run single-threaded by upstream), on a 16-beam corridor.
floam() { lidar floam floam 16; }

# orb-slam2 (multi-threaded: local mapping and loop closing run beside tracking, so runs differ a little):
# RGB-D on the TUM fr3/teddy slice and on a synthetic RGB-D loop, stereo on EuRoC V1_01 (rectified by the
# adapter) and KITTI odometry 03 (rectified already), monocular on teddy (ATE after Sim(3)).
orb_slam2() {
  built orb-slam2 || return 0
  echo "== orb-slam2 (orb-slam2) in slamfuse/orb-slam2"
  "$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" -o "$dir/teddy.slf"
  "$bin/slam-convert" synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3 \
    -o "$dir/synth-rgbd.slf"
  run_args=()
  eval_args=()
  sequence orb-slam2 orb-slam2 teddy "$dir/teddy.slf" 157 "TUM fr3/teddy, RGB-D"
  sequence orb-slam2 orb-slam2 synth "$dir/synth-rgbd.slf" 100 "a synthetic RGB-D loop (100 frames)"
  local euroc="$data/euroc/V1_01_easy"
  "$bin/slam-convert" euroc "$euroc" --groundtruth "$euroc/mav0/state_groundtruth_estimate0/groundtruth_tum.txt" \
    -o "$dir/euroc.slf" 2> /dev/null
  "$bin/slam-convert" kitti "$data/kitti/odometry/dataset/sequences/03" -o "$dir/kitti03.slf" 2> /dev/null
  sequence orb-slam2 orb-slam2 euroc "$dir/euroc.slf" 30 "EuRoC V1_01 (the drone at rest), stereo rectified"
  sequence orb-slam2 orb-slam2 kitti03 "$dir/kitti03.slf" 5 "KITTI odometry 03 (5 pairs), stereo"
  run_args=(--param mode=mono)
  min_poses=$(bound orb-slam2 teddy_mono_poses)
  sequence orb-slam2 orb-slam2 teddy_mono "$dir/teddy.slf" 157 "TUM fr3/teddy, monocular"
  run_args=()
  min_poses=""
  faults orb-slam2 orb-slam2 "$dir/teddy.slf"
}

# aloam: deterministic (lock step per scan, Ceres on one thread), on a 64-beam corridor with the HDL-64E's
# field of view: its 64-line scan registration is KITTI's sensor's (upstream's HDL_64 launch file).
aloam() { lidar aloam aloam 64; }

# lego-loam: deterministic (lock step per scan until its four nodes are idle, GTSAM without TBB), on a
# 64-beam corridor with the HDL-64E's field of view: its hdl64 preset, the one KITTI's sensor takes (the
# stream's 64 beams pick it). The ATE is of its final trajectory (the key poses), as slam-eval takes it;
# then the KITTI slice again without it (final_trajectory=false): the per-scan poses, their own bounds.
lego_loam() {
  lidar lego-loam lego-loam 64
  built lego-loam > /dev/null || return 0
  run_args=(--param final_trajectory=false)
  eval_args=(--associate nearest --max-dt 0.03)
  sequence lego-loam lego-loam kitti_online "$dir/kitti.slf" 40 "the KITTI raw slice, per-scan poses (final_trajectory=false)"
  run_args=()
  eval_args=()
}

# lsd-slam: a camera system (monocular, direct). Multi-threaded (mapping and the constraint search run
# beside tracking), so runs differ: the bounds in images/lsd-slam/bounds are the spread of repeated runs
# (README). Monocular scale is arbitrary: the ATE after Sim(3), of the final poses (after finalize()).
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
  built lsd-slam || return 0
  echo "== lsd-slam (lsd-slam) in slamfuse/lsd-slam"
  "$bin/slam-convert" tum "$data/tum/rgbd_dataset_freiburg3_teddy" -o "$dir/teddy.slf" 2> /dev/null
  run_args=()
  eval_args=()
  local online final
  online=$(bound lsd-slam teddy_online) final=$(bound lsd-slam teddy_final)
  min_poses=$((online + final))
  sequence lsd-slam lsd-slam teddy "$dir/teddy.slf" 157 "TUM fr3/teddy, monocular"
  check "  online and final poses: at least $online and $final" lsd_poses "$dir/lsd-slam.teddy.slf" "$online" "$final"
  # The synthetic loop with the camera looking sideways (left, into the loop): LSD-SLAM's random depth
  # initialisation needs motion parallel to the image plane (upstream's README); looking forward, it
  # takes the forward motion for a pitch (images/lsd-slam/README.md, "The synthetic loop").
  "$bin/slam-convert" synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3 \
    --camera-yaw 90 --quiet -o "$dir/synth-side.slf"
  min_poses=190
  sequence lsd-slam lsd-slam synth_side "$dir/synth-side.slf" 100 "a synthetic loop, camera looking sideways (100 frames, 10 m)"
  check "  online and final poses: at least 95 and 95" lsd_poses "$dir/lsd-slam.synth_side.slf" 95 95
  # The crop: 344 x 264 is cut to the centred 336 x 256 (multiples of 16), the principal point moved.
  "$bin/slam-convert" synthetic --sensors rgbd --frames 100 --trajectory loop --speed 2 --rate 20 --seed 3 \
    --camera-yaw 90 --width 344 --height 264 --quiet -o "$dir/synth-crop.slf"
  sequence lsd-slam lsd-slam synth_crop "$dir/synth-crop.slf" 100 "the same loop at 344 x 264 (cropped to 336 x 256)"
  # Undistortion and crop on real images: EuRoC V1_01's cam0 (752 x 480, radtan) with the drone at rest.
  "$bin/slam-convert" euroc "$data/euroc/V1_01_easy" \
    --groundtruth "$data/euroc/V1_01_easy/mav0/state_groundtruth_estimate0/groundtruth_tum.txt" -o "$dir/euroc.slf" 2> /dev/null
  min_poses=60 eval_args=(--poses online) # at rest: its online poses against the start (origin alignment)
  sequence lsd-slam lsd-slam euroc "$dir/euroc.slf" 30 "EuRoC V1_01 cam0 (radtan, cropped to 736 x 480), at rest"
  eval_args=()
  min_poses=""
  faults lsd-slam lsd-slam "$dir/teddy.slf"
}

for name in "$@"; do
  case "$name" in
  kiss-icp) kiss_icp ;;
  floam) floam ;;
  aloam) aloam ;;
  lego-loam) lego_loam ;;
  orb-slam2) orb_slam2 ;;
  lsd-slam) lsd_slam ;;
  *) echo "FAIL  no test for $name"; fails=$((fails + 1)) ;;
  esac
done
echo "test-upstream: $fails failure(s)"
[ "$fails" = 0 ]
