#!/usr/bin/env bash
# Makes sure the daemon has `debian:bookworm`, the base of every image under images/: kept if present,
# else pulled (where a registry answers), else made without a registry: `mmdebstrap --variant=apt
# bookworm` into a tarball (Debian's archive is reachable where a registry is not) and `docker import`ed
# under that name (about 50 s on a 2-core machine).
# Usage: scripts/docker/base-image.sh   (DOCKER_HOST selects the daemon)
set -euo pipefail
base=debian:bookworm
if docker image inspect "$base" > /dev/null 2>&1; then exit 0; fi
if timeout 60 docker pull -q "$base" > /dev/null 2>&1; then
  echo "base-image: pulled $base" >&2
  exit 0
fi
command -v mmdebstrap > /dev/null || { echo "base-image: mmdebstrap not found (make deps-docker installs it)" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "base-image: no registry; making $base with mmdebstrap (about a minute)" >&2
mmdebstrap --quiet --variant=apt bookworm "$work/bookworm.tar"
docker import "$work/bookworm.tar" "$base" > /dev/null
echo "base-image: imported $base" >&2
