#!/usr/bin/env bash
# run-cell.sh's own external steps killed by a signal (a kill -9 can hit a `$(...)` subshell, flock, rm
# as well as the tools): each of flock, rm, grep, sync and mv is replaced in turn by a program that kills
# itself with SIGKILL. The cell must then end with exit 75 and "not recorded: its step 'X' was killed",
# and its `done`, if any, must still be the one of the attempt OUT/ran.log lists last; the same task run
# again unhindered records the cell.
set -eu
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
out=$(mktemp -d /tmp/sweep-own-steps.XXXXXX)
trap '[ -n "${KEEP:-}" ] || rm -rf "$out"' EXIT
sweep() { make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out/sweep" BIN="$bin" "$@"; }
sweep task TASK=1 >"$out/first.log" 2>&1 || { cat "$out/first.log" >&2; exit 1; }
cell=$(sed -n 's/^SWEEP_CELL_1 *:*= *//p' "$out/sweep/plan.mk")
dir=$out/sweep/cells/$cell
consistent() { # the attempt in `done` (when there is one) is the last that ran.log lists for the cell
    [ -e "$dir/done" ] || return 0
    local attempt last
    attempt=$(sed -n 's/^attempt=//p' "$dir/done")
    last=$(awk -v id="$cell" '$1 == id { a = $2 } END { print a }' "$out/sweep/ran.log")
    [ -n "$attempt" ] && [ "$attempt" = "$last" ] ||
        { echo "$1: done records attempt '$attempt', the last one started was '$last'" >&2; exit 1; }
}
consistent first
mkdir -p "$out/shim"
for step in flock rm grep sync mv; do
    rm -f "$out/shim"/*
    printf '#!/bin/sh\nkill -KILL $$\n' >"$out/shim/$step"
    chmod +x "$out/shim/$step"
    touch "$dir/fuzz.json" # the cell is out of date: Make runs it again
    if PATH=$out/shim:$PATH sweep task TASK=1 >"$out/$step.log" 2>&1; then
        echo "$step killed: the cell was recorded anyway" >&2
        exit 1
    fi
    grep -q "cell $cell was not recorded: its step '$step' was killed" "$out/$step.log" ||
        { echo "$step killed: no clear message:" >&2; cat "$out/$step.log" >&2; exit 1; }
    consistent "$step killed"
    [ -z "$(find "$dir" -name 'done.tmp' -o -name '.*.tmp-*')" ] || { echo "$step killed: temporaries left" >&2; exit 1; }
    sweep task TASK=1 >"$out/$step-again.log" 2>&1 || { cat "$out/$step-again.log" >&2; exit 1; }
    [ -e "$dir/done" ] || { echo "after $step: the task run again recorded nothing" >&2; exit 1; }
    consistent "after $step"
done
echo "own steps: flock, rm, grep, sync, mv killed in turn: never recorded, done always the last attempt's"
