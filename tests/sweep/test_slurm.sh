#!/usr/bin/env bash
# The sweep as a Slurm job array on a real single-node cluster that this test starts under a private
# folder and always stops (tests/sweep/slurm-cluster.sh): data job, array of one task per cell, the
# report as a dependent job; then the same checks as the local run. Exit 77 (skipped) without Slurm.
set -eu
here=$(cd "$(dirname "$0")" && pwd) bin=${1:?bin dir}
for tool in slurmctld slurmd munged mungekey sbatch; do
    command -v "$tool" >/dev/null || { echo "no $tool: install slurm-wlm (make deps)"; exit 77; }
done
[ "$(id -u)" = 0 ] || { echo "the private cluster needs root"; exit 77; }
work=$(mktemp -d /tmp/sweep-slurm.XXXXXX)
chmod 755 "$work" # munged needs every folder above its socket open to all
trap '"$here/slurm-cluster.sh" stop "$work/cluster"; rm -rf "$work"' EXIT
trap 'exit 1' INT TERM # the EXIT trap stops the cluster then too
"$here/slurm-cluster.sh" start "$work/cluster"
export SLURM_CONF=$work/cluster/slurm.conf
read -r data array report < <(BIN=$bin "$here/../../scripts/sweep/slurm-submit.sh" "$here/offset.json" "$work/out")
state() { scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -1 | cut -d= -f2; }
for i in $(seq 600); do
    s=$(state "$report")
    case $s in COMPLETED | FAILED | CANCELLED | TIMEOUT | NODE_FAIL | OUT_OF_MEMORY) break ;; esac
    sleep 0.5
done
[ "$s" = COMPLETED ] || { echo "report job $report: $s"; tail -n 20 "$work"/out/slurm/*.log; exit 1; }
n=$(ls "$work/out/slurm" | grep -c "^cell-${array}_")
[ "$n" = 8 ] || { echo "$n array task logs, expected 8"; exit 1; }
python3 "$here/check_offset.py" "$work/out" "$here/offset.json"
# Every row names the array task that ran it.
python3 - "$work/out/results.csv" "$array" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
tasks = sorted(int(r["slurm_job"].split("_")[1]) for r in rows if r["slurm_job"].startswith(sys.argv[2] + "_"))
assert tasks == list(range(1, len(rows) + 1)), tasks
PY
echo "slurm: data job $data, array $array (8 tasks), report job $report"
