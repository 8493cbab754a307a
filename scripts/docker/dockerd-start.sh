#!/usr/bin/env bash
# Starts a private Docker daemon with all its state under DIR (no iptables, no bridge: containers run with
# --network none) and waits until it answers. Prints the DOCKER_HOST to use. Stop it with dockerd-stop.sh DIR.
# Usage: scripts/docker/dockerd-start.sh DIR
set -euo pipefail
dir=$(mkdir -p "$1" && cd "$1" && pwd)
command -v dockerd > /dev/null || { echo "dockerd-start: dockerd not found (install docker.io)" >&2; exit 1; }
dockerd --storage-driver=overlay2 --iptables=false --ip6tables=false --bridge=none \
  --data-root "$dir/root" --exec-root "$dir/exec" -H "unix://$dir/docker.sock" --pidfile "$dir/dockerd.pid" \
  > "$dir/dockerd.log" 2>&1 &
echo $! > "$dir/dockerd.launcher.pid"
for _ in $(seq 1 100); do
  if DOCKER_HOST="unix://$dir/docker.sock" docker version --format '{{.Server.Version}}' > /dev/null 2>&1; then
    echo "unix://$dir/docker.sock"
    exit 0
  fi
  sleep 0.2
done
echo "dockerd-start: the daemon did not answer within 20 s; its log:" >&2
tail -20 "$dir/dockerd.log" >&2
exit 1
