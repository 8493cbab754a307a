#!/bin/sh
# A sweep's progress after each cell, appended to its "cell ID ..." line (docs/sweeps.md):
# "[DONE/TOTAL cells, RATE cells/min, TIME left]". The rate is of the cells this make has finished since it
# began (STARTED, seconds since the epoch), under whatever -j it runs with; cells done before it began
# (DONE_BEFORE) count as done but not in the rate.
# Usage: progress.sh OUT TOTAL STARTED DONE_BEFORE
out=$1 total=$2 started=$3 before=$4
done=$(find "$out/cells" -mindepth 2 -maxdepth 2 -name done 2>/dev/null | wc -l)
awk -v d="$done" -v n="$total" -v b="$before" -v t0="$started" -v t1="$(date +%s.%N)" '
function span(s) {
    s = int(s + 0.5)
    if (s < 60) return s " s"
    if (s < 3600) return sprintf("%d:%02d", int(s / 60), s % 60)
    return sprintf("%d:%02d:%02d", int(s / 3600), int(s / 60) % 60, s % 60)
}
BEGIN {
    line = d "/" n " cells"
    ran = d - b; elapsed = t1 - t0
    if (ran > 0 && elapsed > 0) {
        rate = ran / elapsed
        line = line sprintf(", %.1f cells/min", 60 * rate)
        if (n > d) line = line ", " span((n - d) / rate) " left"
    }
    print "[" line "]"
}'
