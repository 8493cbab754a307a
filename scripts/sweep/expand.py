#!/usr/bin/env python3
"""expand.py SWEEP.json OUT: writes OUT/plan.mk (the cells for scripts/sweep.mk), one folder per cell
with cell.json, fuzz.json and args (the algorithm's arguments, one a line), and OUT/data/NAME.cmd (how
to convert each dataset once). Files are rewritten only when their content changes, so that finished
cells of an unchanged sweep stay finished."""
import json
import os
import shlex
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweeplib  # noqa: E402


def write_if_changed(path, text):
    try:
        with open(path) as f:
            if f.read() == text:
                return
    except OSError:
        pass
    os.makedirs(os.path.dirname(path), exist_ok=True)
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main(argv):
    if len(argv) != 3:
        print("usage: expand.py SWEEP.json OUT", file=sys.stderr)
        return 2
    try:
        spec = sweeplib.load(argv[1])
    except sweeplib.SweepError as e:
        print(f"sweep: error: {e}", file=sys.stderr)
        return 2
    out = argv[2]
    cells = sweeplib.cells(spec)
    for c in cells:
        d = os.path.join(out, "cells", c["id"])
        fuzz = c.pop("fuzz")
        write_if_changed(os.path.join(d, "fuzz.json"), json.dumps(fuzz, indent=1) + "\n")
        write_if_changed(os.path.join(d, "args"), "".join(a + "\n" for a in c["algorithm_args"]))
        write_if_changed(os.path.join(d, "cell.env"), "algo=%s\nstage=%s\n" % (shlex.quote(c["algorithm_name"]), c["stage"]))
        write_if_changed(os.path.join(d, "cell.json"), json.dumps(c, indent=1) + "\n")
    for name, d in spec["datasets"].items():
        write_if_changed(os.path.join(out, "data", name + ".cmd"), d["convert"] + "\n")
    write_if_changed(os.path.join(out, "sweep.json"), json.dumps(spec, indent=1) + "\n")

    f = spec["failure"]
    lines = ["# Written by scripts/sweep/expand.py from " + argv[1] + "; do not edit.",
             "SWEEP_NAME := " + spec["name"],
             "SWEEP_DATASETS := " + " ".join(spec["datasets"]),
             "SWEEP_CELLS := " + " ".join(c["id"] for c in cells),
             "SWEEP_NCELLS := %d" % len(cells),
             "SWEEP_FAIL_APE := " + ("" if f.get("ape") is None else "%g" % f["ape"]),
             "SWEEP_FAIL_RPE := " + ("" if f.get("rpe") is None else "%g" % f["rpe"]),
             "SWEEP_FAIL_STUCK := " + ("" if f.get("stuck") is None else "%d" % f["stuck"]),
             "SWEEP_FAIL_TIME := " + ("" if f.get("time") is None else "%g" % f["time"]),
             "SWEEP_EVAL_EXTRA := " + " ".join(shlex.quote(a) for a in spec["eval_args"])]
    for i, c in enumerate(cells, 1):
        lines.append("SWEEP_CELL_%d := %s" % (i, c["id"]))
        lines.append("$(OUT)/cells/%s/done: $(OUT)/data/%s.slf $(OUT)/cells/%s/cell.json $(OUT)/cells/%s/fuzz.json"
                     % (c["id"], c["dataset"], c["id"], c["id"]))
    write_if_changed(os.path.join(out, "plan.mk"), "\n".join(lines) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
