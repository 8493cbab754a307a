#!/usr/bin/env bash
# scripts/deps.sh: an unknown purpose is a usage error (2); present packages need nothing; a missing one
# as a non-root user gives the exact sudo line (1); docker.io is left out where another engine is there.
set -uo pipefail
deps="$1/scripts/deps.sh"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fails=0
expect() { # expect NAME CODE TEXT -- COMMAND...
  local name=$1 code=$2 text=$3 got=0 out
  shift 4
  out=$("$@" 2>&1) || got=$?
  if [ "$got" = "$code" ] && grep -qF -- "$text" <<< "$out"; then echo "ok    $name"; else
    echo "FAIL  $name: exit $got (want $code), output: $out"; fails=$((fails + 1)); fi
}
mkdir -p "$dir/lists" "$dir/bin"
printf '# a comment\nbash  # the shell\n\ncoreutils\n' > "$dir/lists/present.txt"
printf 'bash\nslamfuse-no-such-package\n' > "$dir/lists/absent.txt"
printf 'docker.io\n' > "$dir/lists/docker.txt"
export SLAMFUSE_PACKAGES="$dir/lists"
expect "unknown purpose" 2 "no package list $dir/lists/nope.txt (have: absent docker present)" -- "$deps" nope
expect "all present" 0 "deps (present): all 2 packages present" -- "$deps" present
as_user=()
[ "$(id -u)" = 0 ] && as_user=(setpriv --reuid=65534 --regid=65534 --clear-groups --)
chmod -R a+rX "$dir"
expect "missing, not root" 1 \
  "  sudo apt-get update && sudo apt-get install -y --no-install-recommends slamfuse-no-such-package" \
  -- "${as_user[@]}" env SLAMFUSE_PACKAGES="$dir/lists" "$deps" absent present
# A dockerd that no Debian package owns (as docker-ce's static binaries): docker.io is not asked for.
printf '#!/bin/sh\nexit 0\n' > "$dir/bin/dockerd"
chmod +x "$dir/bin/dockerd"
expect "other docker engine" 0 "deps: docker: using dockerd at $dir/bin/dockerd" -- env PATH="$dir/bin:$PATH" "$deps" docker
exit $((fails > 0))
