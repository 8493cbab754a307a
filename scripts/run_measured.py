#!/usr/bin/env python3
"""Runs one command with stdin/stdout redirected and prints what it cost: "wall_ns cpu_ns relay_cpu_ns".

cpu_ns is the user + system time of the command and every descendant it waited for (os.wait4's rusage:
slam-run, an adapter, a docker exec client). relay_cpu_ns is the CPU the docker daemons spent meanwhile
(dockerd, containerd and the container shims relay a `docker exec` session's pipes, outside the command's
own process tree): the growth of their /proc/PID/stat utime + stime over the run, process by process.
OUTPUT "|FILE" sends the command's stdout into a pipe read by a separate process (`cat > FILE`), as the
next stage of a pipeline would read it; wall_ns still ends when the command ends (the reader's CPU is not
counted: it is the next stage's).
Usage: run_measured.py INPUT OUTPUT COMMAND [ARGS...]
"""
import os
import sys
import time

RELAYS = {"dockerd", "containerd", "containerd-shim", "containerd-shim-runc-v2", "runc", "docker-proxy"}
TICK_NS = 1e9 / os.sysconf("SC_CLK_TCK")


def relay_cpu_ns():
    """CPU time (ns) of each docker relay process now, by pid."""
    cpu = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
        except OSError:
            continue  # the process ended meanwhile
        comm = stat[stat.index("(") + 1 : stat.rindex(")")]
        if comm in RELAYS:
            fields = stat[stat.rindex(")") + 2 :].split()
            cpu[pid] = (int(fields[11]) + int(fields[12])) * TICK_NS  # utime, stime (fields 14, 15 of stat)
    return cpu


def relay_growth(before, after):
    """What the relays spent between two snapshots: a process that ended meanwhile is not counted (its
    last figures are gone), a new one counts in full."""
    return sum(t - before.get(pid, 0) for pid, t in after.items())


def main():
    if len(sys.argv) < 4:
        sys.exit("usage: run_measured.py INPUT OUTPUT COMMAND [ARGS...]")
    source, target, command = sys.argv[1], sys.argv[2], sys.argv[3:]
    reader = None
    if target.startswith("|"):
        read_end, write_end = os.pipe()
        reader = os.fork()
        if reader == 0:
            os.close(write_end)
            os.dup2(read_end, 0)
            os.dup2(os.open(target[1:], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644), 1)
            os.execvp("cat", ["cat"])
        os.close(read_end)
    relay0 = relay_cpu_ns()
    t0 = time.monotonic_ns()
    pid = os.fork()
    if pid == 0:
        os.dup2(os.open(source, os.O_RDONLY), 0)
        if reader is None:
            os.dup2(os.open(target, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644), 1)
        else:
            os.dup2(write_end, 1)
        os.execvp(command[0], command)
    if reader is not None:
        os.close(write_end)
    _, status, usage = os.wait4(pid, 0)
    wall = time.monotonic_ns() - t0
    if reader is not None and os.waitstatus_to_exitcode(os.waitpid(reader, 0)[1]) != 0:
        sys.exit("run_measured.py: the output's reader (cat) failed")
    relay = relay_growth(relay0, relay_cpu_ns())
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"run_measured.py: {command[0]} failed ({os.waitstatus_to_exitcode(status)})")
    cpu = (usage.ru_utime + usage.ru_stime) * 1e9
    print(int(wall), int(cpu), int(relay))


if __name__ == "__main__":
    main()
