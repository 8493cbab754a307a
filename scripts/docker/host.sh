#!/usr/bin/env bash
# Prints the DOCKER_HOST that the image rules use: $DOCKER_HOST when set, else the system daemon when it
# answers, else a private daemon whose state persists under DIR (default build/docker), started here if it
# is not running (scripts/docker/dockerd-start.sh; `make docker-stop` stops it by its pid).
# Usage: scripts/docker/host.sh [DIR]
set -euo pipefail
if [ -n "${DOCKER_HOST:-}" ]; then
  echo "$DOCKER_HOST"
  exit 0
fi
answers() { DOCKER_HOST="$1" timeout 10 docker version --format '{{.Server.Version}}' > /dev/null 2>&1; }
system=unix:///var/run/docker.sock
if [ -S /var/run/docker.sock ] && answers "$system"; then
  echo "$system"
  exit 0
fi
dir=$(mkdir -p "${1:-build/docker}" && cd "${1:-build/docker}" && pwd)
private="unix://$dir/docker.sock"
if answers "$private"; then
  echo "$private"
  exit 0
fi
"$(dirname "$0")/dockerd-start.sh" "$dir"
