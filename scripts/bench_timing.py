"""Shared by the bench scripts: the wall time of one shell command, pinned by the `cores` prefix."""
import subprocess
import time


def timed(cmd, cores=""):
    """Seconds that `cores cmd` takes; its output is discarded, a failure raises."""
    start = time.perf_counter()
    subprocess.run(f"{cores} {cmd}", shell=True, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start
