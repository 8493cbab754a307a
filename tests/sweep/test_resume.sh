#!/usr/bin/env bash
# Interrupting a sweep and running it again finishes only the missing cells: make -j1 is stopped while
# its fourth cell runs (a slam-run wrapper holds that cell until the kill, so where the sweep stops does
# not depend on the machine's speed); the second run must run exactly the cells without `done`, and
# leave the finished ones alone.
set -eu
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
out=$(mktemp -d /tmp/sweep-resume.XXXXXX)
pid=
trap '[ -n "$pid" ] && kill -- -"$pid" 2>/dev/null; rm -rf "$out"' EXIT
printf '%s\n' '#!/usr/bin/env bash' \
    '# The fourth cell to start waits here until the test stops the sweep.' \
    "[ \"\$(wc -l <'$out/ran.log')\" -ge 4 ] && while :; do sleep 1; done" \
    "exec '$bin/slam-run' \"\$@\"" >"$out/held-slam-run"
chmod +x "$out/held-slam-run"
setsid make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" \
    SLAM_RUN="$out/held-slam-run" -j1 cells >"$out/first.log" 2>&1 &
pid=$!
for i in $(seq 1200); do
    [ "$(find "$out/cells" -name done 2>/dev/null | wc -l)" -ge 3 ] &&
        [ "$(cat "$out/ran.log" 2>/dev/null | wc -l)" -ge 4 ] && break
    sleep 0.1
done
kill -TERM -- -"$pid"
wait "$pid" 2>/dev/null || true
pid=
total=$(ls "$out/cells" | wc -l)
find "$out/cells" -name done -printf '%h %T@\n' | sort >"$out/first"
finished=$(wc -l <"$out/first")
[ "$finished" -eq 3 ] && [ "$finished" -lt "$total" ] ||
    { echo "stopped with $finished of $total cells" >&2; cat "$out/first.log" >&2; exit 1; }
ran_before=$(wc -l <"$out/ran.log")
make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" -j2 >"$out/second.log" 2>&1 ||
    { echo "the second run failed:" >&2; cat "$out/second.log" >&2; exit 1; }
tail -n +$((ran_before + 1)) "$out/ran.log" | cut -d' ' -f1 | sort >"$out/second"
ls "$out/cells" | sort >"$out/all"
cut -d' ' -f1 "$out/first" | xargs -n1 basename | sort >"$out/first-ids"
comm -23 "$out/all" "$out/first-ids" >"$out/missing"
cmp "$out/second" "$out/missing" || { echo "the second run ran other cells than the missing ones" >&2; exit 1; }
find "$out/cells" -name done -printf '%h %T@\n' | sort | grep -F -x -f "$out/first" | cmp - "$out/first" ||
    { echo "a finished cell was touched again" >&2; exit 1; }
python3 "$here/check_offset.py" "$out" "$here/offset.json"
# Each cell's line ends with the sweep's progress (scripts/sweep/progress.sh): cells done of all, the ones
# done before the run counted as done; under -j2 two cells may finish together, so the counts are checked
# as a range: each above those done before, the largest all of them, each with a rate of this run's cells.
grep '^cell ' "$out/second.log" >"$out/cell-lines"
[ "$(wc -l <"$out/cell-lines")" -eq "$((total - finished))" ] &&
    ! grep -v -E "\[[0-9]+/$total cells, [0-9.]+ cells/min(, [0-9:]+( s)? left)?\]\$" "$out/cell-lines" >/dev/null &&
    [ "$(sed -E 's/.*\[([0-9]+)\/.*/\1/' "$out/cell-lines" | sort -n | head -1)" -gt "$finished" ] &&
    [ "$(sed -E 's/.*\[([0-9]+)\/.*/\1/' "$out/cell-lines" | sort -n | tail -1)" -eq "$total" ] ||
    { echo "the cell lines do not end with the sweep's progress:" >&2; cat "$out/cell-lines" >&2; exit 1; }
echo "resume: $finished cells before the interruption, $(wc -l <"$out/second") after"
