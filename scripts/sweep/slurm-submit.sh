#!/usr/bin/env bash
# slurm-submit.sh SWEEP.json OUT [sbatch options...]: the sweep as Slurm jobs (docs/sweeps.md):
#   1. a job that converts the datasets once into OUT/data/,
#   2. a job array after it (afterok), task i = cell i (make -f scripts/sweep.mk task TASK=i),
#   3. the aggregation and report after the array (afterany: a cell killed by Slurm is a "missing" row).
# OUT must be a folder every node sees (a shared file system). Extra arguments go to every sbatch
# (e.g. --partition=..., --time=..., --cpus-per-task=...). SWEEP_MAX_PARALLEL=M throttles the array (%M).
# Prints the three job ids: data, array, report. BUILD or BIN name where the tools are, as for Make.
set -eu
sweep=${1:?usage: slurm-submit.sh SWEEP.json OUT [sbatch options...]} out=${2:?OUT}
shift 2
root=$(cd "$(dirname "$0")/../.." && pwd)
mk=$root/scripts/sweep.mk
bin=${BIN:-$root/${BUILD:-build}/bin}
sweep=$(cd "$(dirname "$sweep")" && pwd)/$(basename "$sweep")
mkdir -p "$out/slurm"
out=$(cd "$out" && pwd)
make -s -f "$mk" SWEEP="$sweep" OUT="$out" BIN="$bin" plan >/dev/null
n=$(sed -n 's/^SWEEP_NCELLS := //p' "$out/plan.mk")
args=(-f "$mk" SWEEP="$sweep" OUT="$out" BIN="$bin")
submit() { sbatch --parsable --chdir="$root" "$@" | cut -d';' -f1; }
data=$(submit --job-name=sweep-data --output="$out/slurm/data-%j.log" "$@" --wrap="make ${args[*]} datasets")
array=$(submit --job-name=sweep-cells --array="1-$n${SWEEP_MAX_PARALLEL:+%$SWEEP_MAX_PARALLEL}" \
    --dependency="afterok:$data" --output="$out/slurm/cell-%A_%a.log" "$@" \
    --wrap="make ${args[*]} task TASK=\$SLURM_ARRAY_TASK_ID")
report=$(submit --job-name=sweep-report --dependency="afterany:$array" --output="$out/slurm/report-%j.log" "$@" \
    --wrap="make ${args[*]} collect")
echo "$data $array $report"
