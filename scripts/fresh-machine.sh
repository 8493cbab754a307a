#!/usr/bin/env bash
# Measures what a newcomer meets: `make demo`, then `make test`, on a fresh Debian 12 (a debian:bookworm
# container made with mmdebstrap, nothing installed, no ccache) from a clean clone of this checkout's HEAD,
# with the dataset slices mounted read-only as ../shared/data. Prints each step's progress lines and the
# wall time of both commands; the log goes to build/fresh-machine/log.txt.
# Usage: scripts/fresh-machine.sh [CPUS]   (root; a private dockerd under build/fresh-machine/docker,
# stopped at the end; the base image is kept there, so a second run skips its ~50 s)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
cpus=${1:-2}
work=$root/build/fresh-machine
mkdir -p "$work"
scripts/deps.sh docker
DOCKER_HOST=$(scripts/docker/dockerd-start.sh "$work/docker")
export DOCKER_HOST
trap 'scripts/docker/dockerd-stop.sh "$work/docker"' EXIT
if ! docker image inspect debian:bookworm > /dev/null 2>&1; then
  echo "fresh-machine: making debian:bookworm with mmdebstrap"
  mmdebstrap --quiet --variant=apt bookworm "$work/bookworm.tar"
  docker import "$work/bookworm.tar" debian:bookworm > /dev/null
  rm -f "$work/bookworm.tar"
fi
rm -rf "$work/src" && git clone --quiet --no-hardlinks "$root" "$work/src/slamfuse"
data=${SLAM_DATA:-$root/../shared/data}
# git, to see the clone as a checkout; everything else comes from the project's own `make` rules.
docker run --rm --network host --cpus "$cpus" \
  -v "$work/src:/work" -v "$(cd "$data" && pwd):/work/shared/data:ro" -w /work/slamfuse debian:bookworm \
  bash -c 'set -e; apt-get update -qq && apt-get install -y -qq --no-install-recommends make git ca-certificates > /dev/null
    s=$(date +%s); make demo; d=$(date +%s); make test; t=$(date +%s)
    echo "fresh-machine: make demo $((d - s)) s, then make test $((t - d)) s"' 2>&1 | tee "$work/log.txt" |
  grep --line-buffered -E '^==> |^fresh-machine:|tests passed|tests failed'
