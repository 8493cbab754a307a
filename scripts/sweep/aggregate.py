#!/usr/bin/env python3
"""aggregate.py OUT: one tidy row per cell in OUT/results.csv, one row per (algorithm, dataset, value) in
OUT/summary.csv, and the breakpoints in OUT/breakpoints.csv (docs/sweeps.md).

A cell fails when a tool of its pipeline exits non-zero (slam-fuzz, slam-run: a crash, slam-eval) or when
slam-eval's failure criteria are met. A value is a partial failure when some of its repeats fail and a
total failure when all do. The breakpoint on each side of the baseline (the identity value, else the value
of least mean error) is the first value, going outward, that fails at least partially."""
import csv
import json
import math
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sweeplib  # noqa: E402

RESULT_COLUMNS = ["sweep", "cell", "algorithm", "dataset", "perturbation", "param", "value", "repeat", "seed",
                  "stage", "status", "failed", "why", "failure_frame", "ate_rmse", "ate_mean", "ate_median",
                  "ate_std", "ate_min", "ate_max", "rpe_rmse", "rpe_mean", "rpe_max", "pairs", "frames",
                  "compute_total_s", "compute_mean_ms", "compute_max_ms", "quality_metric", "quality", "wall_s",
                  "fuzz_rc", "run_rc", "eval_rc", "host", "slurm_job"]
SUMMARY_COLUMNS = ["algorithm", "dataset", "perturbation", "param", "value", "repeats", "done", "failures",
                   "failure", "ate_rmse_mean", "ate_rmse_std", "rpe_rmse_mean", "compute_mean_ms", "quality_metric",
                   "quality_mean", "wall_s_mean"]
# The input-quality metric (slam-eval's) that each perturbation kind acts on, as the SLAMFuse paper plots it.
QUALITY = {"brightness": "brightness", "contrast": "contrast", "blur": "sharpness"}
BREAKPOINT_COLUMNS = ["algorithm", "dataset", "perturbation", "param", "baseline", "side", "partial_from",
                      "total_from"]


def read_done(path):
    out = {}
    with open(path) as f:
        for line in f:
            key, _, value = line.rstrip("\n").partition("=")
            out[key] = value
    return out


def last_error(path):
    try:
        with open(path, errors="replace") as f:
            lines = [l.strip() for l in f if l.strip()]
    except OSError:
        return ""
    errors = [l for l in lines if ": error: " in l]
    return (errors or lines or [""])[-1]


def did_not_start(ev, cell_dir):
    """slam-run's reason when the algorithm never ran ("did not start: ..."): slam-eval's failure, else
    slam-run's error line; None when it did start."""
    reason = ((ev or {}).get("failure") or {}).get("reason") or ""
    if reason.startswith("did not start"):
        return reason
    line = last_error(os.path.join(cell_dir, "run.err"))
    at = line.find(": error: did not start")
    return line[at + len(": error: "):].replace("; the output stream is complete", "") if at >= 0 else None


def fmt(v):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return "%.9g" % v if isinstance(v, float) else str(v)


def not_recorded(out):
    """The last reason each cell's attempt was not recorded (run-cell.sh: killed, disk full), by cell."""
    reasons = {}
    try:
        with open(os.path.join(out, "not-recorded.log"), errors="replace") as f:
            for line in f:
                cell, _, rest = line.rstrip("\n").partition(" ")
                reasons[cell] = rest.partition(" ")[2]
    except OSError:
        pass
    return reasons


def cell_row(spec, cell, cell_dir, reasons):
    row = {k: "" for k in RESULT_COLUMNS}
    row.update(sweep=spec["name"], cell=cell["id"], algorithm=cell["algorithm"], dataset=cell["dataset"],
               perturbation=cell["perturbation"], param=cell["param"], value=cell["value"], repeat=cell["repeat"],
               seed=cell["seed"], stage=cell["stage"], quality_metric=QUALITY.get(cell["perturbation"], ""))
    done_path = os.path.join(cell_dir, "done")
    if not os.path.exists(done_path):
        row.update(status="missing")
        if cell["id"] in reasons:
            row.update(why="last attempt not recorded: " + reasons[cell["id"]])
        return row
    done = read_done(done_path)
    for key in ("fuzz_rc", "run_rc", "eval_rc", "wall_s", "host", "slurm_job"):
        row[key] = done.get(key, "")
    why = []
    for tool, key, err in (("slam-fuzz", "fuzz_rc", "fuzz.err"), ("slam-run", "run_rc", "run.err"),
                           ("slam-eval", "eval_rc", "eval.err")):
        if done.get(key, "0") != "0":
            why.append("%s exit %s: %s" % (tool, done[key], last_error(os.path.join(cell_dir, err))))
    try:
        with open(os.path.join(cell_dir, "eval.json")) as f:
            ev = json.load(f)
    except (OSError, ValueError):
        ev = None
        if not why:
            why.append("slam-eval wrote no JSON")
    if ev:
        traj = ev.get("trajectory", ev)  # slam-eval/1 keeps pairs, ape and rpe at the top level
        ape = (traj.get("ape") or {}).get("trans") or {}
        rpe = (traj.get("rpe") or {}).get("trans") or {}
        timing = ev.get("timing") or {}
        cms = timing.get("compute_ms") or {}
        row.update(ate_rmse=fmt(ape.get("rmse")), ate_mean=fmt(ape.get("mean")), ate_median=fmt(ape.get("median")),
                   ate_std=fmt(ape.get("std")), ate_min=fmt(ape.get("min")), ate_max=fmt(ape.get("max")),
                   rpe_rmse=fmt(rpe.get("rmse")), rpe_mean=fmt(rpe.get("mean")), rpe_max=fmt(rpe.get("max")),
                   pairs=fmt(traj.get("pairs")), frames=fmt(timing.get("frames")),
                   compute_total_s=fmt(timing.get("total_s")), compute_mean_ms=fmt(cms.get("mean")),
                   compute_max_ms=fmt(cms.get("max")))
        # The mean quality of the perturbed frames (of every frame when none was perturbed: the baseline).
        quality = (ev.get("perturbed_input_metrics") or ev.get("input_metrics") or {}).get(row["quality_metric"])
        row["quality"] = fmt((quality or {}).get("mean"))
        if "ape" not in traj:  # nothing to measure the error with is a failure of the cell
            notes = [w for w in ev.get("warnings", []) if "trajectory" in w]
            why.append(notes[0] if notes else "no trajectory metrics")
        failure = ev.get("failure") or {}
        if failure.get("failed"):
            why.append(failure.get("reason") or "failure criterion met")
            row["failure_frame"] = fmt(failure.get("first_frame"))
    start = did_not_start(ev, cell_dir)
    if start:  # the one cause: the exit codes and the missing metrics all follow from it
        why = [start]
    row.update(status="failed" if why else "ok", failed=1 if why else 0, why="; ".join(why))
    return row


def number(s):
    try:
        v = float(s)
        return v if math.isfinite(v) else None
    except (TypeError, ValueError):
        return None


def mean(xs):
    return statistics.fmean(xs) if xs else None


def summarise(rows):
    """Rows per (algorithm, dataset, value), in sweep order."""
    groups = {}
    for r in rows:
        groups.setdefault((r["algorithm"], r["dataset"], r["value"]), []).append(r)
    out = []
    for (algo, dataset, value), rs in groups.items():
        done = [r for r in rs if r["status"] != "missing"]
        failures = sum(1 for r in done if r["failed"] == 1)
        if not done:
            failure = "missing"
        elif failures == 0:
            failure = "none"
        elif failures == len(done):
            failure = "total"
        else:
            failure = "partial"
        ate = [v for v in (number(r["ate_rmse"]) for r in done) if v is not None]
        out.append({"algorithm": algo, "dataset": dataset, "perturbation": rs[0]["perturbation"],
                    "param": rs[0]["param"], "value": value, "repeats": len(rs), "done": len(done),
                    "failures": failures, "failure": failure, "ate_rmse_mean": mean(ate),
                    "ate_rmse_std": statistics.pstdev(ate) if len(ate) > 1 else (0.0 if ate else None),
                    "rpe_rmse_mean": mean([v for v in (number(r["rpe_rmse"]) for r in done) if v is not None]),
                    "compute_mean_ms": mean([v for v in (number(r["compute_mean_ms"]) for r in done) if v is not None]),
                    "quality_metric": rs[0]["quality_metric"],
                    "quality_mean": mean([v for v in (number(r["quality"]) for r in done) if v is not None]),
                    "wall_s_mean": mean([v for v in (number(r["wall_s"]) for r in done) if v is not None])})
    return out


def breakpoints(summary, identity):
    groups = {}
    for s in summary:
        groups.setdefault((s["algorithm"], s["dataset"]), []).append(s)
    out = []
    for (algo, dataset), ss in groups.items():
        ss = sorted(ss, key=lambda s: s["value"])
        values = [s["value"] for s in ss]
        if identity is not None and identity in values:
            base = identity
        else:
            fine = [s for s in ss if s["failure"] == "none" and s["ate_rmse_mean"] is not None]
            base = min(fine, key=lambda s: s["ate_rmse_mean"])["value"] if fine else values[0]
        for side, seq in (("below", [s for s in reversed(ss) if s["value"] < base]),
                          ("above", [s for s in ss if s["value"] > base])):
            if not seq:
                continue
            partial = next((s["value"] for s in seq if s["failure"] in ("partial", "total")), None)
            total = next((s["value"] for s in seq if s["failure"] == "total"), None)
            out.append({"algorithm": algo, "dataset": dataset, "perturbation": ss[0]["perturbation"],
                        "param": ss[0]["param"], "baseline": base, "side": side,
                        "partial_from": partial, "total_from": total})
    return out


def write_csv(path, columns, rows):
    tmp = "%s.tmp-%d" % (path, os.getpid())
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=columns, lineterminator="\n")
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r[k]) if isinstance(r[k], float) or r[k] is None else r[k] for k in columns})
    os.replace(tmp, path)


def main(argv):
    if len(argv) != 2:
        print("usage: aggregate.py OUT", file=sys.stderr)
        return 2
    out = argv[1]
    with open(os.path.join(out, "sweep.json")) as f:
        spec = json.load(f)
    reasons = not_recorded(out)
    rows = [cell_row(spec, c, os.path.join(out, "cells", c["id"]), reasons) for c in sweeplib.cells(spec)]
    summary = summarise(rows)
    write_csv(os.path.join(out, "summary.csv"), SUMMARY_COLUMNS, summary)
    write_csv(os.path.join(out, "breakpoints.csv"), BREAKPOINT_COLUMNS,
              breakpoints(summary, spec["perturbation"].get("identity")))
    # results.csv last: it is Make's target, so a killed aggregation is redone on the next run.
    write_csv(os.path.join(out, "results.csv"), RESULT_COLUMNS, rows)
    missing = sum(1 for r in rows if r["status"] == "missing")
    failed = sum(1 for r in rows if r["status"] == "failed")
    print("sweep %s: %d cells, %d failed, %d missing -> %s" % (spec["name"], len(rows), failed, missing,
                                                              os.path.join(out, "results.csv")))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
