#!/usr/bin/env bash
# Runs the libFuzzer reader target for a bounded time: scripts/run-fuzz.sh BUILD_DIR SECONDS
# The corpus starts from sample streams, so the fuzzer begins inside the format, not at its magic.
set -euo pipefail
build=${1:-build-fuzz}
seconds=${2:-60}
corpus=$build/corpus
mkdir -p "$corpus"
fixture=build/bin/stream-fixture
if [ -x "$fixture" ] && [ -z "$(ls -A "$corpus")" ]; then
  "$fixture" make --frames 2 --width 4 --height 2 --points 3 > "$corpus/small.slf"
  "$fixture" make --frames 1 --width 3 --height 3 --points 1 --no-end > "$corpus/truncated.slf"
fi
echo "fuzzing the stream reader for ${seconds}s (corpus: $corpus)"
log=$build/fuzz.log
status=0
"$build/bin/fuzz_reader" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$build/" "$corpus" > "$log" 2>&1 || status=$?
grep -E "^(Done|stat::number_of_executed_units|stat::peak_rss_mb|SUMMARY)" "$log" || true
if [ "$status" -ne 0 ]; then
  tail -n 40 "$log"
  echo "fuzz_reader: FAILED (exit $status); the input that failed is in $build/crash-* (or leak-*, oom-*)"
  exit 1
fi
echo "fuzz_reader: no crash in ${seconds}s"
