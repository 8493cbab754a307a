#!/usr/bin/env python3
"""Independent reference for slam-diagnose's correlations: reads a slam-eval per-frame CSV and prints, as
JSON, {metric: {lag: [n, pearson, spearman]}} of the APE with each metric column, for lags -L..L
(pairs (ape[i], metric[i - lag]) where both cells are present). Python standard library only."""
import csv, json, math, sys


def pearson(x, y):
    n = len(x)
    if n < 3:
        return None
    mx, my = sum(x) / n, sum(y) / n
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    sxx = sum((a - mx) ** 2 for a in x)
    syy = sum((b - my) ** 2 for b in y)
    if sxx == 0 or syy == 0:
        return None
    return sxy / math.sqrt(sxx * syy)


def ranks(v):
    order = sorted(range(len(v)), key=lambda i: v[i])
    r = [0.0] * len(v)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and v[order[j + 1]] == v[order[i]]:
            j += 1
        for k in range(i, j + 1):
            r[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return r


def main(path, max_lag):
    rows = list(csv.DictReader(open(path)))
    metrics = [c for c in rows[0].keys() if c not in ("time", "frame", "ape", "rpe", "perturbation", "compute_ms")]
    cell = lambda r, c: float(r[c]) if r[c] != "" else None
    ape = [cell(r, "ape") for r in rows]
    out = {}
    for m in metrics:
        vals = [cell(r, m) for r in rows]
        out[m] = {}
        for lag in range(-max_lag, max_lag + 1):
            x, y = [], []
            for i in range(len(rows)):
                j = i - lag
                if 0 <= j < len(rows) and ape[i] is not None and vals[j] is not None:
                    x.append(ape[i])
                    y.append(vals[j])
            out[m][str(lag)] = [len(x), pearson(x, y), pearson(ranks(x), ranks(y)) if len(x) >= 3 else None]
    print(json.dumps(out))


main(sys.argv[1], int(sys.argv[2]))
