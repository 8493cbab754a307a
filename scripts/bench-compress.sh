#!/usr/bin/env bash
# Compressed streams (make bench-compress): TUM fr3/teddy converted once into a plain stream, then per
# format (gzip, xz, zstd) the stream's size, and its write and read time as ratios against the plain
# stream's in the same run, in alternating pairs (plain, then compressed; REPEATS pairs; median and range
# of the ratios). Write: slam-fuzz with no rules forwarding the plain stream into -o FILE (plain: sendfile
# from the mapping; compressed: the compressor). Read: slam-convert info --verify (every payload's CRC, so
# every byte is read: the plain file through its mapping, a compressed one through its decompressor).
# Writes bench/results/compress.json and prints a table. Usage: scripts/bench-compress.sh BUILD_DIR
. "$(dirname "$0")/bench-common.sh"
teddy=$(need_data tum/rgbd_dataset_freiburg3_teddy)
cmake --build "$build" --target slam-convert slam-fuzz >/dev/null

python3 - "$bin" "$teddy" "$tmp" "$root/bench/results/compress.json" "$cores" <<'PY'
import bench_stats, json, os, statistics, subprocess, sys, time
bin, teddy, tmp, out, cores = sys.argv[1:6]
REPEATS = 5
FORMATS = [("gzip", ".gz"), ("xz", ".xz"), ("zstd", ".zst")]

def timed(cmd):
    return bench_stats.timed(cmd, cores)

none = os.path.join(tmp, "none.json")
with open(none, "w") as f:
    f.write('{"schema": "slamfuse.fuzz/1", "seed": 1, "rules": []}')
plain = os.path.join(tmp, "teddy.slf")
subprocess.run([f"{bin}/slam-convert", "tum", teddy, "-o", plain], check=True, stderr=subprocess.DEVNULL)
png_bytes = sum(os.path.getsize(os.path.join(r, n)) for r, _, names in os.walk(teddy) for n in names
                if n.endswith(".png"))
plain_bytes = os.path.getsize(plain)

def write(target):
    return timed(f"{bin}/slam-fuzz -c {none} -i {plain} -o {target}")

def read(path):
    return timed(f"{bin}/slam-convert info --verify -i {path}")

cases = []
for name, suffix in FORMATS:
    target = os.path.join(tmp, "teddy.slf" + suffix)
    plain_copy = os.path.join(tmp, "copy.slf")
    write_ratios, read_ratios, plain_write, comp_write, plain_read, comp_read = [], [], [], [], [], []
    for _ in range(REPEATS):
        p, c = write(plain_copy), write(target)
        plain_write.append(p); comp_write.append(c); write_ratios.append(c / p)
        p, c = read(plain), read(target)
        plain_read.append(p); comp_read.append(c); read_ratios.append(c / p)
    size = os.path.getsize(target)
    cases.append({
        "format": name, "bytes": size, "size_ratio": size / plain_bytes,
        "write_ratio_median": statistics.median(write_ratios), "write_ratio_min": min(write_ratios),
        "write_ratio_max": max(write_ratios), "read_ratio_median": statistics.median(read_ratios),
        "read_ratio_min": min(read_ratios), "read_ratio_max": max(read_ratios),
        "write_s_median": statistics.median(comp_write), "plain_write_s_median": statistics.median(plain_write),
        "read_s_median": statistics.median(comp_read), "plain_read_s_median": statistics.median(plain_read),
        "write_mb_per_s": plain_bytes / 1e6 / statistics.median(comp_write),
        "read_mb_per_s": plain_bytes / 1e6 / statistics.median(comp_read),
    })
    os.remove(target)

result = {"benchmark": "compress", "dataset": "tum fr3/teddy slice (docs: README 'Data')",
          "repeats": REPEATS, "load_average": os.getloadavg()[0], "png_bytes": png_bytes,
          "plain_bytes": plain_bytes, "cases": cases}
with open(out, "w") as f:
    json.dump(result, f, indent=2)
# The table of docs/benchmarks.md, "Compressed streams".
print(f"teddy: PNG files {png_bytes / 1e6:.1f} MB, plain stream {plain_bytes / 1e6:.1f} MB "
      f"(load average {result['load_average']:.1f}, {REPEATS} pairs each)\n")
print("| stream | MB | size / plain | write time / plain (range) | read time / plain (range) | write MB/s | read MB/s |")
print("|---|---|---|---|---|---|---|")
print(f"| plain | {plain_bytes / 1e6:.1f} | 1 | 1 | 1 | {plain_bytes / 1e6 / cases[0]['plain_write_s_median']:.1f} "
      f"| {plain_bytes / 1e6 / cases[0]['plain_read_s_median']:.1f} |")
for c in cases:
    print(f"| {c['format']} | {c['bytes'] / 1e6:.1f} | {c['size_ratio']:.3f} "
          f"| {c['write_ratio_median']:.2f} ({c['write_ratio_min']:.2f}..{c['write_ratio_max']:.2f}) "
          f"| {c['read_ratio_median']:.2f} ({c['read_ratio_min']:.2f}..{c['read_ratio_max']:.2f}) "
          f"| {c['write_mb_per_s']:.1f} | {c['read_mb_per_s']:.1f} |")
PY
