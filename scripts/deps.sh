#!/usr/bin/env bash
# Installs the Debian 12 packages of the named purposes (scripts/packages/PURPOSE.txt, '#' comments),
# only those missing; apt-get update runs once, and only when something is missing.
# Usage: scripts/deps.sh PURPOSE...      (build demo tests browser slurm docker fuzz)
# Exit 0 when everything is present or installed; 1 when packages are missing and this is not root
# (the exact `sudo apt-get install ...` line is printed); 2 for an unknown purpose.
# SLAMFUSE_PACKAGES names another folder of lists (the tests use it).
set -euo pipefail
cd "$(dirname "$0")/.."
lists=${SLAMFUSE_PACKAGES:-scripts/packages}

# Another Docker engine (docker-ce, moby) conflicts with Debian's docker.io: keep the one that is there.
other_docker_engine() {
  local pkg owner
  for pkg in docker-ce moby-engine; do
    dpkg-query -W -f='${Status}' "$pkg" 2> /dev/null | grep -q 'install ok installed' && { echo "$pkg"; return 0; }
  done
  if command -v dockerd > /dev/null; then
    owner=$(dpkg-query -S "$(readlink -f "$(command -v dockerd)")" 2> /dev/null | cut -d: -f1 || true)
    [ "$owner" != docker.io ] && { echo "dockerd at $(command -v dockerd)${owner:+ (package $owner)}"; return 0; }
  fi
  if [ -z "$(dpkg-query -W -f='${Status}' docker.io 2> /dev/null | grep 'install ok installed')" ] &&
    timeout 5 docker info > /dev/null 2>&1; then
    echo "the daemon docker reaches"
    return 0
  fi
  return 1
}

packages=()
for purpose in "$@"; do
  list="$lists/$purpose.txt"
  [ -f "$list" ] || { echo "deps: error: no package list $list (have: $(ls "$lists" | sed 's/\.txt$//' | xargs))" >&2; exit 2; }
  while read -r pkg; do
    if [ "$pkg" = docker.io ] && engine=$(other_docker_engine); then
      echo "deps: docker: using $engine, not Debian's docker.io"
      continue
    fi
    packages+=("$pkg")
  done < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$list")
done
mapfile -t packages < <(printf '%s\n' "${packages[@]}" | sort -u)

missing=()
for pkg in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2> /dev/null | grep -q 'install ok installed' || missing+=("$pkg")
done
if [ ${#missing[@]} = 0 ]; then
  echo "deps ($*): all ${#packages[@]} packages present"
  exit 0
fi
if [ "$(id -u)" != 0 ]; then
  echo "deps ($*): ${#missing[@]} of ${#packages[@]} packages missing; install them with:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi
echo "deps ($*): installing ${#missing[@]} of ${#packages[@]} packages: ${missing[*]}"
# Two of our installs at once (make test-docker beside make deps) take turns; another apt is waited for.
exec 9> /var/lock/slamfuse-deps.lock
flock 9
apt-get -o DPkg::Lock::Timeout=600 update -qq
DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends \
  "${missing[@]}" > /dev/null
echo "deps ($*): installed"
