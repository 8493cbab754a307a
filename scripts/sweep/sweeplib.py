"""Sweep descriptions (docs/sweeps.md): loading, validation and expansion into cells.

A cell is one pipeline: one algorithm on one dataset with the perturbation at one value, one repeat.
Repeat r of every value uses seed = seed + r, so the random windows of repeat r are the same at every
value (paired curves) and differ between repeats; nothing else differs between repeats.
"""
import json
import os
import re


class SweepError(Exception):
    pass


def _values(spec):
    v = spec.get("values")
    if isinstance(v, list) and v and all(isinstance(x, (int, float)) for x in v):
        return list(v)
    if isinstance(v, dict) and set(v) == {"from", "to", "step"}:
        start, stop, step = v["from"], v["to"], v["step"]
        if step <= 0 or stop < start:
            raise SweepError("values: need step > 0 and to >= from")
        out, k = [], 0
        while start + k * step <= stop + 1e-9 * abs(step):
            x = start + k * step
            out.append(int(round(x)) if float(x).is_integer() else x)
            k += 1
        return out
    raise SweepError('values: expected a list of numbers or {"from": a, "to": b, "step": s}')


def _name_ok(name, what):
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9_.+-]*", name) or "__" in name:
        raise SweepError(f"{what} {name!r}: use letters, digits and _ . + - only (no __)")
    return name


def load(path):
    """Reads and checks a sweep description; returns it with defaults filled in."""
    try:
        with open(path) as f:
            spec = json.load(f)
    except (OSError, ValueError) as e:
        raise SweepError(f"{path}: {e}")
    if not isinstance(spec, dict):
        raise SweepError(f"{path}: expected a JSON object")
    allowed = {"name", "needs", "datasets", "algorithms", "perturbation", "values", "repeats", "seed",
               "failure", "eval_args", "comment"}
    for key in spec:
        if key not in allowed:
            raise SweepError(f"{path}: unknown key {key!r} (allowed: {', '.join(sorted(allowed))})")
    for key in ("datasets", "algorithms", "perturbation", "values"):
        if key not in spec:
            raise SweepError(f"{path}: missing {key!r}")
    spec.setdefault("name", os.path.splitext(os.path.basename(path))[0])
    spec["values"] = _values(spec)
    spec.setdefault("repeats", 5)
    spec.setdefault("seed", 1)
    spec.setdefault("failure", {})
    spec.setdefault("eval_args", [])
    if not isinstance(spec["repeats"], int) or spec["repeats"] < 1:
        raise SweepError("repeats: expected an integer >= 1")

    datasets = spec["datasets"]
    if not isinstance(datasets, dict) or not datasets:
        raise SweepError('datasets: expected {"name": {"convert": "command"}, ...}')
    for name, d in datasets.items():
        _name_ok(name, "dataset")
        if not isinstance(d, dict) or not isinstance(d.get("convert"), str):
            raise SweepError(f'datasets.{name}: needs "convert": a command writing the stream to stdout')

    algos = []
    for a in spec["algorithms"]:
        a = {"name": a} if isinstance(a, str) else dict(a)
        _name_ok(a.get("label", a.get("name")), "algorithm")
        a.setdefault("label", a["name"])
        a.setdefault("args", [])
        algos.append(a)
    if not algos:
        raise SweepError("algorithms: name at least one")
    spec["algorithms"] = algos

    p = spec["perturbation"]
    for key in ("kind", "param"):
        if not isinstance(p.get(key), str):
            raise SweepError(f"perturbation.{key}: expected a string")
    if not p.get("sensors") and not p.get("kinds"):
        raise SweepError('perturbation: name the target "sensors" (names) or "kinds" (camera, lidar, ...)')
    p.setdefault("stage", "input")
    if p["stage"] not in ("input", "output"):
        raise SweepError('perturbation.stage: "input" (before slam-run) or "output" (after it)')
    p.setdefault("windows", {"duration_s": 1, "fraction": 0.1})
    p.setdefault("fixed", {})
    identity = p.get("identity")
    if identity is not None:
        if isinstance(identity, bool) or not isinstance(identity, (int, float)):
            raise SweepError("perturbation.identity: expected a number (the value that means unperturbed)")
        if identity not in spec["values"]:
            # The unperturbed runs are the baseline of the breakpoints and of the paper's plot: a grid
            # without the identity (the paper's -255..245 step 25) gets it as one more value.
            spec["values"] = sorted(spec["values"] + [identity])

    f = spec["failure"]
    for key in f:
        if key not in ("ape", "rpe", "stuck", "time"):
            raise SweepError(f"failure.{key}: unknown criterion (ape, rpe, stuck, time)")
    return spec


def value_label(v):
    return ("%g" % v).replace("+", "")


def cell_id(algo, dataset, value, repeat):
    return f"{algo['label']}__{dataset}__v{value_label(value)}__r{repeat}"


def fuzz_config(spec, value, seed):
    """The slam-fuzz config of one cell (schema slamfuse.fuzz/1, docs/fuzz-config.md)."""
    p = spec["perturbation"]
    rules = []
    if p.get("identity") is None or value != p["identity"]:
        rule = {"name": "sweep"}
        if p.get("sensors"):
            rule["sensors"] = p["sensors"]
        if p.get("kinds"):
            rule["kinds"] = p["kinds"]
        if p["windows"]:
            rule["frames"] = {"random_windows": p["windows"]}
        perturb = {"kind": p["kind"], p["param"]: value}
        perturb.update(p["fixed"])
        rule["perturb"] = [perturb]
        rules.append(rule)
    return {"schema": "slamfuse.fuzz/1", "seed": seed, "rules": rules}


def cells(spec):
    """Every cell in a fixed order (algorithm, dataset, value, repeat)."""
    out = []
    for a in spec["algorithms"]:
        for d in spec["datasets"]:
            for v in spec["values"]:
                for r in range(1, spec["repeats"] + 1):
                    seed = spec["seed"] + r
                    out.append({"id": cell_id(a, d, v, r), "algorithm": a["label"], "algorithm_name": a["name"],
                                "algorithm_args": a["args"], "dataset": d, "perturbation": spec["perturbation"]["kind"],
                                "param": spec["perturbation"]["param"], "value": v, "repeat": r, "seed": seed,
                                "stage": spec["perturbation"]["stage"], "fuzz": fuzz_config(spec, v, seed)})
    return out
