#!/usr/bin/env python3
"""report.py OUT: plots of error against perturbation value (one per dataset, one line per algorithm with
its repeats' standard deviation as error bars; partial failures as open triangles, total failures as
crosses, both in the algorithm's colour and drawn at the top when the failed runs left no error to plot; the
key under the plot) as OUT/plots/DATASET.png and .svg via gnuplot, and OUT/report.html with the plots,
the breakpoint table and the summary table. Reads OUT/summary.csv and OUT/breakpoints.csv (aggregate.py)."""
import csv
import html
import json
import os
import subprocess
import sys

# gnuplot point types and key labels of the failure classes; one colour per algorithm (colour-blind safe)
MARK = {"partial": ("8", "partial failure (some repeats fail)"), "total": ("2", "total failure (all repeats fail)")}
COLOURS = ["#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9", "#d55e00", "#f0e442", "#000000"]


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None


def plot(out, dataset, rows, spec):
    """Writes one gnuplot data block per algorithm and failure class; returns the plot's base path."""
    base = os.path.join(out, "plots", dataset)
    os.makedirs(os.path.dirname(base), exist_ok=True)
    algos = list(dict.fromkeys(r["algorithm"] for r in rows))
    errors = [num(r["ate_rmse_mean"]) + (num(r["ate_rmse_std"]) or 0) for r in rows
              if num(r["ate_rmse_mean"]) is not None]  # the error bars' tops
    top = max(errors) * 1.1 if errors and max(errors) > 0 else 1.0
    data, series = [], []
    classes_seen = set()
    for i, a in enumerate(algos):
        colour = COLOURS[i % len(COLOURS)]
        name = a.replace("'", "")
        mine = sorted((r for r in rows if r["algorithm"] == a), key=lambda r: float(r["value"]))
        if any(num(r["ate_rmse_mean"]) is not None for r in mine):
            data.append("\n".join("%s %s %s" % (r["value"], r["ate_rmse_mean"] or "NaN", r["ate_rmse_std"] or "0")
                                  for r in mine))
            series.append("'-' using 1:2:3 with yerrorlines lw 2 pt 7 ps 0.6 lc rgb '%s' title '%s'" % (colour, name))
        for cls in ("partial", "total"):
            pts = [r for r in mine if r["failure"] == cls]
            if pts:
                data.append("\n".join("%s %s" % (r["value"], r["ate_rmse_mean"] or "%g" % top) for r in pts))
                series.append("'-' using 1:2 with points pt %s ps 2 lw 2 lc rgb '%s' notitle" % (MARK[cls][0], colour))
                classes_seen.add(cls)
    # the failure classes' key entries, once each, in black: the colour says the algorithm
    series += ["NaN with points pt %s ps 2 lw 2 lc rgb 'black' title '%s'" % (MARK[c][0], MARK[c][1])
               for c in ("partial", "total") if c in classes_seen]
    if not series:
        return None  # nothing ran to completion: no curve, no failure to mark
    p = spec["perturbation"]
    head = ["set xlabel '%s %s'" % (p["kind"], p["param"]),
            "set ylabel 'ATE RMSE (m), mean of %d repeats'" % spec["repeats"],
            "set title '%s on %s'" % (spec["name"], dataset), "set key below horizontal", "set grid",
            "set yrange [0:%g]" % (top * 1.05), "set offsets graph 0.05, graph 0.05, 0, 0",
            "set datafile missing 'NaN'"]
    body = "plot " + ", ".join(series) + "\n" + "".join(d + "\ne\n" for d in data)
    for term, ext in (("pngcairo noenhanced size 900,560", "png"), ("svg noenhanced size 900,560", "svg")):
        script = "set terminal %s\nset output '%s.%s'\n%s\n%s" % (term, base, ext, "\n".join(head), body)
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return base


# The paper's plot: points coloured from dark purple (the lowest mean quality) to yellow (the highest),
# linearly in RGB over the plotted range; + partial and x total failures in the dataset's colour.
PALETTE = ("#2c0d6b", "#f5d94a")
PAPER_MARK = {"partial": ("1", "partial failure (+)"), "total": ("2", "total failure (x)")}


def paper_plot(out, algorithm, rows, breaks, spec):
    """The SLAMFuse paper's plot for one algorithm: mean ATE RMSE minus the baseline's (the value the
    breakpoints go out from) over the perturbation value, one line per dataset, each point coloured by the
    mean input-quality metric of the perturbed frames. Writes OUT/plots/paper_ALGO.{gp,png,svg}."""
    base = os.path.join(out, "plots", "paper_" + algorithm.replace("/", "_"))
    os.makedirs(os.path.dirname(base), exist_ok=True)
    datasets = list(dict.fromkeys(r["dataset"] for r in rows))
    diffs, lines = {}, []
    for d in datasets:
        mine = sorted((r for r in rows if r["dataset"] == d), key=lambda r: float(r["value"]))
        baseline = next((b["baseline"] for b in breaks if b["algorithm"] == algorithm and b["dataset"] == d), None)
        ref = next((num(r["ate_rmse_mean"]) for r in mine if baseline is not None and float(r["value"]) == float(baseline)), None)
        diffs[d] = [(r, num(r["ate_rmse_mean"]) - ref if ref is not None and num(r["ate_rmse_mean"]) is not None else None)
                    for r in mine]
    known = [v for d in datasets for _, v in diffs[d] if v is not None]
    if not known:
        return None
    span = max(known) - min(known) or max(abs(max(known)), 1e-3)
    top = max(known) + 0.1 * span  # failed values without an error are marked here
    quality = [num(r["quality_mean"]) for d in datasets for r, _ in diffs[d] if num(r.get("quality_mean")) is not None]
    coloured = bool(quality)
    data, series = [], []
    for i, d in enumerate(datasets):
        colour = COLOURS[i % len(COLOURS)]
        pts = [(r, v) for r, v in diffs[d] if v is not None]
        if pts:
            data.append("\n".join("%s %r %s" % (r["value"], v, r.get("quality_mean") or "NaN") for r, v in pts))
            series.append("'-' using 1:2 with lines lw 2 lc rgb '%s' title '%s'" % (colour, d.replace("'", "")))
            data.append(data[-1])
            series.append("'-' using 1:2:3 with points pt 7 ps 1.6 lc palette notitle" if coloured else
                          "'-' using 1:2 with points pt 7 ps 1.6 lc rgb '%s' notitle" % colour)
        for cls in ("partial", "total"):
            marks = [(r, v) for r, v in diffs[d] if r["failure"] == cls]
            if marks:
                data.append("\n".join("%s %r" % (r["value"], v if v is not None else top) for r, v in marks))
                series.append("'-' using 1:2 with points pt %s ps 2.4 lw 2 lc rgb '%s' notitle" % (PAPER_MARK[cls][0], colour))
    series += ["NaN with points pt %s ps 2 lw 2 lc rgb 'black' title '%s'" % (PAPER_MARK[c][0], PAPER_MARK[c][1])
               for c in ("partial", "total") if any(r["failure"] == c for d in datasets for r, _ in diffs[d])]
    p = spec["perturbation"]
    metric = next((r["quality_metric"] for r in rows if r.get("quality_metric")), "")
    identity = p.get("identity")
    against = ("the unperturbed runs (%s = %s)" % (p["param"], identity) if identity is not None
               else "the value of least mean error (no identity given)")
    head = ["set xlabel '%s %s'" % (p["kind"], p["param"]),
            "set ylabel 'mean ATE RMSE minus the baseline''s (m)'",
            "set title '%s: %s, ATE change against %s'" % (spec["name"], algorithm, against),
            "set key below horizontal", "set grid", "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05",
            "set datafile missing 'NaN'"]
    if coloured:
        head += ["set palette defined (0 '%s', 1 '%s')" % PALETTE,
                 "set cbrange [%r:%r]" % (min(quality), max(quality) if max(quality) > min(quality) else min(quality) + 1),
                 "set cblabel 'mean %s of the perturbed frames'" % metric]
    body = "plot " + ", ".join(series) + "\n" + "".join(x + "\ne\n" for x in data)
    with open(base + ".gp", "w") as f:
        f.write("\n".join(head) + "\n" + body)
    for term, ext in (("pngcairo noenhanced size 900,560", "png"), ("svg noenhanced size 900,560", "svg")):
        script = "set terminal %s\nset output '%s.%s'\n%s\n%s" % (term, base, ext, "\n".join(head), body)
        subprocess.run(["gnuplot"], input=script, text=True, check=True)
    return base


# Once the page has loaded, the body says how many images it has and how many could not be shown (the
# headless-browser check of tests/sweep/test_units.py reads these).
IMAGE_CHECK = """<script>
window.addEventListener('load', function () {
  var imgs = document.images, broken = 0;
  for (var i = 0; i < imgs.length; ++i) if (!imgs[i].complete || imgs[i].naturalWidth === 0) ++broken;
  document.body.setAttribute('data-images', String(imgs.length));
  document.body.setAttribute('data-images-broken', String(broken));
});
</script>"""


def shown(text):
    """A table cell: numbers with a fraction to 4 significant digits (the CSV files keep every digit)."""
    v = num(text)
    return "%.4g" % v if v is not None and not str(text).lstrip("-").isdigit() else str(text)


def table(rows, columns, classes=None):
    out = ["<table><tr>" + "".join("<th>%s</th>" % html.escape(c) for c in columns) + "</tr>"]
    for r in rows:
        cls = ' class="%s"' % r[classes] if classes and r.get(classes) else ""
        out.append("<tr%s>" % cls + "".join("<td>%s</td>" % html.escape(shown(r[c])) for c in columns) + "</tr>")
    return "\n".join(out + ["</table>"])


def main(argv):
    if len(argv) != 2:
        print("usage: report.py OUT", file=sys.stderr)
        return 2
    out = argv[1]
    with open(os.path.join(out, "sweep.json")) as f:
        spec = json.load(f)
    summary = read_csv(os.path.join(out, "summary.csv"))
    breaks = read_csv(os.path.join(out, "breakpoints.csv"))
    results = read_csv(os.path.join(out, "results.csv"))
    plots = []
    for dataset in dict.fromkeys(r["dataset"] for r in summary):
        base = plot(out, dataset, [r for r in summary if r["dataset"] == dataset], spec)
        if base:
            plots.append(os.path.relpath(base, out))
    paper = []
    for algorithm in dict.fromkeys(r["algorithm"] for r in summary):
        base = paper_plot(out, algorithm, [r for r in summary if r["algorithm"] == algorithm], breaks, spec)
        if base:
            paper.append(os.path.relpath(base, out))
    for b in breaks:
        b["partial_from"] = b["partial_from"] or "none in range"
        b["total_from"] = b["total_from"] or "none in range"
    failed = [r for r in results if r["status"] != "ok"]
    p = spec["perturbation"]
    crit = ", ".join("%s > %s" % (k, v) for k, v in spec["failure"].items()) or "tool failures only"
    page = ["<!doctype html><html><head><meta charset='utf-8'><title>sweep %s</title>" % html.escape(spec["name"]),
            "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
            "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right;white-space:nowrap}.partial{background:#ffe0b0}"
            ".total,.failed{background:#f8c0c0}.missing{background:#ddd}</style></head><body>",
            "<h1>Sweep %s</h1>" % html.escape(spec["name"]),
            "<p>%s: %s of %s over %s; %d repeats per value (seed %d + repeat number), perturbed at the %s of slam-run "
            "in random windows %s; failure: %s, or any tool of the pipeline failing. A value is a partial failure "
            "when some of its repeats fail, a total failure when all do.</p>"
            % (html.escape(p["kind"]), html.escape(p["param"]), html.escape(", ".join(p.get("sensors", []) + p.get("kinds", []))),
               html.escape(" ".join(str(v) for v in spec["values"])), spec["repeats"], spec["seed"],
               "input" if p["stage"] == "input" else "output", html.escape(json.dumps(p["windows"])), html.escape(crit)),
            "<p>Rows: <a href='results.csv'>results.csv</a> (one per cell), <a href='summary.csv'>summary.csv</a>, "
            "<a href='breakpoints.csv'>breakpoints.csv</a>.</p>", "<h2>Error against perturbation value</h2>"]
    page += ["<p><img src='%s.svg' alt='%s'></p>" % (html.escape(b), html.escape(b)) for b in plots]
    if not plots:
        page.append("<p>No cell has finished yet: nothing to plot.</p>")
    page += ["<h2>ATE change against the baseline, coloured by input quality (the SLAMFuse paper's plot)</h2>",
             "<p>Per algorithm, one line per dataset: mean ATE RMSE minus that of the baseline (%s), each point "
             "coloured by the mean input-quality metric of the perturbed frames (brightness for brightness, "
             "contrast for contrast, sharpness for blur; every frame's at the baseline), + partial and x total "
             "failures (drawn at the top when the failed runs left no error).</p>"
             % html.escape("the unperturbed runs, %s = %s" % (p["param"], p["identity"]) if p.get("identity") is not None
                           else "the value of least mean error: the sweep names no identity value")]
    page += ["<p><img src='%s.svg' alt='%s'></p>" % (html.escape(b), html.escape(b)) for b in paper]
    if not paper:
        page.append("<p>No error against a baseline to plot yet.</p>")
    page += ["<h2>Breakpoints (where failure begins, going outward from the baseline)</h2>",
             table(breaks, ["algorithm", "dataset", "baseline", "side", "partial_from", "total_from"]),
             "<h2>Per value</h2>",
             table(summary, ["algorithm", "dataset", "value", "repeats", "done", "failures", "failure",
                             "ate_rmse_mean", "ate_rmse_std", "rpe_rmse_mean", "compute_mean_ms", "quality_mean"],
                   "failure"),
             "<h2>Failed or missing cells (%d of %d)</h2>" % (len(failed), len(results)),
             table(failed, ["cell", "status", "why"], "status"), IMAGE_CHECK, "</body></html>"]
    with open(os.path.join(out, "report.html.tmp"), "w") as f:
        f.write("\n".join(page) + "\n")
    os.replace(os.path.join(out, "report.html.tmp"), os.path.join(out, "report.html"))
    print("report: " + os.path.join(out, "report.html"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
