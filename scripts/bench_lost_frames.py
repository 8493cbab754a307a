"""Per-frame cost of tracked and lost frames, read from slam-run output streams (see scripts/bench-visual.sh,
its dark-window part). A frame is tracked when it has an estimated pose, lost when it has a timing record
but no pose. For each run: frames posed, the lost and relocalised events, and the mean and p95 of the
per-frame time (wall and CPU, from slam-run's timing records) over tracked and over lost frames; over the
runs, each ratio lost / tracked as its median with min and max (the spread over repeats).
Usage: bench_lost_frames.py OUT.json NAME STREAM [STREAM...]  (merges key NAME into OUT.json)"""
import json, os, statistics, struct, sys

TIMING, ESTIMATED_POSE, EVENT = 0x8002, 0x0015, 0x8003


def records(path):
    """(type, frame id, payload) of each record of a slamfuse stream (docs/stream-format.md)."""
    with open(path, "rb") as f:
        f.read(64)  # file header
        while True:
            header = f.read(64)
            if len(header) < 64:
                return
            kind, _, size, _, frame = struct.unpack("<IIQQQ", header[:32])
            payload = f.read(size)
            f.read(-size % 64)
            yield kind, frame, payload


def p95(values):
    s = sorted(values)
    return s[min(len(s) - 1, round(0.95 * (len(s) - 1)))]


def run(path):
    timing, posed, events = {}, set(), []
    for kind, frame, payload in records(path):
        if kind == TIMING:
            wall, cpu = struct.unpack("<qq", payload[:16])
            timing[frame] = (wall / 1e6, cpu / 1e6)
        elif kind == ESTIMATED_POSE:
            posed.add(frame)
        elif kind == EVENT:
            e = json.loads(payload)
            if e["kind"] in ("tracking-lost", "relocalised"):
                events.append({"frame": frame, "kind": e["kind"], "message": e["message"]})
    r = {"frames": len(timing), "posed": len(posed), "events": events}
    for clock, i in (("wall", 0), ("cpu", 1)):
        for state, frames in (("tracked", [f for f in timing if f in posed]),
                              ("lost", [f for f in timing if f not in posed])):
            ms = [timing[f][i] for f in frames]
            r[f"{state}_{clock}_ms"] = {"n": len(ms), "mean": statistics.mean(ms) if ms else None,
                                        "p95": p95(ms) if ms else None}
        t, l = r[f"tracked_{clock}_ms"], r[f"lost_{clock}_ms"]
        if t["n"] and l["n"]:
            r[f"lost_vs_tracked_{clock}"] = {"mean": l["mean"] / t["mean"], "p95": l["p95"] / t["p95"]}
    return r


out, name, paths = sys.argv[1], sys.argv[2], sys.argv[3:]
runs = [run(p) for p in paths]
summary = {"repeats": len(runs), "posed": [r["posed"] for r in runs], "runs": runs}
for clock in ("wall", "cpu"):
    for stat in ("mean", "p95"):
        ratios = [r[f"lost_vs_tracked_{clock}"][stat] for r in runs if f"lost_vs_tracked_{clock}" in r]
        if ratios:
            summary[f"lost_vs_tracked_{clock}_{stat}"] = {"median": statistics.median(ratios), "min": min(ratios),
                                                          "max": max(ratios)}
result = json.load(open(out)) if os.path.exists(out) else {}
result[name] = summary
json.dump(result, open(out, "w"), indent=2)
print(f"{name}: frames posed {summary['posed']} of {runs[0]['frames']}")
for r in runs:
    print("  events " + ", ".join(f"{e['kind']} at {e['frame']}" for e in r["events"]))
for clock in ("cpu", "wall"):
    t = [r[f"tracked_{clock}_ms"] for r in runs]
    l = [r[f"lost_{clock}_ms"] for r in runs]
    fmt = lambda xs, k: "/".join(f"{x[k]:.1f}" if x[k] is not None else "-" for x in xs)
    print(f"  {clock}: tracked mean {fmt(t, 'mean')} p95 {fmt(t, 'p95')} ms; lost mean {fmt(l, 'mean')} "
          f"p95 {fmt(l, 'p95')} ms")
    for stat in ("mean", "p95"):
        s = summary.get(f"lost_vs_tracked_{clock}_{stat}")
        if s:
            print(f"  {clock} lost/tracked {stat}: {s['median']:.2f} (min {s['min']:.2f}, max {s['max']:.2f})")
