#!/usr/bin/env bash
# A sweep survives kill -9: the test sweep (tests/sweep/offset.json) is started again and again, and each
# time, after random delays (seeded: SWEEP_KILL_SEED, default 21), one process of one cell (its
# run-cell.sh, slam-run, slam-fuzz or slam-eval) or the whole sweep (make and every process of its group)
# is killed with SIGKILL, the whole sweep at the second kill at the latest in the first 3 rounds; then the same
# command runs until it succeeds. At the end every cell has one `done`,
# no cell ran again after the attempt its `done` records, no temporaries are left, and results.csv equals
# an uninterrupted sweep's in every column but the measured times and the host: the pipeline is
# deterministic (seeded windows, the gt oracle, exact metrics) and a cell is recorded only from one whole
# attempt, so the same bytes must come out.
set -eu
# Under AddressSanitizer (make sanitize) each tool's LeakSanitizer stops all its threads at exit from a
# tracer task of its own, with the tool's command line: a kill that hits that task leaves the tool stopped
# for good (state t), holding its cell's lock, so that the cell can never run again. Leaks are the other
# tests' business; here the leak check is off.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
work=$(mktemp -d /tmp/sweep-kill.XXXXXX)
pid=
trap '[ -n "$pid" ] && kill -KILL -- -"$pid" 2>/dev/null; [ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT
sweep() { # sweep OUT: the one command under test (the cells and results.csv; the report adds nothing here)
    make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$1" BIN="$bin" -j2 -k results
}
start=$(date +%s%N)
sweep "$work/reference" >"$work/reference.log" 2>&1 || { cat "$work/reference.log" >&2; exit 1; }
span_ms=$((($(date +%s%N) - start) / 1000000)) # the kills fall within the time a whole sweep takes here

RANDOM=${SWEEP_KILL_SEED:-21}
out=$work/killed
whole=0 single=0 rounds=0
for round in $(seq 40); do
    rounds=$round
    setsid bash -c "$(declare -f sweep); root='$root' here='$here' bin='$bin'; sweep '$out'" \
        >>"$work/killed.log" 2>&1 &
    pid=$!
    actions=0
    while :; do # a random delay, then one process of a cell (2 times in 3) or the whole sweep is killed
        actions=$((actions + 1))
        delay_ms=$((RANDOM % (span_ms / 8) + span_ms / 30))
        sleep "$((delay_ms / 1000)).$(printf '%03d' $((delay_ms % 1000)))"
        kill -0 "$pid" 2>/dev/null || break
        if [ $((RANDOM % 3)) = 0 ] || { [ "$round" -le 3 ] && [ "$actions" -ge 2 ]; }; then # 3 rounds at least
            kill -KILL -- -"$pid" 2>/dev/null || true
            whole=$((whole + 1))
            break
        fi
        victims=($(pgrep -g "$pid" -f 'run-cell.sh|slam-run|slam-fuzz|slam-eval' || true))
        if [ ${#victims[@]} -gt 0 ]; then
            kill -KILL "${victims[RANDOM % ${#victims[@]}]}" 2>/dev/null && single=$((single + 1))
        fi
    done
    code=0 && wait "$pid" 2>/dev/null || code=$?
    pid=
    [ "$code" = 0 ] && break # it ended on its own and succeeded; else (killed, or a cell not recorded) again
done
# The same command once more: it must succeed and run nothing.
before=$(wc -l <"$out/ran.log")
sweep "$out" >"$work/last.log" 2>&1 || { echo "the sweep did not finish after $rounds rounds:" >&2; cat "$work/last.log" >&2; exit 1; }
[ "$(wc -l <"$out/ran.log")" = "$before" ] || { echo "a finished sweep ran cells again" >&2; exit 1; }

cells=$(ls "$out/cells" | wc -l)
[ "$(find "$out/cells" -name done | wc -l)" = "$cells" ] || { echo "not every cell is done" >&2; exit 1; }
for dir in "$out"/cells/*/; do
    id=$(basename "$dir")
    attempt=$(sed -n 's/^attempt=//p' "$dir/done")
    last=$(awk -v id="$id" '$1 == id { a = $2 } END { print a }' "$out/ran.log")
    [ -n "$attempt" ] && [ "$attempt" = "$last" ] ||
        { echo "cell $id: done records attempt '$attempt', the last one started was '$last'" >&2; exit 1; }
done
leftovers=$(find "$out" -name '.*.tmp-*' -o -name 'done.tmp')
[ -z "$leftovers" ] || { echo "temporaries left: $leftovers" >&2; exit 1; }
attempts=$(wc -l <"$out/ran.log")
[ "$attempts" -gt "$cells" ] || { echo "no attempt was interrupted ($attempts attempts, $cells cells)" >&2; exit 1; }
same() { # results.csv without wall_s, compute_*, host (the measured times and where)
    python3 - "$1" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/results.csv")))
for r in sorted(rows, key=lambda r: r["cell"]):
    print({k: v for k, v in r.items() if not (k.startswith("compute_") or k in ("wall_s", "host"))})
EOF
}
diff <(same "$work/reference") <(same "$out") >&2 || { echo "results differ from the uninterrupted sweep" >&2; exit 1; }
python3 "$here/check_offset.py" "$out" "$here/offset.json"
echo "kill: a whole sweep takes $span_ms ms here; $rounds rounds ($whole kills of the whole sweep, $single of one cell's process), $attempts attempts for $cells cells; results as uninterrupted"
