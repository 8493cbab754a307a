#!/usr/bin/env bash
# Two sweeps on one OUT never run the same cell at once: while another process holds a cell's lock, that
# cell's task fails with a clear error and leaves no result; once the lock is free the same task runs.
set -eu
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
out=$(mktemp -d /tmp/sweep-lock.XXXXXX)
holder=
trap 'touch "$out/release"; [ -n "$holder" ] && wait "$holder"; rm -rf "$out"' EXIT
sweep() { make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" "$@"; }
sweep plan
cell=$(sed -n 's/^SWEEP_CELL_1 *:*= *//p' "$out/plan.mk")
[ -n "$cell" ] && [ -d "$out/cells/$cell" ] || { echo "no cell 1 in the plan" >&2; exit 1; }
flock "$out/cells/$cell/.lock" bash -c "until [ -e '$out/release' ]; do sleep 0.1; done" &
holder=$!
for _ in $(seq 100); do flock -n "$out/cells/$cell/.lock" true || break; sleep 0.1; done
if sweep task TASK=1 >"$out/locked.log" 2>&1; then
    echo "the task ran although another process held its lock" >&2
    exit 1
fi
grep -q "sweep: error: cell $cell is being run by another sweep" "$out/locked.log" ||
    { echo "no clear error:" >&2; cat "$out/locked.log" >&2; exit 1; }
[ ! -e "$out/cells/$cell/done" ] || { echo "the refused cell has a result" >&2; exit 1; }
touch "$out/release"
wait "$holder"
holder=
sweep task TASK=1 >"$out/free.log" 2>&1 || { echo "the task failed once free:" >&2; cat "$out/free.log" >&2; exit 1; }
grep -q '^run_rc=0$' "$out/cells/$cell/done" || { echo "cell $cell did not run cleanly" >&2; exit 1; }
echo "lock: cell $cell refused while held, run once free"
