#!/usr/bin/env bash
# Output files with real processes (docs/cli.md): slam-fuzz -o FILE reading a FIFO that the test holds
# open, so that the tool is stopped mid-stream. While it runs only a hidden temporary exists; SIGTERM
# removes it and the tool ends by the signal; SIGKILL leaves the temporary and no FILE; an input that ends
# without its end record gives exit 3 and FILE without its end record, as a pipe would have passed it on
# (a truncated stream); a finished run gives FILE with its end record. A full standard output (/dev/full) is exit 1, not 0.
set -eu
bin=${1:?bin dir}
dir=$(mktemp -d /tmp/slamfuse-outputs.XXXXXX)
trap 'exec 7>&- 2>/dev/null; rm -rf "$dir"' EXIT
echo '{"schema": "slamfuse.fuzz/1", "seed": 1, "rules": []}' >"$dir/none.json"
"$bin/stream-fixture" make --frames 20 >"$dir/in.slf"
"$bin/stream-fixture" make --frames 20 --no-end >"$dir/cut.slf"
fail() { echo "outputs: $*" >&2; ls -la "$dir" >&2; exit 1; }
records() { "$bin/slam-convert" info --json -i "$1" | python3 -c 'import json, sys; print(sum(c["records"] for c in json.load(sys.stdin)["counts"]))'; }

held() { # starts slam-fuzz -o $dir/out.slf on a FIFO held open on fd 7; waits for its temporary
    rm -f "$dir/fifo" && mkfifo "$dir/fifo"
    "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/fifo" -o "$dir/out.slf" 2>"$dir/err" &
    pid=$!
    exec 7>"$dir/fifo"
    head -c 64 "$dir/in.slf" >&7 # the file header: the tool is now inside the stream
    for _ in $(seq 100); do compgen -G "$dir/.out.slf.tmp-$pid-*" >/dev/null && return 0; sleep 0.05; done
    fail "no hidden temporary .out.slf.tmp-$pid-* while slam-fuzz runs"
}

held
[ ! -e "$dir/out.slf" ] || fail "out.slf exists while slam-fuzz still runs"
kill -TERM "$pid"
code=0 && wait "$pid" || code=$?
exec 7>&-
[ "$code" = 143 ] || fail "SIGTERM: exit $code, expected 143 (ended by the signal)"
[ -z "$(ls -A "$dir" | grep -E '^(\.out\.slf|out\.slf)')" ] || fail "SIGTERM left a file"

held
kill -KILL "$pid"
{ wait "$pid"; } 2>/dev/null || true
exec 7>&-
[ ! -e "$dir/out.slf" ] || fail "SIGKILL left out.slf"
compgen -G "$dir/.out.slf.tmp-$pid-*" >/dev/null || fail "SIGKILL: the hidden temporary is gone (expected it to stay)"
rm -f "$dir"/.out.slf.tmp-*

code=0 && "$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/cut.slf" -o "$dir/out.slf" 2>"$dir/err" || code=$?
[ "$code" = 3 ] || fail "a truncated input: exit $code, expected 3"
"$bin/slam-convert" info -i "$dir/out.slf" >/dev/null 2>"$dir/info.err" && fail "the failed stage's output reads as complete"
grep -q "truncated" "$dir/info.err" || fail "the failed stage's output is not a truncated stream: $(cat "$dir/info.err")"
rm -f "$dir/out.slf"

"$bin/slam-fuzz" -c "$dir/none.json" -i "$dir/in.slf" -o "$dir/out.slf"
[ "$(records "$dir/out.slf")" = $(($(records "$dir/in.slf") + 1)) ] || fail "out.slf: not the input's records and one provenance"
[ -z "$(ls -A "$dir" | grep -F .tmp-)" ] || fail "a temporary left after success"

code=0 && "$bin/slam-eval" --json -i "$dir/in.slf" >/dev/full 2>"$dir/err" || code=$?
[ "$code" = 1 ] && grep -q "slam-eval: error: cannot write the standard output: No space left on device" "$dir/err" ||
    fail "slam-eval > /dev/full: exit $code, $(cat "$dir/err")"
echo "outputs: temporary while running, removed by SIGTERM, left by SIGKILL, truncated after an error, whole after success"
