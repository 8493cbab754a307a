#!/usr/bin/env bash
# Stops the private Docker daemon that dockerd-start.sh started under DIR, by its pid, and waits for it.
# Usage: scripts/docker/dockerd-stop.sh DIR
set -uo pipefail
dir="$1"
pid=$(cat "$dir/dockerd.pid" 2> /dev/null || cat "$dir/dockerd.launcher.pid" 2> /dev/null || true)
[ -n "$pid" ] || exit 0
kill "$pid" 2> /dev/null || exit 0
for _ in $(seq 1 100); do
  kill -0 "$pid" 2> /dev/null || exit 0
  sleep 0.2
done
kill -9 "$pid" 2> /dev/null || true
