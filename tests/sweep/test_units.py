#!/usr/bin/env python3
"""Unit tests of the sweep scripts without the tools: expansion of every example, bad descriptions, and
partial/total failure and breakpoints from hand-written cell results (expected values by hand)."""
import csv
import glob
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCRIPTS = os.path.join(ROOT, "scripts", "sweep")
sys.path.insert(0, SCRIPTS)
import sweeplib  # noqa: E402


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


class Expansion(unittest.TestCase):
    def test_value_range_is_the_papers(self):
        # -255, -230, ..., 245: 21 values (255 is not on the grid of step 25 from -255).
        spec = {"values": {"from": -255, "to": 255, "step": 25}}
        values = sweeplib._values(spec)
        self.assertEqual(len(values), 21)
        self.assertEqual(values[0], -255)
        self.assertEqual(values[-1], 245)
        self.assertIn(-5, values)

    def test_examples_expand(self):
        examples = sorted(glob.glob(os.path.join(ROOT, "examples", "sweeps", "*.json")))
        self.assertGreaterEqual(len(examples), 3)
        for path in examples:
            spec = sweeplib.load(path)
            cells = sweeplib.cells(spec)
            expected = len(spec["algorithms"]) * len(spec["datasets"]) * len(spec["values"]) * spec["repeats"]
            self.assertEqual(len(cells), expected, path)
            self.assertEqual(len({c["id"] for c in cells}), expected, path)

    def test_a_grid_without_the_identity_gets_it(self):
        spec = sweeplib.load(os.path.join(ROOT, "examples", "sweeps", "brightness-tum.json"))
        self.assertEqual(len(spec["values"]), 22)  # -255 ... 245 step 25, and the identity 0
        self.assertEqual(spec["values"][10:13], [-5, 0, 20])
        self.assertEqual([c["fuzz"]["rules"] for c in sweeplib.cells(spec) if c["value"] == 0][0], [])

    def test_repeats_differ_in_seed_only(self):
        spec = sweeplib.load(os.path.join(HERE, "offset.json"))
        cells = [c for c in sweeplib.cells(spec) if c["value"] == 0.04]
        self.assertEqual([c["seed"] for c in cells], [101, 102])
        bodies = [{k: v for k, v in c["fuzz"].items() if k != "seed"} for c in cells]
        self.assertTrue(all(b == bodies[0] for b in bodies))
        rule = bodies[0]["rules"][0]
        self.assertEqual(rule["perturb"], [{"kind": "timestamp_offset", "offset_s": 0.04}])
        self.assertEqual(rule["frames"], {"random_windows": {"duration_s": 1, "fraction": 0.1}})
        # The identity value runs unperturbed.
        self.assertEqual([c["fuzz"]["rules"] for c in sweeplib.cells(spec) if c["value"] == 0][0], [])

    def test_bad_descriptions(self):
        good = json.load(open(os.path.join(HERE, "offset.json")))
        cases = [({"values": []}, "values"), ({"repeats": 0}, "repeats"), ({"colour": 1}, "unknown key"),
                 ({"failure": {"speed": 1}}, "unknown criterion"), ({"algorithms": ["a__b"]}, "no __"),
                 ({"perturbation": {"kind": "blur", "param": "k"}}, "target"),
                 ({"datasets": {"x": {}}}, "convert"),
                 ({"perturbation": {**good["perturbation"], "identity": "0"}}, "identity")]
        with tempfile.TemporaryDirectory() as d:
            for change, message in cases:
                path = os.path.join(d, "s.json")
                write(path, json.dumps({**good, **change}))
                with self.assertRaises(sweeplib.SweepError) as e:
                    sweeplib.load(path)
                self.assertIn(message, str(e.exception))
                r = subprocess.run([sys.executable, os.path.join(SCRIPTS, "expand.py"), path, d + "/out"],
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 2)
                self.assertTrue(r.stderr.startswith("sweep: error: "), r.stderr)


class Aggregation(unittest.TestCase):
    def test_partial_total_and_breakpoints(self):
        # Values -2..2, 4 repeats. Failures by hand: -2: all (total), -1: 1 of 4 (partial), 0, 1: none,
        # 2: 2 of 4 (partial). Breakpoints from the identity 0: below -1 (partial) / -2 (total), above 2 / none.
        spec = {"name": "t", "datasets": {"d": {"convert": "true"}}, "algorithms": ["a"],
                "perturbation": {"kind": "brightness", "param": "delta", "kinds": ["camera"], "identity": 0},
                "values": [-2, -1, 0, 1, 2], "repeats": 4}
        fails = {-2: {1, 2, 3, 4}, -1: {3}, 0: set(), 1: set(), 2: {1, 4}}
        with tempfile.TemporaryDirectory() as out:
            write(os.path.join(out, "s.json"), json.dumps(spec))
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "expand.py"), os.path.join(out, "s.json"), out], check=True)
            for c in sweeplib.cells(sweeplib.load(os.path.join(out, "s.json"))):
                d = os.path.join(out, "cells", c["id"])
                if c["value"] == 1 and c["repeat"] == 4:
                    continue  # never ran: a missing row
                crash = c["value"] == -2 and c["repeat"] == 1
                write(os.path.join(d, "done"), "fuzz_rc=0\nrun_rc=%d\neval_rc=0\nwall_s=1.5\nhost=h\nslurm_job=\n" % (4 if crash else 0))
                write(os.path.join(d, "run.err"), "slam-run: error: the algorithm failed 1 time(s)\n" if crash else "")
                failed = c["repeat"] in fails[c["value"]] and not crash
                ate = abs(c["value"]) * 0.1 + c["repeat"] * 0.01
                write(os.path.join(d, "eval.json"), json.dumps({
                    "pairs": 10, "ape": {"trans": {"rmse": ate, "mean": ate, "median": ate, "std": 0, "min": 0, "max": ate}},
                    "rpe": {"trans": {"rmse": 0.5, "mean": 0.5, "max": 0.5}},
                    "timing": {"frames": 10, "total_s": 0.2, "compute_ms": {"mean": 20, "max": 30}},
                    "failure": {"failed": failed, "reason": "ape %.2f m > --fail-ape" % ate if failed else "", "first_frame": 7 if failed else None}}))
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "aggregate.py"), out], check=True, capture_output=True)
            rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
            self.assertEqual(len(rows), 20)
            crash = [r for r in rows if r["cell"] == "a__d__v-2__r1"][0]
            self.assertEqual(crash["status"], "failed")
            self.assertIn("slam-run exit 4: slam-run: error: the algorithm failed", crash["why"])
            self.assertEqual([r["status"] for r in rows if r["cell"] == "a__d__v1__r4"], ["missing"])
            summary = {float(s["value"]): s for s in csv.DictReader(open(os.path.join(out, "summary.csv")))}
            self.assertEqual({v: s["failure"] for v, s in summary.items()},
                             {-2: "total", -1: "partial", 0: "none", 1: "none", 2: "partial"})
            self.assertEqual(summary[1]["done"], "3")
            # Mean ATE at 2: 0.2 + (0.01 + 0.02 + 0.03 + 0.04) / 4 = 0.225.
            self.assertAlmostEqual(float(summary[2]["ate_rmse_mean"]), 0.225)
            breaks = {b["side"]: b for b in csv.DictReader(open(os.path.join(out, "breakpoints.csv")))}
            self.assertEqual((breaks["below"]["partial_from"], breaks["below"]["total_from"]), ("-1", "-2"))
            self.assertEqual((breaks["above"]["partial_from"], breaks["above"]["total_from"]), ("2", ""))

    def test_a_cell_whose_algorithm_did_not_start_names_why(self):
        # slam-run exit 5 and slam-eval's failure event, as they are for an adapter that exits at start-up.
        spec = {"name": "t", "datasets": {"d": {"convert": "true"}}, "algorithms": ["a"],
                "perturbation": {"kind": "brightness", "param": "delta", "kinds": ["camera"], "identity": 0},
                "values": [0], "repeats": 2}
        reason = "did not start: adapter 'orb' exited with status 127 before its handshake; its stderr: " \
                 "orb: error while loading shared libraries: libpangolin.so"
        with tempfile.TemporaryDirectory() as out:
            write(os.path.join(out, "s.json"), json.dumps(spec))
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "expand.py"), os.path.join(out, "s.json"), out], check=True)
            for c in sweeplib.cells(sweeplib.load(os.path.join(out, "s.json"))):
                d = os.path.join(out, "cells", c["id"])
                write(os.path.join(d, "done"), "fuzz_rc=0\nrun_rc=5\neval_rc=0\nwall_s=0.1\nhost=h\nslurm_job=\n")
                write(os.path.join(d, "run.err"), "orb: error while loading shared libraries: libpangolin.so\n"
                      "slam-run: error: %s; the output stream is complete\n" % reason)
                ev = {"warnings": ["the stream has no estimated poses: no trajectory metrics"],
                      "failure": {"failed": True, "reason": reason, "first_frame": None}}
                if c["repeat"] == 2:  # an eval that had nothing to say: the reason comes from slam-run's error
                    ev = {"warnings": ev["warnings"], "failure": {"failed": False, "reason": "", "first_frame": None}}
                write(os.path.join(d, "eval.json"), json.dumps(ev))
            subprocess.run([sys.executable, os.path.join(SCRIPTS, "aggregate.py"), out], check=True, capture_output=True)
            rows = list(csv.DictReader(open(os.path.join(out, "results.csv"))))
            self.assertEqual([(r["status"], r["why"], r["run_rc"]) for r in rows], [("failed", reason, "5")] * 2)


def report_of(out, spec, ate, quality, failed, no_error=lambda d, v, r: False):
    """Expands `spec` into OUT, writes every cell's results by hand (ATE RMSE ate(d, v, r), mean brightness
    of the perturbed frames quality(d, v, r), every frame's 120 at the identity; failed(d, v, r) fails the
    cell, no_error(d, v, r) leaves it without error metrics), then runs aggregate.py and report.py."""
    write(os.path.join(out, "s.json"), json.dumps(spec))
    subprocess.run([sys.executable, os.path.join(SCRIPTS, "expand.py"), os.path.join(out, "s.json"), out], check=True)
    identity = spec["perturbation"].get("identity")
    for c in sweeplib.cells(sweeplib.load(os.path.join(out, "s.json"))):
        d, v, r = c["dataset"], c["value"], c["repeat"]
        cell = os.path.join(out, "cells", c["id"])
        write(os.path.join(cell, "done"), "fuzz_rc=0\nrun_rc=0\neval_rc=0\nwall_s=1\nhost=h\nslurm_job=\n")
        ev = {"input_metrics": {"brightness": {"mean": 120.0}}}
        if v != identity:
            ev["perturbed_input_metrics"] = {"brightness": {"mean": quality(d, v, r)}}
        if not no_error(d, v, r):
            e = ate(d, v, r)
            ev.update(pairs=10, ape={"trans": {"rmse": e, "mean": e, "median": e, "std": 0, "min": 0, "max": e}})
        bad = failed(d, v, r)
        ev["failure"] = {"failed": bad, "reason": "tracking lost" if bad else "", "first_frame": None}
        write(os.path.join(cell, "eval.json"), json.dumps(ev))
    subprocess.run([sys.executable, os.path.join(SCRIPTS, "aggregate.py"), out], check=True, capture_output=True)
    subprocess.run([sys.executable, os.path.join(SCRIPTS, "report.py"), out], check=True, capture_output=True)


def paper_series(out, algorithm):
    """The paper plot's gnuplot series (its `plot` line split) and their data blocks as rows of numbers."""
    script = open(os.path.join(out, "plots", "paper_%s.gp" % algorithm)).read()
    plot, _, data = script.partition("plot ")[2].partition("\n")
    blocks = [[[float(x) for x in line.split()] for line in b.strip().split("\n")]
              for b in data.split("\ne\n") if b.strip()]
    return script, plot.split(", "), blocks


class PaperPlot(unittest.TestCase):
    """The SLAMFuse paper's plot from hand-written cells: two datasets, brightness -2..2, 2 repeats. Cell
    (d, v, r): ATE RMSE = 0.05 (d1) or 0.08 (d2) + 0.1 |v| + 0.01 r; mean brightness of the perturbed frames
    100 + 20 v + r (at the identity 0 nothing is perturbed: every frame's, 120). d1 fails totally at -2
    (no error left) and partly at 2 (repeat 1)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = cls.tmp.name
        spec = {"name": "t", "datasets": {"d1": {"convert": "true"}, "d2": {"convert": "true"}}, "algorithms": ["a"],
                "perturbation": {"kind": "brightness", "param": "delta", "kinds": ["camera"], "identity": 0},
                "values": [-2, -1, 0, 1, 2], "repeats": 2}
        total = lambda d, v, r: d == "d1" and v == -2
        partial = lambda d, v, r: d == "d1" and v == 2 and r == 1
        report_of(cls.out, spec, lambda d, v, r: (0.05 if d == "d1" else 0.08) + 0.1 * abs(v) + 0.01 * r,
                  lambda d, v, r: 100.0 + 20 * v + r, lambda d, v, r: total(d, v, r) or partial(d, v, r), total)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_quality_is_the_perturbed_frames_mean(self):
        summary = {(s["dataset"], float(s["value"])): s for s in csv.DictReader(open(os.path.join(self.out, "summary.csv")))}
        self.assertEqual(summary[("d2", -1)]["quality_metric"], "brightness")
        self.assertAlmostEqual(float(summary[("d2", -1)]["quality_mean"]), 81.5)  # 100 - 20 + (1 + 2) / 2
        self.assertAlmostEqual(float(summary[("d1", 0)]["quality_mean"]), 120)

    def test_points_colours_marks_and_one_line_per_dataset(self):
        script, series, blocks = paper_series(self.out, "a")
        self.assertEqual(len(series), len(blocks) + 2)  # the two key entries of the failure marks
        rows = lambda i: blocks[i]
        lines = [i for i, s in enumerate(series) if "with lines" in s]
        self.assertEqual([series[i].split("title ")[1] for i in lines], ["'d1'", "'d2'"])
        # d2: ATE minus the baseline's = 0.1 |v|; colour from the quality 100 + 20 v + 1.5, 120 at 0.
        d2 = rows(lines[1])
        self.assertEqual([r[0] for r in d2], [-2, -1, 0, 1, 2])
        for (v, diff, q), want in zip(d2, [0.2, 0.1, 0, 0.1, 0.2]):
            self.assertAlmostEqual(diff, want)
            self.assertAlmostEqual(q, 120 if v == 0 else 101.5 + 20 * v)
        self.assertIn("lc palette", series[lines[1] + 1])
        self.assertEqual(rows(lines[1] + 1), d2)
        # d1: no point at -2 (no error); a total failure mark (x, gnuplot point type 2) drawn at the top,
        # 0.2 + 0.1 x (0.2 - 0) = 0.22, and a partial one (+, type 1) at 2.
        self.assertEqual([r[0] for r in rows(lines[0])], [-1, 0, 1, 2])
        marks = {s.split("pt ")[1].split()[0]: rows(i) for i, s in enumerate(series[:len(blocks)]) if "ps 2.4" in s}
        self.assertEqual(len(marks["2"]), 1)
        self.assertEqual(marks["2"][0][0], -2)
        self.assertAlmostEqual(marks["2"][0][1], 0.22)
        self.assertEqual(marks["1"][0][0], 2)
        self.assertAlmostEqual(marks["1"][0][1], 0.2)
        # The palette: quality 61.5 (lowest) -> #2c0d6b, 141.5 (highest) -> #f5d94a, 120 -> 73.125 % between.
        self.assertIn("set cbrange [61.5:141.5]", script)
        svg = open(os.path.join(self.out, "plots", "paper_a.svg")).read()
        colours = {tuple(int(c) for c in m) for m in re.findall(r"rgb\(\s*(\d+),\s*(\d+),\s*(\d+)\)", svg)}
        t = (120 - 61.5) / 80
        for want in [(44, 13, 107), (245, 217, 74), (44 + t * 201, 13 + t * 204, 107 - t * 33)]:
            self.assertTrue(any(all(abs(c - w) <= 2 for c, w in zip(col, want)) for col in colours), (want, colours))

    def test_report_shows_it_beside_ours(self):
        page = open(os.path.join(self.out, "report.html")).read()
        self.assertIn("<img src='plots/paper_a.svg'", page)
        self.assertIn("<img src='plots/d1.svg'", page)
        self.assertLess(page.index("plots/d2.svg"), page.index("plots/paper_a.svg"))

    @unittest.skipUnless(shutil.which("chromium"), "Debian's chromium (scripts/packages/diagnose.txt)")
    def test_report_shows_every_plot_in_headless_chromium(self):
        flags = ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync", "--disable-extensions", "--virtual-time-budget=5000",
                 "--user-data-dir=" + os.path.join(self.out, "profile"), "--dump-dom"]
        dom = subprocess.run(["chromium"] + flags + ["file://" + os.path.join(self.out, "report.html")],
                             capture_output=True, text=True, timeout=120).stdout
        self.assertIn('data-images="3"', dom)  # d1, d2 and the paper's plot for a
        self.assertIn('data-images-broken="0"', dom)


class PaperPlotBaseline(unittest.TestCase):
    """A grid without the identity (as the paper's -255..245 step 25 lacks 0): the sweep runs the identity
    as well, and the plot's differences are against those unperturbed runs, not against the value of least
    error. Cell (v, r): ATE RMSE 0.25 at v = 0, else 0.1 + 0.05 |v| + 0.01 r."""

    def test_the_identity_runs_and_is_the_baseline(self):
        spec = {"name": "t", "datasets": {"d": {"convert": "true"}}, "algorithms": ["a"],
                "perturbation": {"kind": "brightness", "param": "delta", "kinds": ["camera"], "identity": 0},
                "values": [-2, -1, 1, 2], "repeats": 2}
        with tempfile.TemporaryDirectory() as out:
            report_of(out, spec, lambda d, v, r: 0.25 if v == 0 else 0.1 + 0.05 * abs(v) + 0.01 * r,
                      lambda d, v, r: 100.0 + 20 * v, lambda d, v, r: False)
            self.assertEqual(sorted(os.listdir(os.path.join(out, "cells"))),
                             sorted("a__d__v%d__r%d" % (v, r) for v in (-2, -1, 0, 1, 2) for r in (1, 2)))
            self.assertEqual(json.load(open(os.path.join(out, "cells", "a__d__v0__r1", "fuzz.json")))["rules"], [])
            breaks = list(csv.DictReader(open(os.path.join(out, "breakpoints.csv"))))
            self.assertEqual({b["baseline"] for b in breaks}, {"0"})
            script, series, blocks = paper_series(out, "a")
            line = blocks[[i for i, s in enumerate(series) if "with lines" in s][0]]
            # mean ATE minus 0.25: |v| = 1: 0.15 + 0.015 - 0.25 = -0.085; |v| = 2: 0.2 + 0.015 - 0.25 = -0.035
            self.assertEqual([r[0] for r in line], [-2, -1, 0, 1, 2])
            for got, want in zip([r[1] for r in line], [-0.035, -0.085, 0, -0.085, -0.035]):
                self.assertAlmostEqual(got, want)
            self.assertIn("against the unperturbed runs (delta = 0)", script)
            self.assertIn("the unperturbed runs, delta = 0", open(os.path.join(out, "report.html")).read())


class MarkdownTable(unittest.TestCase):
    """markdown.py on a hand-written summary: values sorted, algorithms side by side in the summary's order,
    mm, failures."""

    def test_table(self):
        tmp = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, tmp)
        head = ("algorithm,dataset,perturbation,param,value,repeats,done,failures,failure,ate_rmse_mean,"
                "ate_rmse_std,rpe_rmse_mean,compute_mean_ms,quality_metric,quality_mean,wall_s_mean\n")
        rows = ["b,d,brightness,delta,10,2,2,1,partial,0.0125,0.0005,,20.04,mean_intensity,140.26,1\n",
                "a,d,brightness,delta,10,2,2,0,none,0.004,0,,30,mean_intensity,140.26,1\n",
                "a,d,brightness,delta,-5,2,2,2,total,,,,,mean_intensity,99.94,1\n",
                "a,other,brightness,delta,-5,2,2,0,none,1,0,,1,mean_intensity,1,1\n"]
        path = os.path.join(tmp, "summary.csv")
        write(path, head + "".join(rows))
        out = subprocess.run([sys.executable, os.path.join(SCRIPTS, "markdown.py"), path, "d"],
                             capture_output=True, text=True, check=True).stdout.splitlines()
        self.assertEqual(out, [
            "| brightness delta | mean_intensity | b ATE mm (std) | a ATE mm (std) | b compute ms | a compute ms |",
            "|---|---|---|---|---|---|",
            "| -5 | 99.9 | - | -, 2/2 failed | - | - |",
            "| 10 | 140.3 | 12.50 (0.50), 1/2 failed | 4.00 (0.00) | 20.0 | 30.0 |"])


if __name__ == "__main__":
    unittest.main()
