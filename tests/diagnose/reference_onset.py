#!/usr/bin/env python3
"""Independent reference for slam-diagnose's onset changes (docs/diagnose.md, "Cause of a failure"): reads
an enriched stream (its own small reader of docs/stream-format.md) and prints, as JSON, the tracking-lost
and relocalised events, the frames with an estimated pose, the first frame of each perturbation kind, and
per input metric at the onset frame ONSET: the mean of the M frames before, the mean of the first K
frames from it, spread = max(population std before, FLOOR x population std over the run), onset z and the
first frame of [ONSET - M, ONSET + K - 1] from which every frame to ONSET + K - 1 lies more than THRESHOLD
spreads from the mean before, on the side of the change. With --window A B, also each metric's baseline:
the mean and population std over the frames outside [A, B]. Python standard library only.
usage: reference_onset.py STREAM ONSET [M K THRESHOLD FLOOR] [--window A B]"""
import json
import statistics
import struct
import sys


def read(path):
    data = open(path, "rb").read()
    pos, metrics, perturbed, events, posed = 64, {}, {}, [], set()
    while pos + 64 <= len(data):
        rtype, _flags, size, _seq, frame, _stamp, _sensor = struct.unpack_from("<IIQQQqH", data, pos)
        payload = data[pos + 64 : pos + 64 + size]
        if rtype == 0x0015:
            posed.add(frame)
        elif rtype == 0x8004:
            metrics[frame] = dict(json.loads(payload)["values"])
        elif rtype == 0x8001:
            p = json.loads(payload)
            perturbed.setdefault(p["kind"], set()).add(frame)
        elif rtype == 0x8003:
            e = json.loads(payload)
            if e["kind"] in ("tracking-lost", "relocalised"):
                events.append([frame, e["kind"]])
        pos += 64 + (size + 63) // 64 * 64
    return metrics, perturbed, events, posed


def main(argv):
    window = None
    if "--window" in argv:
        at = argv.index("--window")
        window = (int(argv[at + 1]), int(argv[at + 2]))
        argv = argv[:at] + argv[at + 3 :]
    path, onset = argv[1], int(argv[2])
    m, k, threshold, floor = (int(argv[3]), int(argv[4]), float(argv[5]), float(argv[6])) if len(argv) > 3 else (10, 3, 3.0, 0.1)
    metrics, perturbed, events, posed = read(path)
    names = sorted({n for v in metrics.values() for n in v if n not in ("ape", "rpe", "compute_ms")})
    out = {"events": events, "posed": sorted(posed),
           "perturbation_first": {kind: min(frames) for kind, frames in perturbed.items()}, "metrics": {}}
    for name in names:
        x = {f: v[name] for f, v in metrics.items() if name in v}
        run_floor = floor * statistics.pstdev(x.values())
        span = lambda a, b: [x[f] for f in range(a, b + 1) if f in x]
        before, after = span(onset - m, onset - 1), span(onset, onset + k - 1)
        spread = max(statistics.pstdev(before), run_floor)
        change = statistics.fmean(after) - statistics.fmean(before)
        sign = -1 if change < 0 else 1
        moved = None  # the first frame from which every frame to ONSET + K - 1 lies beyond the threshold
        for f in range(onset - m, onset + k):
            if f not in x:
                continue
            if (x[f] - statistics.fmean(before)) * sign > threshold * spread:
                moved = f - onset if moved is None else moved
            else:
                moved = None
        moved = moved if change != 0 else None
        out["metrics"][name] = {"before_mean": statistics.fmean(before), "after_mean": statistics.fmean(after),
                                "spread": spread, "z": (statistics.fmean(after) - statistics.fmean(before)) / spread,
                                "moved": moved}
        if window:
            outside = [v for f, v in x.items() if f < window[0] or f > window[1]]
            out["metrics"][name]["baseline_mean"] = statistics.fmean(outside)
            out["metrics"][name]["baseline_std"] = statistics.pstdev(outside)
    print(json.dumps(out, indent=1))


if __name__ == "__main__":
    main(sys.argv)
