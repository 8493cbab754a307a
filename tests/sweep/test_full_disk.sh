#!/usr/bin/env bash
# A full disk in one cell's folder: the cell's folder of the test sweep is a small tmpfs filled to the
# last byte, so its tools cannot write their output. The sweep must report that cell as not recorded
# (no space left), finish the others, show the cell as missing with the reason in results.csv, and, once
# space is freed, run it again on the next run with the values derived by hand (check_offset.py).
# Needs root for the mount (skipped, exit 77, without it).
set -eu
here=$(cd "$(dirname "$0")" && pwd) root=$(cd "$here/../.." && pwd) bin=${1:?bin dir}
out=$(mktemp -d /tmp/sweep-full.XXXXXX)
disk=
trap '[ -n "$disk" ] && umount "$disk"; rm -rf "$out"' EXIT
sweep() { make -s -C "$root" -f scripts/sweep.mk SWEEP="$here/offset.json" OUT="$out" BIN="$bin" "$@"; }
sweep plan datasets >/dev/null
cell=$(sed -n 's/^SWEEP_CELL_1 *:*= *//p' "$out/plan.mk")
dir=$out/cells/$cell
mkdir "$out/planned" && cp -a "$dir/." "$out/planned/"
# The cell's output (slam-run -o run.slf, eval.json) needs about the size of the input stream: 4 times
# that is room enough once the filler is gone.
size=$(($(stat -c %s "$out/data/fixture.slf") * 4))
mount -t tmpfs -o size=$size tmpfs "$dir" 2>/dev/null || { echo "full-disk: cannot mount a tmpfs (not root?)"; exit 77; }
disk=$dir
cp -a "$out/planned/." "$dir/"
dd if=/dev/zero of="$dir/filler" bs=4096 2>/dev/null || true
[ "$(df -P -B1 "$dir" | awk 'NR == 2 { print $4 }')" = 0 ] || { echo "the tmpfs is not full" >&2; exit 1; }

if sweep -j2 -k >"$out/first.log" 2>&1; then
    echo "the sweep succeeded although a cell's folder was full" >&2
    exit 1
fi
grep -q "sweep: error: cell $cell was not recorded: no space left in $dir" "$out/first.log" ||
    { echo "no clear error for the full cell:" >&2; cat "$out/first.log" >&2; exit 1; }
grep -m1 "sweep: error: cell $cell" "$out/first.log"
[ ! -e "$dir/done" ] || { echo "the full cell has a result" >&2; exit 1; }
[ "$(find "$out/cells" -name done | wc -l)" = $(($(ls "$out/cells" | wc -l) - 1)) ] ||
    { echo "the other cells did not all finish" >&2; exit 1; }
sweep collect >/dev/null
python3 - "$out/results.csv" "$cell" <<'EOF' || exit 1
import csv, sys
row = [r for r in csv.DictReader(open(sys.argv[1])) if r["cell"] == sys.argv[2]][0]
if row["status"] != "missing" or "not recorded: no space left" not in row["why"]:
    sys.exit("results.csv: %s %r, expected missing with the reason" % (row["status"], row["why"]))
EOF

rm "$dir/filler"
sweep -j2 >"$out/second.log" 2>&1 || { echo "the run after freeing space failed:" >&2; cat "$out/second.log" >&2; exit 1; }
grep -q "^cell $cell " "$out/second.log" || { echo "the full cell did not run again" >&2; exit 1; }
[ "$(grep -c "^cell " "$out/second.log")" = 1 ] || { echo "other cells ran again" >&2; exit 1; }
python3 "$here/check_offset.py" "$out" "$here/offset.json"
echo "full-disk: cell $cell reported and left without a result while its folder was full, run once freed"
