#!/usr/bin/env bash
# Compressed streams through the real tools (docs/stream-format.md, "Compressed files"): -o FILE.gz/.xz/.zst
# and --compress write what gzip/xz/zstd -d turn into the plain output's records, byte for byte; every reader takes them by
# name, on stdin from a file and from a pipe (slam-convert info, slam-fuzz, slam-eval < FILE.gz); a cut file exits 3 with "truncated" after the whole records
# (reference_compressed.py counts them independently); corrupt data exit 3 with "corrupt".
set -eu
bin=${1:?bin dir}
here=$(cd "$(dirname "$0")" && pwd)
dir=$(mktemp -d /tmp/slamfuse-compressed.XXXXXX)
trap 'rm -rf "$dir"' EXIT
fail() { echo "compressed-tools: $*" >&2; exit 1; }
records() { python3 -c 'import json, sys; print(sum(c["records"] for c in json.load(sys.stdin)["counts"]))'; }
# Two streams hold the same records byte for byte (walked as docs/stream-format.md lays them out), but for
# the provenance records' "args" (the output's name or --compress differs) and so their CRCs.
same_records() {
    python3 - "$1" "$2" <<'PY'
import json, struct, sys
def walk(path):
    b = open(path, "rb").read()
    out, at = [], 64
    while at + 64 <= len(b):
        kind, flags, size = struct.unpack_from("<IIQ", b, at)
        head, payload = b[at:at + 44], b[at + 64:at + 64 + size]
        if kind == 0x8005:
            p = json.loads(payload)
            p.pop("args")
            head, payload = head[:8] + head[16:], json.dumps(p, sort_keys=True).encode()  # not its size
        out.append((head, payload))
        at += 64 + (size + 63) // 64 * 64
    return b[:64], out
a, b = walk(sys.argv[1]), walk(sys.argv[2])
sys.exit(0 if a == b and len(a[1]) > 100 else 1)
PY
}
echo '{"schema": "slamfuse.fuzz/1", "seed": 1, "rules": []}' >"$dir/none.json"
"$bin/stream-fixture" make --frames 30 --width 160 --height 120 --points 400 >"$dir/in.slf"
"$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/in.slf" -o "$dir/plain.slf"
plain_records=$("$bin/slam-convert" info --json -i "$dir/plain.slf" | records)

for pair in gzip:gz xz:xz zstd:zst; do
    fmt=${pair%%:*} ext=${pair##*:}
    out="$dir/out.slf.$ext"
    # By name; then --compress on stdout: both decompress to the plain output's bytes.
    "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/in.slf" -o "$out"
    "$fmt" -dc "$out" >"$dir/decompressed.slf"
    same_records "$dir/decompressed.slf" "$dir/plain.slf" || fail "$fmt -dc $out: not the plain output's records"
    [ "$(stat -c %s "$out")" -lt "$(stat -c %s "$dir/plain.slf")" ] || fail "$out is not smaller than the plain stream"
    [ -z "$(ls -A "$dir" | grep -F .tmp-)" ] || fail "a temporary left after -o $out"
    "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/in.slf" --compress "$fmt" >"$dir/stdout.$ext"
    "$fmt" -dc "$dir/stdout.$ext" >"$dir/decompressed.slf"
    same_records "$dir/decompressed.slf" "$dir/plain.slf" || fail "--compress $fmt on stdout: not the plain output's records"

    # Read by name, on stdin from the file (no name to go by: the magic), and from a pipe.
    [ "$("$bin/slam-convert" info --json -i "$out" | records)" = "$plain_records" ] || fail "info -i $out"
    [ "$("$bin/slam-convert" info --json <"$out" | records)" = "$plain_records" ] || fail "info < $out"
    [ "$(cat "$out" | "$bin/slam-convert" info --json | records)" = "$plain_records" ] || fail "cat $out | info"
    # A stage reading compressed and writing plain passes every record on unchanged.
    "$bin/slam-fuzz" -c "$dir/none.json" <"$out" >"$dir/again.slf"
    [ "$("$bin/slam-convert" info --json -i "$dir/again.slf" | records)" = $((plain_records + 1)) ] ||
        fail "slam-fuzz < $out: not the records and one more provenance"

    # Cut at several points: exit 3, "truncated", and the whole records before the cut.
    size=$(stat -c %s "$out")
    for cut in 12 $((size / 5)) $((size / 2)) $((size * 4 / 5)) $((size - 1)); do
        head -c "$cut" "$out" >"$dir/cut.slf.$ext"
        read -r expected _ < <(python3 "$here/reference_compressed.py" "$fmt" "$dir/cut.slf.$ext")
        code=0 && "$bin/slam-convert" info --json -i "$dir/cut.slf.$ext" >"$dir/info.json" 2>"$dir/err" || code=$?
        [ "$code" = 3 ] || fail "$fmt cut at $cut of $size: exit $code, expected 3 ($(cat "$dir/err"))"
        grep -q "slam-convert: error: .*truncated.*$fmt data" "$dir/err" ||
            fail "$fmt cut at $cut: $(cat "$dir/err")"
        if [ -s "$dir/info.json" ]; then got=$(records <"$dir/info.json"); else got=0; fi
        [ "$got" = "$expected" ] || fail "$fmt cut at $cut: $got records, the reference counts $expected"
        # A stage passes the whole records on and exits 3, as for a plain truncated stream.
        code=0 && "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/cut.slf.$ext" -o "$dir/part.slf" 2>"$dir/err" || code=$?
        [ "$code" = 3 ] || fail "slam-fuzz on $fmt cut at $cut: exit $code"
    done

    # A corrupt byte in the middle: exit 3 and "corrupt" (the codec's check, or the records' CRCs).
    python3 -c 'import sys; b = bytearray(open(sys.argv[1], "rb").read()); b[len(b) // 2] ^= 0x5A; open(sys.argv[2], "wb").write(b)' \
        "$out" "$dir/bad.slf.$ext"
    code=0 && "$bin/slam-convert" info --verify -i "$dir/bad.slf.$ext" >/dev/null 2>"$dir/err" || code=$?
    [ "$code" = 3 ] && grep -q "corrupt" "$dir/err" || fail "$fmt corrupt: exit $code, $(cat "$dir/err")"
done

# slam-run writes compressed; slam-eval < FILE.gz (no name: the magic) reports what it reports on the plain
# stream.
"$bin/slam-run" gt -i "$dir/in.slf" -o "$dir/run.slf.gz"
"$bin/slam-eval" <"$dir/run.slf.gz" >"$dir/eval.gz.txt" 2>/dev/null
gzip -dc "$dir/run.slf.gz" | "$bin/slam-eval" >"$dir/eval.txt" 2>/dev/null
[ -s "$dir/eval.txt" ] && cmp -s "$dir/eval.gz.txt" "$dir/eval.txt" || fail "slam-eval < run.slf.gz differs from the plain stream's"
# A name and --compress that disagree: exit 2, nothing written.
code=0 && "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/in.slf" -o "$dir/x.slf.gz" --compress zstd 2>"$dir/err" || code=$?
[ "$code" = 2 ] && [ ! -e "$dir/x.slf.gz" ] || fail "-o x.slf.gz --compress zstd: exit $code, $(cat "$dir/err")"
# A failed stage's compressed output: whole compressed data, a truncated stream inside.
"$bin/stream-fixture" make --frames 5 --no-end >"$dir/noend.slf"
code=0 && "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/noend.slf" -o "$dir/failed.slf.zst" 2>/dev/null || code=$?
[ "$code" = 3 ] || fail "slam-fuzz on a truncated input: exit $code"
zstd -tq "$dir/failed.slf.zst" || fail "the failed stage's zstd output is not whole zstd data"
code=0 && "$bin/slam-convert" info -i "$dir/failed.slf.zst" >/dev/null 2>"$dir/err" || code=$?
[ "$code" = 3 ] && grep -q "truncated stream" "$dir/err" || fail "failed.slf.zst: exit $code, $(cat "$dir/err")"
echo "compressed-tools: gzip, xz, zstd written by name and --compress, read by name, file and pipe; cuts and corruption exit 3"
