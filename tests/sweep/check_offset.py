#!/usr/bin/env python3
"""check_offset.py OUT SWEEP.json: checks a finished run of an offset sweep (tests/sweep/offset.json)
against values derived by hand from the fixture (tests/support/sample_streams.cpp: frame f at
(f, 0.5 f, 0) m, every 0.1 s) and the perturbation: inside its window an estimate shifted by v seconds
is compared, with interpolated association, with the ground truth v / 0.1 frames away, so its APE is
|v| / 0.1 * sqrt(1.25) m; outside the window it is 0. |v| >= 0.1 moves a stamp past a neighbour's,
which slam-eval refuses. Exits 1 with a message on the first mismatch."""
import csv
import json
import math
import os
import sys


def fail(msg):
    print("check_offset: " + msg, file=sys.stderr)
    sys.exit(1)


def main(out, sweep_path):
    with open(sweep_path) as f:
        spec = json.load(f)
    values, repeats, limit = spec["values"], spec["repeats"], spec["failure"]["ape"]
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(values) * repeats:
        fail("%d rows, expected %d" % (len(rows), len(values) * repeats))
    cells = os.listdir(os.path.join(out, "cells"))
    if len(cells) != len(rows):
        fail("%d cell folders, expected %d" % (len(cells), len(rows)))
    by_value = {}
    for r in rows:
        v = float(r["value"])
        by_value.setdefault(v, []).append(r)
        expected_max = abs(v) / 0.1 * math.sqrt(1.25)
        if abs(v) >= 0.1:
            if r["status"] != "failed" or "not after the previous one" not in r["why"]:
                fail("%s: expected slam-eval to refuse the reordered stamps, got %s %r" % (r["cell"], r["status"], r["why"]))
            continue
        if abs(float(r["ate_max"]) - expected_max) > 1e-6:
            fail("%s: ate_max %s, expected %.9f" % (r["cell"], r["ate_max"], expected_max))
        # One 1-second window at 10 Hz: 10 frames off by expected_max, 190 exact.
        if abs(float(r["ate_rmse"]) - expected_max * math.sqrt(10 / 200)) > 1e-6:
            fail("%s: ate_rmse %s, expected %.9f" % (r["cell"], r["ate_rmse"], expected_max * math.sqrt(10 / 200)))
        should_fail = expected_max > limit
        if (r["status"] == "failed") != should_fail:
            fail("%s: status %s, expected %s" % (r["cell"], r["status"], "failed" if should_fail else "ok"))
        if not r["compute_total_s"] or float(r["wall_s"]) <= 0:
            fail("%s: no compute or wall time" % r["cell"])
    # Repeats differ in their seeds only: the same config apart from "seed", and different windows.
    for v, rs in by_value.items():
        if sorted(int(r["repeat"]) for r in rs) != list(range(1, repeats + 1)):
            fail("value %g: repeats %s" % (v, [r["repeat"] for r in rs]))
        seeds, first = [], None
        for r in rs:
            with open(os.path.join(out, "cells", r["cell"], "fuzz.json")) as f:
                c = json.load(f)
            seeds.append(c.pop("seed"))
            first = c if first is None else first
            if c != first:
                fail("value %g: repeat %s differs from repeat 1 in more than its seed" % (v, r["repeat"]))
        if len(set(seeds)) != repeats:
            fail("value %g: seeds %s are not all different" % (v, seeds))
        frames = [r["failure_frame"] for r in rs if r["failure_frame"]]
        if len(frames) == repeats and len(set(frames)) == 1:
            fail("value %g: every repeat failed at frame %s: the windows did not move with the seed" % (v, frames[0]))
    # Per value: none / total; breakpoints on both sides of the identity value 0.
    expected_class = {v: ("total" if abs(v) >= 0.1 or abs(v) / 0.1 * math.sqrt(1.25) > limit else "none") for v in values}
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        for s in csv.DictReader(f):
            if s["failure"] != expected_class[float(s["value"])]:
                fail("value %s: %s, expected %s" % (s["value"], s["failure"], expected_class[float(s["value"])]))
    below = max(v for v in values if v < 0 and expected_class[v] != "none")
    above = min(v for v in values if v > 0 and expected_class[v] != "none")
    with open(os.path.join(out, "breakpoints.csv"), newline="") as f:
        got = {b["side"]: float(b["partial_from"]) for b in csv.DictReader(f)}
    if got != {"below": below, "above": above}:
        fail("breakpoints %s, expected below %g, above %g" % (got, below, above))
    print("check_offset: %d cells as expected; breakpoints %g and %g" % (len(rows), below, above))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
