#!/usr/bin/env bash
# Encoded images through the real tools on the TUM fr3/teddy slice (docs/stream-format.md, "Encoded
# images"): slam-convert --keep-encoded writes PNG payloads; slam-convert info reads them without decoding;
# slam-fuzz writes the frames it perturbs raw and passes the others on encoded; the pipeline
# convert --keep-encoded | fuzz | run orb | eval gives the raw pipeline's result, read from a file (mmap)
# and from a pipe; a corrupt PNG payload exits 3 naming its record's byte offset, after the good records.
set -euo pipefail
bin=${1:?bin dir}
teddy=${SLAM_DATA:-$(dirname "$0")/../../../shared/data}/tum/rgbd_dataset_freiburg3_teddy
[ -d "$teddy" ] || { echo "encoded-tools: $teddy is absent (TUM RGB-D fr3/teddy slice: README, 'Data')"; exit 77; }
dir=$(mktemp -d /tmp/slamfuse-encoded.XXXXXX)
trap 'rm -rf "$dir"' EXIT
fail() { echo "encoded-tools: $*" >&2; exit 1; }

# Image records of a stream by their sub-header's encoding field (docs/stream-format.md), walked here.
encodings() {
    python3 - "$1" <<'PY'
import collections, struct, sys
b = open(sys.argv[1], "rb").read()
count, at = collections.Counter(), 64
while at + 64 <= len(b):
    kind, _, size = struct.unpack_from("<IIQ", b, at)
    if kind in (0x10, 0x11):
        count[("image" if kind == 0x10 else "depth") + ":" + str(struct.unpack_from("<I", b, at + 64 + 24)[0])] += 1
    at += 64 + (size + 63) // 64 * 64
print(" ".join(f"{k}={v}" for k, v in sorted(count.items())))
PY
}

"$bin/slam-convert" tum "$teddy" --keep-encoded -q -o "$dir/enc.slf" 2>/dev/null
"$bin/slam-convert" tum "$teddy" -q -o "$dir/raw.slf" 2>/dev/null
[ "$(encodings "$dir/enc.slf")" = "depth:1=157 image:1=157" ] || fail "encoded: $(encodings "$dir/enc.slf")"
[ "$(encodings "$dir/raw.slf")" = "depth:0=157 image:0=157" ] || fail "raw: $(encodings "$dir/raw.slf")"
"$bin/slam-convert" info -i "$dir/enc.slf" >"$dir/info.txt"
grep -q "slamfuse 1.1" "$dir/info.txt" || fail "info: $(head -3 "$dir/info.txt")"

# Blur and noise on frames 10-19 of the camera: those go out raw, the rest stays encoded.
cat >"$dir/fuzz.json" <<'JSON'
{"schema": "slamfuse.fuzz/1", "seed": 7, "rules": [
  {"name": "blur", "kinds": ["camera"], "frames": {"ranges": [[10, 19]]},
   "perturb": [{"kind": "blur", "k": 5}, {"kind": "noise", "stddev": 8}]},
  {"name": "holes", "kinds": ["depth"], "frames": {"ranges": [[12, 14]]}, "perturb": [{"kind": "depth_holes", "fraction": 0.3}]}]}
JSON
"$bin/slam-fuzz" -c "$dir/fuzz.json" -i "$dir/enc.slf" -o "$dir/enc-fuzzed.slf"
"$bin/slam-fuzz" -c "$dir/fuzz.json" -i "$dir/raw.slf" -o "$dir/raw-fuzzed.slf"
[ "$(encodings "$dir/enc-fuzzed.slf")" = "depth:0=3 depth:1=154 image:0=10 image:1=147" ] ||
    fail "fuzzed: $(encodings "$dir/enc-fuzzed.slf")"

# The whole pipeline, encoded and raw, through files (mmap) and pipes: the same estimates and metrics.
# Everything but the run's own cost (timing, memory), which differs from run to run.
result() { python3 -c 'import json, sys; j = json.load(sys.stdin); [j.pop(k, None) for k in ("timing", "memory")]; print(json.dumps(j, sort_keys=True))'; }
"$bin/slam-convert" tum "$teddy" --keep-encoded -q | "$bin/slam-fuzz" -c "$dir/fuzz.json" |
    "$bin/slam-run" orb --max-frames 40 -q | "$bin/slam-eval" --json -q >"$dir/enc-pipe.json"
"$bin/slam-run" orb --max-frames 40 -q -i "$dir/raw-fuzzed.slf" -o "$dir/raw-run.slf"
"$bin/slam-eval" --json -q <"$dir/raw-run.slf" >"$dir/raw-file.json"
"$bin/slam-run" orb --max-frames 40 -q <"$dir/enc-fuzzed.slf" >"$dir/enc-run.slf"
cat "$dir/enc-run.slf" | "$bin/slam-eval" --json -q >"$dir/enc-file.json"
[ "$(result <"$dir/enc-pipe.json")" = "$(result <"$dir/raw-file.json")" ] ||
    fail "encoded pipeline: $(result <"$dir/enc-pipe.json") / raw: $(result <"$dir/raw-file.json")"
[ "$(result <"$dir/enc-file.json")" = "$(result <"$dir/raw-file.json")" ] || fail "encoded from a file"

# A corrupt PNG payload (bytes flipped inside the 6th RGB image's compressed data): tools that need its
# pixels exit 3 naming the record's offset, after the records before it; info, which does not, reads on.
offset=$(python3 - "$dir/enc.slf" "$dir/bad.slf" <<'PY'
import struct, sys
b = bytearray(open(sys.argv[1], "rb").read())
at, seen = 64, 0
while True:
    kind, _, size = struct.unpack_from("<IIQ", b, at)
    if kind == 0x10:
        seen += 1
        if seen == 6:
            png = at + 64 + 64
            for i in range(png + size // 3, png + size // 3 + 4000):
                b[i] ^= 0x5A
            print(at)
            break
    at += 64 + (size + 63) // 64 * 64
open(sys.argv[2], "wb").write(b)
PY
)
"$bin/slam-convert" info -i "$dir/bad.slf" >/dev/null || fail "info on a corrupt PNG payload"
code=0 && "$bin/slam-eval" --json <"$dir/bad.slf" >/dev/null 2>"$dir/err" || code=$?
[ "$code" = 3 ] || fail "slam-eval on a corrupt PNG: exit $code ($(cat "$dir/err"))"
grep -qE "slam-eval: error: PNG image payload cannot be decoded to rgb8: corrupt PNG: chunk IDAT at byte [0-9]+: CRC mismatch \(at byte $offset\)" "$dir/err" ||
    fail "slam-eval: $(cat "$dir/err")"
[ "$(wc -l <"$dir/err")" = 1 ] || fail "slam-eval: one error line, not libpng's too: $(cat "$dir/err")"
code=0 && cat "$dir/bad.slf" | "$bin/slam-run" orb -q >"$dir/part.slf" 2>"$dir/err" || code=$?
[ "$code" = 3 ] || fail "slam-run on a corrupt PNG: exit $code ($(cat "$dir/err"))"
grep -q "at byte $offset" "$dir/err" || fail "slam-run: $(cat "$dir/err")"
code=0 && "$bin/slam-fuzz" -c "$dir/fuzz.json" -i "$dir/bad.slf" -o "$dir/part.slf" 2>"$dir/err" || code=$?
[ "$code" = 0 ] || fail "slam-fuzz passes an unperturbed corrupt frame on untouched: exit $code"
echo "encoded-tools: ok"
