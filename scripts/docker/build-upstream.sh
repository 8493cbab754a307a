#!/usr/bin/env bash
# Builds the image of one third-party system, images/NAME/ (Dockerfile, adapter/, patches/, sources), as
# slamfuse/NAME:COMMIT7 and slamfuse/NAME:latest (COMMIT7: the first pinned commit in images/NAME/sources).
# The build context (build/images/NAME/) gets:
# - upstream/: each archive that images/NAME/sources pins, from $SLAMFUSE_UPSTREAM (default
#   ../shared/upstream) with its sha256 checked; where the archive is not there, a clone of the repository
#   at the pinned commit (git checks the commit's hash), archived under the same name;
# - slamfuse/: the sources of slamfuse's adapter package (cmake -DSLAMFUSE_ADAPTER_ONLY=ON);
# - common/PART/: each folder of images/common/ (code shared by recipes, e.g. the ROS stand-in) that
#   images/NAME/common.list names, one a line;
# - the folder's own files, and what its context.sh adds (run with the context folder, when there is one).
# The base debian:bookworm comes from scripts/docker/base-image.sh; `docker build --network host` lets
# apt-get inside the build reach Debian's archive without a bridge. Layers are cached by the daemon.
# Usage: scripts/docker/build-upstream.sh NAME   (the daemon: scripts/docker/host.sh)
set -euo pipefail
cd "$(dirname "$0")/../.."
name=${1:?usage: build-upstream.sh NAME}
recipe=images/$name
[ -f "$recipe/Dockerfile" ] && [ -f "$recipe/sources" ] || {
  echo "build-upstream: no image recipe $recipe (Dockerfile and sources); there are: $(cd images && ls -d -- */ | tr -d / | grep -vx common | tr '\n' ' ')" >&2
  exit 2
}
DOCKER_HOST=$(scripts/docker/host.sh)
export DOCKER_HOST
upstream=${SLAMFUSE_UPSTREAM:-../shared/upstream}
context=build/images/$name
rm -rf "$context"
mkdir -p "$context/upstream" "$context/slamfuse/lib"
cp -r "$recipe"/. "$context"/
tag=""
while read -r archive sha256 repository commit; do
  case "$archive" in "" | "#"*) continue ;; esac
  [ -n "$tag" ] || tag=${commit:0:7}
  if [ -f "$upstream/$archive" ]; then
    actual=$(sha256sum "$upstream/$archive" | cut -d' ' -f1)
    if [ "$actual" != "$sha256" ]; then
      echo "build-upstream: $upstream/$archive has sha256 $actual, not the pinned $sha256" >&2
      exit 1
    fi
    cp "$upstream/$archive" "$context/upstream/"
  else
    echo "build-upstream: $archive not in $upstream; cloning $repository at $commit" >&2
    clone=$(mktemp -d)
    git clone --quiet "$repository" "$clone/repo"
    git -C "$clone/repo" checkout --quiet "$commit"
    [ "$(git -C "$clone/repo" rev-parse HEAD)" = "$commit" ] || { echo "build-upstream: $repository has no commit $commit" >&2; exit 1; }
    git -C "$clone/repo" archive --format=tar.gz --prefix="${archive%.tar.gz}/" -o "$PWD/$context/upstream/$archive" HEAD
    rm -rf "$clone"
  fi
done < "$recipe/sources"
if [ -f "$recipe/common.list" ]; then
  while read -r part; do
    case "$part" in "" | "#"*) continue ;; esac
    [ -d "images/common/$part" ] || { echo "build-upstream: $recipe/common.list names images/common/$part, which is not there" >&2; exit 2; }
    mkdir -p "$context/common"
    cp -r "images/common/$part" "$context/common/"
  done < "$recipe/common.list"
fi
# A recipe's own additions to the context (data, a user's file): images/NAME/context.sh CONTEXT.
[ ! -x "$recipe/context.sh" ] || "$recipe/context.sh" "$context"
cp -r CMakeLists.txt cmake "$context/slamfuse/"
cp -r lib/errors lib/stream lib/modules lib/algorithm lib/run lib/version.hpp.in "$context/slamfuse/lib/"
base_log=$(mktemp)
scripts/docker/base-image.sh 2> "$base_log" || { cat "$base_log" >&2; exit 1; }
rm -f "$base_log"
echo "build-upstream: building slamfuse/$name:$tag (log: $context.log)" >&2
start=$(date +%s)
if ! docker build --network host -t "slamfuse/$name:$tag" -t "slamfuse/$name:latest" \
  --label "slamfuse.recipe=$recipe" "$context" > "$context.log" 2>&1; then
  echo "build-upstream: docker build of $name failed; the end of its log ($context.log):" >&2
  tail -30 "$context.log" >&2
  exit 1
fi
echo "build-upstream: slamfuse/$name:$tag and :latest ($(($(date +%s) - start)) s)" >&2
