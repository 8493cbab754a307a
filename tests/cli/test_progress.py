#!/usr/bin/env python3
"""The progress line (docs/cli.md, "Progress") of real processes whose stderr is a pseudo-terminal (python's
pty module): the counts of a 200-frame stream-fixture stream (its total from the file's record headers) in
slam-fuzz, slam-run and slam-eval, slam-convert synthetic --frames 30 (the total from the generator); the
final line ends with a newline; nothing with stderr to a file or a pipe, nothing under --quiet; in a pipeline
only the last stage draws; an error after the line starts at column 0.
Usage: test_progress.py BIN_DIR"""
import os
import pty
import re
import subprocess
import sys
import tempfile
import time
import tty

bin_dir = sys.argv[1]
work = tempfile.mkdtemp(prefix="slamfuse-progress.")
failures = []


def tool(name):
    return os.path.join(bin_dir, name)


def on_terminal(command):
    """Runs `command` (a shell line, stdin /dev/null, stdout to a file) with stderr on a pseudo-terminal
    in raw mode (bytes pass as written: no \n to \r\n); returns (exit code, what reached the terminal,
    seconds it took)."""
    master, slave = pty.openpty()
    tty.setraw(slave)
    start = time.monotonic()
    with open(os.path.join(work, "stdout"), "wb") as out:
        p = subprocess.Popen(["bash", "-c", command], stdin=subprocess.DEVNULL, stdout=out, stderr=slave)
    os.close(slave)
    seen = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: every writer closed the terminal
            break
        if not chunk:
            break
        seen += chunk
    os.close(master)
    code = p.wait()
    return code, seen.decode(errors="replace"), time.monotonic() - start


def check(what, condition, seen=""):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)
        print("     terminal got: %r" % seen)


def no_line(text, tool_name):
    """Nothing of a progress line: no \r, no erase, no count (warnings and results may be there)."""
    return "\r" not in text and "\x1b[K" not in text and not re.search(re.escape(tool_name) + r": \d+(/\d+)? frames", text)


def drawings(seen, tool_name):
    """The texts the line showed, in order: each starts after a \\r and ends at the erase (ESC [ K)."""
    return re.findall(r"\r(" + re.escape(tool_name) + r": [^\r\n\x1b]*)\x1b\[K", seen)


fixture = os.path.join(work, "in.slf")
subprocess.run([tool("stream-fixture"), "make", "--frames", "200"], stdout=open(fixture, "wb"), check=True)
config = os.path.join(work, "none.json")
open(config, "w").write('{"schema": "slamfuse.fuzz/1", "seed": 1, "rules": []}')
est = os.path.join(work, "est.slf")

cases = [
    ("slam-fuzz", f"{tool('slam-fuzz')} -c {config} -i {fixture} -o {work}/fuzzed.slf", 200),
    ("slam-run", f"{tool('slam-run')} gt -i {fixture} -o {est}", 200),
    ("slam-eval", f"{tool('slam-eval')} -i {est}", 200),
    ("slam-convert", f"{tool('slam-convert')} synthetic --sensors lidar --frames 30 -o {work}/syn.slf", 30),
]
for name, command, total in cases:
    code, seen, seconds = on_terminal(command)
    lines = drawings(seen, name)
    check(f"{name}: exit 0", code == 0, seen)
    check(f"{name}: the first drawing counts of {total}", bool(lines) and re.fullmatch(
        rf"{name}: \d+/{total} frames \(\d+%\)(, [\d.]+ frames/s, .* left)?", lines[0]) is not None, seen)
    check(f"{name}: the last drawing says {total}/{total} frames, and ends the line", bool(lines) and re.fullmatch(
        rf"{name}: {total}/{total} frames in \d+ s(, [\d.]+ frames/s)?", lines[-1]) is not None
        and lines[-1] + "\x1b[K\n" in seen, seen)
    check(f"{name}: counts only go up", [int(l.split()[1].split("/")[0]) for l in lines] ==
          sorted(int(l.split()[1].split("/")[0]) for l in lines), seen)
    check(f"{name}: at most 10 drawings a second, and the final one", len(lines) <= 2 + 10 * seconds, seen)

    code, seen, _ = on_terminal(command.replace(f"{name} ", f"{name} --quiet ", 1) if name != "slam-convert"
                             else command + " --quiet")
    check(f"{name} --quiet: exit 0 and nothing of the line on the terminal", code == 0 and no_line(seen, name), seen)

    log = os.path.join(work, "stderr.txt")
    code = subprocess.run(["bash", "-c", command + f" 2>{log}"], stdin=subprocess.DEVNULL,
                          stdout=subprocess.DEVNULL).returncode
    text = open(log).read()
    check(f"{name} with stderr to a file: nothing of the line", code == 0 and no_line(text, name), text)
    code = subprocess.run(["bash", "-c", command + " 2>&1 | cat"], stdin=subprocess.DEVNULL,
                          capture_output=True, text=True)
    check(f"{name} with stderr to a pipe: nothing of the line", no_line(code.stdout, name), code.stdout)

# A pipeline on one terminal: slam-fuzz hands its stream on through a pipe, so only slam-run draws, and
# without a total (its input is a pipe).
code, seen, _ = on_terminal(f"{tool('slam-fuzz')} -c {config} -i {fixture} | {tool('slam-run')} null -o {work}/p.slf")
check("pipeline: exit 0", code == 0, seen)
check("pipeline: slam-fuzz (stream into a pipe) draws nothing", "slam-fuzz:" not in seen, seen)
runs = drawings(seen, "slam-run")
check("pipeline: slam-run draws 200 frames with no total", bool(runs) and re.fullmatch(
    r"slam-run: 200 frames in \d+ s(, [\d.]+ frames/s)?", runs[-1]) is not None, seen)

# An error after the line was drawn: the line is cleared first, the error starts at column 0.
cut = os.path.join(work, "cut.slf")
subprocess.run([tool("stream-fixture"), "make", "--frames", "200", "--no-end"], stdout=open(cut, "wb"), check=True)
code, seen, _ = on_terminal(f"{tool('stream-fixture')} make --frames 200 --no-end | {tool('slam-run')} null -o {work}/c.slf")
check("error: slam-run exits 3 on the cut stream", code == 3, seen)
check("error: the message starts on a cleared line", re.search(r"\r\x1b\[Kslam-run: error: truncated stream", seen)
      is not None and "frames" in seen, seen)

# A regular-file input is counted from its record headers: the total is known before the first record.
code, seen, _ = on_terminal(f"{tool('slam-run')} null -i {cut} -o {work}/c2.slf")
check("a truncated file: no total (its headers are not a complete stream), error on a cleared line",
      code == 3 and "/200" not in seen and re.search(r"\r\x1b\[Kslam-run: error:", seen) is not None, seen)

if failures:
    sys.exit("progress: %d check(s) failed: %s" % (len(failures), "; ".join(failures)))
print("progress: every check passed")
