#!/usr/bin/env bash
# Stream benchmark: header scan (mmap vs pipe) and read-and-forward (vs cat), on ~1 GiB of mixed
# image and point-cloud records. Usage: scripts/bench-stream.sh BUILD_DIR  -> bench/results/stream.json
set -euo pipefail
build=${1:-build}
exec python3 "$(dirname "$0")/bench_stream.py" "$build"
