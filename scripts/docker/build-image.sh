#!/usr/bin/env bash
# Builds an image without any registry: a root filesystem holding only slam-adapter, the modules beside it
# (ADAPTER_DIR/../lib/slamfuse/*.so, which it loads on first use: /usr/local/lib/slamfuse) and the shared
# libraries they all link (as ldd lists them, with the dynamic loader), imported with `docker import`. Its default command
# `slam-adapter --idle` keeps a container alive for `docker exec -i NAME slam-adapter`.
# The same recipe serves any adapter binary: pass it as ADAPTER (see README, "slam-run"); EXTRA programs go
# beside it in /usr/local/bin under their own names (the tests add fault-adapter).
# Usage: scripts/docker/build-image.sh ADAPTER TAG [EXTRA...]   (DOCKER_HOST selects the daemon)
# LEAVE_OUT=NAME leaves out the libraries whose file name begins with NAME: an image whose program cannot
# load, for the tests of what slam-run says then.
set -euo pipefail
adapter="$1" tag="$2"
shift 2
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/usr/local/bin" "$root/usr/local/lib/slamfuse" "$root/tmp"
cp "$adapter" "$root/usr/local/bin/slam-adapter"
for extra in "$@"; do cp "$extra" "$root/usr/local/bin/"; done
modules=$(find "$(dirname "$adapter")/../lib/slamfuse" -name 'slamfuse-*.so' 2> /dev/null || true)
for module in $modules; do cp "$module" "$root/usr/local/lib/slamfuse/"; done
# Every library ldd resolves (a path after "=>", or the loader given by its absolute path).
# shellcheck disable=SC2086
for program in "$adapter" "$@" $modules; do ldd "$program"; done | sort -u | awk '/=> \// {print $3} /^\t\// {print $1}' | while read -r lib; do
  [ -n "${LEAVE_OUT:-}" ] && [[ $(basename "$lib") == "$LEAVE_OUT"* ]] && continue
  mkdir -p "$root$(dirname "$lib")"
  cp -L "$lib" "$root$lib"
done
tar -C "$root" -cf "$root.tar" .
docker import --change 'ENV PATH=/usr/local/bin' --change 'CMD ["/usr/local/bin/slam-adapter", "--idle"]' \
  "$root.tar" "$tag" > /dev/null
rm -f "$root.tar"
echo "$tag"
