#!/usr/bin/env bash
# A small sweep end to end with make -j2: the expected cells and rows, values checked against the hand
# formula of check_offset.py, failed cells recorded without failing Make, the report written.
set -eu
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
out=$(mktemp -d /tmp/sweep-e2e.XXXXXX)
trap 'rm -rf "$out"' EXIT
make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" -j2 >"$out.log" 2>&1 ||
    { cat "$out.log"; rm -f "$out.log"; echo "make failed although failing cells must not fail it" >&2; exit 1; }
rm -f "$out.log"
python3 "$here/check_offset.py" "$out" "$here/offset.json"
for f in report.html plots/fixture.png plots/fixture.svg summary.csv breakpoints.csv; do
    [ -s "$out/$f" ] || { echo "missing $f" >&2; exit 1; }
done
grep -q "plots/fixture.svg" "$out/report.html"
grep -q "<td>total</td>" "$out/report.html"
# Nothing left to do: a second make runs no cell.
before=$(wc -l <"$out/ran.log")
make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" -j2 >/dev/null
[ "$(wc -l <"$out/ran.log")" = "$before" ] || { echo "a finished sweep ran cells again" >&2; exit 1; }
# The dataset was stored once, unperturbed: no stream other than it in the output folder.
[ "$(find "$out" -name '*.slf' | wc -l)" = 1 ] || { find "$out" -name '*.slf' >&2; exit 1; }
echo "end to end: ok"
