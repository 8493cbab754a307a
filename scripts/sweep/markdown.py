#!/usr/bin/env python3
"""markdown.py SUMMARY.csv [DATASET]: the sweep's summary (aggregate.py) as one Markdown table, one row per
perturbation value and the algorithms side by side: ATE after alignment in mm, mean (population std) over
the repeats that gave one (failed repeats among them: "k/n failed" beside it), mean compute per frame in ms (wall,
slam-run's records), and the perturbed input's quality metric (all algorithms see the same perturbed input:
the first one's figure). Algorithms in the summary's order (the sweep's). docs/benchmarks.md's sweep tables are this script's output."""
import sys

from report import num, read_csv


def fmt(x, digits):
    return "-" if x is None else f"{x:.{digits}f}"


def main(argv):
    if len(argv) not in (2, 3):
        print("usage: markdown.py SUMMARY.csv [DATASET]", file=sys.stderr)
        return 2
    rows = read_csv(argv[1])
    if len(argv) == 3:
        rows = [r for r in rows if r["dataset"] == argv[2]]
    if not rows:
        print("markdown.py: no rows", file=sys.stderr)
        return 1
    algos = list(dict.fromkeys(r["algorithm"] for r in rows))
    values = sorted({num(r["value"]) for r in rows})
    by = {(r["algorithm"], num(r["value"])): r for r in rows}
    quality = rows[0]["quality_metric"] or "quality"
    param = f'{rows[0]["perturbation"]} {rows[0]["param"]}'
    head = [param, quality] + [f"{a} ATE mm (std)" for a in algos] + [f"{a} compute ms" for a in algos]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    for v in values:
        first = next(by[(a, v)] for a in algos if (a, v) in by)
        cells = [f"{v:g}", fmt(num(first["quality_mean"]), 1)]
        for a in algos:
            r = by.get((a, v))
            if r is None:
                cells.append("-")
                continue
            mean, std = num(r["ate_rmse_mean"]), num(r["ate_rmse_std"])
            text = "-" if mean is None else f"{1000 * mean:.2f} ({1000 * (std or 0):.2f})"
            failures = int(num(r["failures"]) or 0)
            if failures:
                text += f", {failures}/{r['repeats']} failed"
            cells.append(text)
        for a in algos:
            r = by.get((a, v))
            cells.append(fmt(num(r["compute_mean_ms"]) if r else None, 1))
        print("| " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
