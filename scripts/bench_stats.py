"""Helpers of the bench scripts' Python parts (scripts/ is on PYTHONPATH: bench-common.sh)."""
import json
import os
import statistics
import subprocess
import time


def get(j, *path):
    """j[path[0]][path[1]]..., or None where a key is missing."""
    for p in path:
        if not isinstance(j, dict) or p not in j:
            return None
        j = j[p]
    return j


def spread(values):
    """Median, min, max and count of the values that are not None; None when there are none."""
    values = [v for v in values if v is not None]
    if not values:
        return None
    return {"median": statistics.median(values), "min": min(values), "max": max(values), "n": len(values)}


def load_json(folder, name):
    """The JSON file folder/name, or {} when it is missing or not JSON (a run that failed)."""
    try:
        with open(os.path.join(folder, name)) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def timed(cmd, cores=""):
    """Seconds that `cores cmd` takes; its output is discarded, a failure raises."""
    start = time.perf_counter()
    subprocess.run(f"{cores} {cmd}", shell=True, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start
