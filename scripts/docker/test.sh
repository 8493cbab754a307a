#!/usr/bin/env bash
# A real container test of slam-run (the `make test-docker` of issue 5): installs Debian's docker.io if
# missing, starts a private dockerd (stopped by its pid at the end), builds an image from a root filesystem
# with no registry, and checks that runs through --image and --container give the same poses as the
# in-process run; then the clear errors for a missing container and a missing image, and that a
# container made by --image is removed also after a failure.
# Usage: scripts/docker/test.sh [BUILD_DIR]   (needs root for dockerd)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=$(cd "${1:-build}" && pwd)
bin="$build/bin"
here=scripts/docker
for tool in slam-run slam-adapter stream-fixture; do
  [ -x "$bin/$tool" ] || { echo "test-docker: $bin/$tool is not built" >&2; exit 1; }
done
if ! command -v dockerd > /dev/null; then
  echo "test-docker: installing docker.io"
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends docker.io > /dev/null
fi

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
"$here/build-image.sh" "$bin/slam-adapter" "$image" > /dev/null

fails=0
check() { # check NAME COMMAND...: runs it, counts a failure
  if "${@:2}"; then echo "ok    $1"; else echo "FAIL  $1"; fails=$((fails + 1)); fi
}
same_poses() { # same estimated poses (online and final), and there are 40 of them (20 frames, twice)
  python3 "$here/poses.py" "$1" > "$dir/a.txt" && python3 "$here/poses.py" "$2" > "$dir/b.txt" &&
    cmp -s "$dir/a.txt" "$dir/b.txt" && [ "$(wc -l < "$dir/a.txt")" = 40 ]
}
expect_error() { # expect_error CODE TEXT COMMAND...
  local code=0 err
  err=$("${@:3}" 2>&1 > /dev/null < "$dir/in.slf") || code=$?
  [ "$code" = "$1" ] && grep -qF "$2" <<< "$err" || { echo "  got exit $code: $err"; return 1; }
}
no_leftover() { [ -z "$(docker ps -aq --filter name=slamfuse-run-)" ]; }

"$bin/stream-fixture" make --frames 20 > "$dir/in.slf"
"$bin/slam-run" gt --param final=true < "$dir/in.slf" > "$dir/local.slf"
check "--image gives the in-process poses" \
  bash -c "'$bin/slam-run' gt --param final=true --image $image < '$dir/in.slf' > '$dir/image.slf'"
check "  same poses" same_poses "$dir/local.slf" "$dir/image.slf"
check "  its container is removed" no_leftover
docker run -d --network none --name "$box" "$image" > /dev/null
check "--container gives the in-process poses" \
  bash -c "'$bin/slam-run' gt --param final=true --container $box < '$dir/in.slf' > '$dir/container.slf'"
check "  same poses" same_poses "$dir/local.slf" "$dir/container.slf"
check "a missing container: one clear error, exit 5" \
  expect_error 5 "slam-run: error: no container named 'no-such-box'" "$bin/slam-run" gt --container no-such-box
check "a missing image: one clear error, exit 5" \
  expect_error 5 "slam-run: error: no image 'no-such-image:1' in the local docker" "$bin/slam-run" gt --image no-such-image:1
check "a refusal inside an --image container: exit 2" \
  expect_error 2 "this adapter serves 'null', not 'gt'" "$bin/slam-run" gt --image $image --exec "slam-adapter null"
check "  its container is removed after the failure" no_leftover
[ "$fails" = 0 ] && echo "test-docker: all passed" || { echo "test-docker: $fails failed"; exit 1; }
