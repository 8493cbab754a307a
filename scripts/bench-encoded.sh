#!/usr/bin/env bash
# Encoded images (make bench-encoded): the TUM fr3/teddy slice converted raw (decoded pixels) and with
# --keep-encoded (its PNG files as they are), in alternating pairs (raw, then encoded; REPEATS pairs;
# median and range of the ratios encoded / raw, both in this run). Sizes: the slice's PNG files, the raw
# stream, the encoded stream, each also zstd-compressed (-o FILE.slf.zst). Times: convert (slam-convert tum
# -o FILE: decoding every PNG, or reading its header and bytes), and a full read that needs every pixel:
# slam-fuzz perturbing every RGB and depth frame (brightness +1, depth_quantise 1 mm), output to /dev/null:
# raw pixels are used in place, encoded ones are decoded once (stream::pixels), the rest of the work equal.
# Writes bench/results/encoded.json and prints the table of docs/benchmarks.md. Usage: scripts/bench-encoded.sh BUILD_DIR
. "$(dirname "$0")/bench-common.sh"
teddy=$(need_data tum/rgbd_dataset_freiburg3_teddy)
cmake --build "$build" --target slam-convert slam-fuzz >/dev/null

python3 - "$bin" "$teddy" "$tmp" "$root/bench/results/encoded.json" "$cores" <<'PY'
import bench_stats, json, os, statistics, subprocess, sys, time
bin, teddy, tmp, out, cores = sys.argv[1:6]
REPEATS = 5

def timed(cmd):
    return bench_stats.timed(cmd, cores)

every = os.path.join(tmp, "every.json")
with open(every, "w") as f:
    json.dump({"schema": "slamfuse.fuzz/1", "seed": 1, "rules": [
        {"name": "rgb", "kinds": ["camera"], "perturb": [{"kind": "brightness", "delta": 1}]},
        {"name": "depth", "kinds": ["depth"], "perturb": [{"kind": "depth_quantise", "step_m": 0.001}]}]}, f)
raw, enc = os.path.join(tmp, "raw.slf"), os.path.join(tmp, "enc.slf")
convert = {"raw": f"{bin}/slam-convert tum {teddy} -q -o {raw}",
           "encoded": f"{bin}/slam-convert tum {teddy} --keep-encoded -q -o {enc}"}
read = {"raw": f"{bin}/slam-fuzz -c {every} -q -i {raw} > /dev/null",
        "encoded": f"{bin}/slam-fuzz -c {every} -q -i {enc} > /dev/null"}

def pairs(commands):
    seconds = {"raw": [], "encoded": []}
    for _ in range(REPEATS):
        for case in ("raw", "encoded"):
            seconds[case].append(timed(commands[case]))
    ratios = [e / r for r, e in zip(seconds["raw"], seconds["encoded"])]
    return {"raw_s_median": statistics.median(seconds["raw"]),
            "encoded_s_median": statistics.median(seconds["encoded"]),
            "ratio_median": statistics.median(ratios), "ratio_min": min(ratios), "ratio_max": max(ratios)}

conversion = pairs(convert)  # leaves raw.slf and enc.slf behind for the reads
reading = pairs(read)
frames = 157
sizes = {"png_files": sum(os.path.getsize(os.path.join(r, n)) for r, _, names in os.walk(teddy)
                          for n in names if n.endswith(".png")),
         "raw": os.path.getsize(raw), "encoded": os.path.getsize(enc)}
none = os.path.join(tmp, "none.json")
with open(none, "w") as f:
    f.write('{"schema": "slamfuse.fuzz/1", "seed": 1, "rules": []}')
for name, path in (("raw_zstd", raw), ("encoded_zstd", enc)):
    target = path + ".zst"
    subprocess.run([f"{bin}/slam-fuzz", "-c", none, "-q", "-i", path, "-o", target], check=True)
    sizes[name] = os.path.getsize(target)
    os.remove(target)

result = {"benchmark": "encoded", "dataset": "tum fr3/teddy slice (docs: README 'Data')", "frames": frames,
          "repeats": REPEATS, "load_average": os.getloadavg()[0], "bytes": sizes,
          "convert": conversion, "read_all_pixels": reading}
with open(out, "w") as f:
    json.dump(result, f, indent=2)
mb = lambda b: f"{b / 1e6:.1f}"
print(f"teddy, {frames} RGB-D pairs (load average {result['load_average']:.1f}, {REPEATS} pairs each)\n")
print("| stream | MB | size / PNG files | size / raw |")
print("|---|---|---|---|")
for key, label in (("png_files", "the slice's PNG files"), ("raw", "raw"), ("raw_zstd", "raw, zstd"),
                   ("encoded", "--keep-encoded"), ("encoded_zstd", "--keep-encoded, zstd")):
    print(f"| {label} | {mb(sizes[key])} | {sizes[key] / sizes['png_files']:.3f} | {sizes[key] / sizes['raw']:.3f} |")
print("\n| job | raw s (median) | encoded s (median) | encoded / raw (range) |")
print("|---|---|---|---|")
for label, r in (("convert", conversion), ("read every pixel (slam-fuzz, every frame)", reading)):
    print(f"| {label} | {r['raw_s_median']:.2f} | {r['encoded_s_median']:.2f} "
          f"| {r['ratio_median']:.2f} ({r['ratio_min']:.2f}..{r['ratio_max']:.2f}) |")
PY
