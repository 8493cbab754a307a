#!/usr/bin/env bash
# A real container test of slam-run (the `make test-docker` of issue 5): installs Debian's docker.io if
# missing, starts a private dockerd (stopped by its pid at the end), builds an image from a root filesystem
# with no registry, and checks that runs through --image and --container give the same poses as the
# in-process run; that payloads go through shared memory there (a folder bind-mounted into the container)
# with the same answers as through pipes; that a --frame-timeout also ends the hung process inside a
# --container; then the clear errors for a missing container and a missing image, and that a container
# made by --image is removed (with its shared folder) also after a failure; and that an adapter that cannot
# start inside (a program missing a library, or missing) fails at once with docker's or the loader's words
# and a complete output stream.
# Usage: scripts/docker/test.sh [BUILD_DIR]   (needs root for dockerd)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$(cd "${1:-build}" && pwd)
bin="$build/bin"
here=scripts/docker
for tool in slam-run slam-adapter slam-convert slam-eval stream-fixture fault-adapter; do
  [ -x "$bin/$tool" ] || { echo "test-docker: $bin/$tool is not built" >&2; exit 1; }
done
scripts/deps.sh docker > /dev/null # docker.io, unless another engine is there

dir=$(mktemp -d /tmp/slamfuse-docker.XXXXXX)
box=slamfuse-test-box
cleanup() {
  docker rm -f "$box" > /dev/null 2>&1 || true
  "$here/dockerd-stop.sh" "$dir/d"
  rm -rf "$dir"
}
trap cleanup EXIT
DOCKER_HOST=$("$here/dockerd-start.sh" "$dir/d")
export DOCKER_HOST
image=slamfuse-adapter:test
"$here/build-image.sh" "$bin/slam-adapter" "$image" "$bin/fault-adapter" > /dev/null
# slam-convert beside it, without a library it needs (and slam-adapter does not): it cannot load.
broken=slamfuse-adapter:broken
LEAVE_OUT=libyaml-cpp "$here/build-image.sh" "$bin/slam-adapter" "$broken" "$bin/slam-convert" > /dev/null

fails=0
check() { # check NAME COMMAND...: runs it, counts a failure
  if "${@:2}"; then echo "ok    $1"; else echo "FAIL  $1"; fails=$((fails + 1)); fi
}
same_poses() { # same estimated poses (online and final), and there are ${3:-40} of them (20 frames, twice)
  python3 "$here/poses.py" "$1" > "$dir/a.txt" && python3 "$here/poses.py" "$2" > "$dir/b.txt" &&
    cmp -s "$dir/a.txt" "$dir/b.txt" && [ "$(wc -l < "$dir/a.txt")" = "${3:-40}" ]
}
no_shm_left() { ! compgen -G "/dev/shm/slamfuse-run-*" > /dev/null && [ -z "$(ls -A "$dir/shm")" ]; }
not_running_inside() { # the container runs no process named $1 (within 5 s)
  for _ in $(seq 1 25); do docker top "$box" | grep -q "$1" || return 0; sleep 0.2; done
  docker top "$box"
  return 1
}
expect_error() { # expect_error CODE TEXT COMMAND...
  local code=0 err
  err=$("${@:3}" 2>&1 > /dev/null < "$dir/in.slf") || code=$?
  [ "$code" = "$1" ] && grep -qF "$2" <<< "$err" || { echo "  got exit $code: $err"; return 1; }
}
no_leftover() { [ -z "$(docker ps -aq --filter name=slamfuse-run-)" ]; }

"$bin/stream-fixture" make --frames 20 > "$dir/in.slf"
# 64 x 64 images (4160-byte payloads, over the 4096 bytes from which payloads go through shared memory);
# the digest algorithm answers each image with its hash, so equal poses mean equal bytes handed over.
"$bin/stream-fixture" make --frames 20 --width 64 --height 64 > "$dir/big.slf"
mkdir -p "$dir/shm"
"$bin/slam-run" --transport pipe --exec "$bin/fault-adapter digest" < "$dir/big.slf" > "$dir/digest-local.slf"
"$bin/slam-run" gt --param final=true < "$dir/in.slf" > "$dir/local.slf"
check "--image gives the in-process poses" \
  bash -c "'$bin/slam-run' gt --param final=true --image $image < '$dir/in.slf' > '$dir/image.slf'"
check "  same poses" same_poses "$dir/local.slf" "$dir/image.slf"
check "  its container is removed" no_leftover
check "--image through shared memory gives the same image hashes" \
  bash -c "'$bin/slam-run' --transport shm --image $image --exec 'fault-adapter digest' < '$dir/big.slf' > '$dir/digest-image.slf'"
check "  same poses" same_poses "$dir/digest-local.slf" "$dir/digest-image.slf" 20
check "  its container and shared folder are removed" bash -c "$(declare -f no_leftover no_shm_left); dir='$dir'; no_leftover && no_shm_left"
docker run -d --network none -v "$dir/shm:/shm" --name "$box" "$image" > /dev/null
check "--container gives the in-process poses" \
  bash -c "'$bin/slam-run' gt --param final=true --container $box < '$dir/in.slf' > '$dir/container.slf'"
check "  same poses" same_poses "$dir/local.slf" "$dir/container.slf"
check "--container through shared memory (--shm-dir HOST:CONTAINER) gives the same image hashes" \
  bash -c "'$bin/slam-run' --transport shm --shm-dir '$dir/shm:/shm' --container $box --exec 'fault-adapter digest' < '$dir/big.slf' > '$dir/digest-container.slf'"
check "  same poses" same_poses "$dir/digest-local.slf" "$dir/digest-container.slf" 20
check "  nothing left in the shared folder" no_shm_left
check "--container without a shared folder: payloads through the pipe, same hashes" \
  bash -c "'$bin/slam-run' --container $box --exec 'fault-adapter digest' < '$dir/big.slf' > '$dir/digest-pipe.slf'"
check "  same poses" same_poses "$dir/digest-local.slf" "$dir/digest-pipe.slf" 20
check "a hung algorithm in --container: --frame-timeout ends it, exit 4" \
  expect_error 4 "no answer within 2" "$bin/slam-run" --container $box --exec "fault-adapter" --param mode=hang --param at=3 --frame-timeout 2
check "  and the process inside the container is gone too" not_running_inside fault-adapter
check "a missing container: one clear error, exit 5" \
  expect_error 5 "slam-run: error: did not start: no container named 'no-such-box'" "$bin/slam-run" gt --container no-such-box
check "a missing image: one clear error, exit 5" \
  expect_error 5 "slam-run: error: did not start: no image 'no-such-image:1' in the local docker" "$bin/slam-run" gt --image no-such-image:1
check "a refusal inside an --image container: exit 2" \
  expect_error 2 "this adapter serves 'null', not 'gt'" "$bin/slam-run" gt --image $image --exec "slam-adapter null"
check "  its container is removed after the failure" no_leftover
complete_with() { # the output is complete, holds the input's 20 ground-truth poses, and slam-eval's failure names $1
  "$bin/slam-convert" info --json -i "$dir/out.slf" | python3 -c '
import json, sys
counts = json.load(sys.stdin)["counts"]
sys.exit(0 if sum(c["records"] for c in counts if c["type"] == "ground-truth-pose") == 20 else 1)' &&
    "$bin/slam-eval" --json -i "$dir/out.slf" 2> /dev/null | python3 -c '
import json, sys
reason = json.load(sys.stdin)["failure"]["reason"]
sys.exit(0 if reason.startswith("did not start: ") and sys.argv[1] in reason else 1)' "$1"
}
check "an adapter missing a library in --image: exit 5 at once, the loader's words" \
  expect_error 5 "did not start: adapter 'slam-convert' in a container of image '$broken' exited with status 127 before its handshake; its stderr: slam-convert: error while loading shared libraries: libyaml-cpp" \
  timeout 30 "$bin/slam-run" gt --image $broken --exec slam-convert -o "$dir/out.slf"
check "  a complete output stream with the input and the event" complete_with "error while loading shared libraries"
check "  its container is removed" no_leftover
# (docker exec writes its "executable file not found" on stdout, where a stream was expected)
check "a missing adapter program in --container: exit 5 at once, docker exec's status" \
  expect_error 5 "did not start: adapter 'no-such-adapter' in container '$box' exited with status 126 before its handshake (its output: bad magic" \
  timeout 30 "$bin/slam-run" gt --container $box --exec no-such-adapter -o "$dir/out.slf"
check "  a complete output stream with the input and the event" complete_with "no-such-adapter"

# Container names and removal (issue 21): runs whose input is held open on a FIFO (the container is made
# before the first byte is read), so that the containers can be seen, and slam-run signalled, mid-run.
held() { # held NAME COMMAND...: starts COMMAND reading $dir/NAME.fifo (held open on fd 7 or 8) in the background
  rm -f "$dir/$1.fifo" && mkfifo "$dir/$1.fifo"
  "${@:2}" < "$dir/$1.fifo" > "$dir/$1.slf" 2> "$dir/$1.err" &
}
containers() { docker ps -a --filter label=slamfuse.run --format '{{.Names}}' | sort; }
wait_containers() { # wait_containers N: until N containers of slam-run exist (10 s at most)
  for _ in $(seq 1 50); do [ "$(containers | wc -l)" -ge "$1" ] && return 0; sleep 0.2; done
  containers
  return 1
}
gone_within() { # no container of slam-run within $1 s
  for _ in $(seq 1 $(($1 * 5))); do no_leftover && return 0; sleep 0.2; done
  docker ps -a --filter name=slamfuse-run-
  return 1
}
# Two runs as PID 1 of two PID namespaces (two CI jobs, two nodes on one engine): the old name,
# slamfuse-run-PID, was the same for both.
held one unshare --pid --fork "$bin/slam-run" gt --param final=true --image $image
exec 7> "$dir/one.fifo"
held two unshare --pid --fork "$bin/slam-run" gt --param final=true --image $image
exec 8> "$dir/two.fifo"
check "two --image runs in two PID namespaces at once: two containers" wait_containers 2
names=$(containers)
echo "  $(tr '\n' ' ' <<< "$names")"
check "  distinct names: slamfuse-run-HOST-1-RANDOM (PID 1 in both)" bash -c '
  [ "$(wc -l <<< "$1")" = 2 ] && [ "$(grep -c -E "^slamfuse-run-[A-Za-z0-9_.-]+-1-[0-9a-f]{16}$" <<< "$1")" = 2 ]' _ "$names"
cat "$dir/in.slf" >&7 && exec 7>&-
cat "$dir/in.slf" >&8 && exec 8>&-
wait
check "  both give the in-process poses" bash -c "$(declare -f same_poses); dir='$dir' here='$here'; same_poses '$dir/local.slf' '$dir/one.slf' && same_poses '$dir/local.slf' '$dir/two.slf'"
check "  both containers are removed" no_leftover
check "an adapter crash in --image: exit 4" \
  expect_error 4 "the algorithm failed" "$bin/slam-run" --image $image --exec "fault-adapter" --param mode=segv --param at=3
check "  its container is removed" no_leftover
check "a hung adapter in --image: --frame-timeout ends it, exit 4" \
  expect_error 4 "no answer within 1" "$bin/slam-run" --image $image --exec "fault-adapter" --param mode=hang --param at=3 --frame-timeout 1
check "  its container is removed" no_leftover
mid_run() { # mid_run NAME: the file header goes in; until its container runs and its -o temporary exists
  head -c 64 "$dir/in.slf" >&7
  for _ in $(seq 1 50); do
    [ -n "$(docker ps -q --filter label=slamfuse.run --filter status=running)" ] &&
      compgen -G "$dir/.$1-out.slf.tmp-*" > /dev/null && return 0
    sleep 0.2
  done
  return 1
}
for sig in TERM HUP; do # (SIGINT the same; a background job of a script ignores it, and so does slam-run then)
  held sig "$bin/slam-run" gt --image $image -o "$dir/sig-out.slf"
  pid=$!
  exec 7> "$dir/sig.fifo"
  check "slam-run --image -o FILE stopped by SIG$sig mid-run" mid_run sig
  kill -$sig $pid
  code=0 && { wait $pid; } 2> /dev/null || code=$?
  exec 7>&-
  check "  it ends by the signal (exit $code)" test "$code" = $((128 + $(kill -l $sig)))
  check "  its container is removed before it ends" no_leftover
  check "  no shared folder, no FILE and no temporary left" bash -c "$(declare -f no_shm_left); dir='$dir'; no_shm_left &&
    [ ! -e '$dir/sig-out.slf' ] && ! compgen -G '$dir/.sig-out.slf.tmp-*' > /dev/null"
done
held kill "$bin/slam-run" gt --image $image -o "$dir/kill-out.slf"
pid=$!
exec 7> "$dir/kill.fifo"
check "slam-run --image -o FILE killed with SIGKILL mid-run" mid_run kill
kill -KILL $pid
{ wait $pid; } 2> /dev/null || true
exec 7>&-
check "  its guard removes the container within 10 s" gone_within 10
check "  and the shared folder" no_shm_left
check "  no FILE, only its hidden temporary" bash -c "[ ! -e '$dir/kill-out.slf' ] && compgen -G '$dir/.kill-out.slf.tmp-*' > /dev/null"
[ "$fails" = 0 ] && echo "test-docker: all passed" || { echo "test-docker: $fails failed"; exit 1; }
