"""Stream benchmark driver (see scripts/bench-stream.sh). Every figure is a ratio of two commands timed
in the same run on the same cached file; each command is timed best-of-N."""
import json, os, subprocess, sys, time

build = sys.argv[1] if len(sys.argv) > 1 else "build"
fixture = os.path.join(build, "bin", "stream-fixture")
work = os.path.join(build, "bench")
os.makedirs(work, exist_ok=True)
stream = os.path.join(work, "stream-1g.slf")
REPEATS = int(os.environ.get("BENCH_REPEATS", "5"))

# 240 frames of a KITTI-sized gray image (1242x375), its 16-bit depth, and a 120k-point scan: ~1 GiB.
if not os.path.exists(stream) or os.path.getsize(stream) < 900 << 20:
    subprocess.run(f"{fixture} make --frames 240 --width 1242 --height 375 --points 120000 > {stream}",
                   shell=True, check=True)
size = os.path.getsize(stream)
subprocess.run(f"cat {stream} > /dev/null", shell=True, check=True)  # into the page cache


def best(command):
    """Best wall time of a whole pipeline; for `scan`, the time the scanner reports for itself
    (open to end record: the pipe case includes waiting for cat, not process start-up)."""
    times = []
    for _ in range(REPEATS):
        t = time.perf_counter()
        out = subprocess.run(["bash", "-o", "pipefail", "-c", command], check=True, stdout=subprocess.PIPE,
                             text=True).stdout
        elapsed = time.perf_counter() - t
        if " scan" in command:
            elapsed = float(out.split(" in ")[1].split()[0])
        times.append(elapsed)
    return min(times)


sink = "cat > /dev/null"
cases = {
    "scan_mmap": f"{fixture} scan < {stream}",
    "scan_pipe": f"cat {stream} | {fixture} scan",
    "cat_file": f"cat {stream} | {sink}",
    "forward_file": f"{fixture} forward < {stream} | {sink}",
    "cat_pipe": f"cat {stream} | cat | {sink}",
    "forward_pipe": f"cat {stream} | {fixture} forward | {sink}",
}
seconds = {name: best(cmd) for name, cmd in cases.items()}
mib_s = {name: size / (1 << 20) / s for name, s in seconds.items()}
ratios = {
    "scan_mmap_vs_pipe_speedup": seconds["scan_pipe"] / seconds["scan_mmap"],
    "forward_file_vs_cat": seconds["cat_file"] / seconds["forward_file"],
    "forward_pipe_vs_cat": seconds["cat_pipe"] / seconds["forward_pipe"],
}
targets = {"scan_mmap_vs_pipe_speedup": 10.0, "forward_file_vs_cat": 0.8, "forward_pipe_vs_cat": 0.8}
result = {
    "benchmark": "stream",
    "stream_bytes": size,
    "repeats": REPEATS,
    "commands": cases,
    "seconds": seconds,
    "mib_per_s": mib_s,
    "ratios": ratios,
    "targets": targets,
    "met": {k: ratios[k] >= v for k, v in targets.items()},
}
os.makedirs("bench/results", exist_ok=True)
with open("bench/results/stream.json", "w") as f:
    json.dump(result, f, indent=2)
    f.write("\n")

print(f"stream benchmark: {size / (1 << 30):.2f} GiB, best of {REPEATS}")
print(f"{'case':<14} {'seconds':>9} {'MiB/s':>10}")
for name in cases:
    print(f"{name:<14} {seconds[name]:>9.4f} {mib_s[name]:>10.0f}")
print(f"{'ratio':<28} {'value':>8} {'target':>8}")
for k, v in ratios.items():
    print(f"{k:<28} {v:>8.2f} {targets[k]:>8.2f}  {'ok' if v >= targets[k] else 'MISSED'}")
