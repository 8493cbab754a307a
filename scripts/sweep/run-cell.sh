#!/usr/bin/env bash
# run-cell.sh CELL_DIR DATA.slf: runs one cell's pipeline and records what happened.
#   stage input:  slam-fuzz -c fuzz.json -i DATA | slam-run ALGO ARGS | slam-eval --json CRITERIA
#   stage output: slam-run ALGO ARGS -i DATA -o run.slf; slam-fuzz -c fuzz.json -i run.slf | slam-eval ...
# The perturbed stream only ever flows through the pipe (stage output keeps the unperturbed run output
# until the cell ends, then deletes it). Writes eval.json, fuzz.err, run.err, eval.err and, last, `done`
# (key=value lines: exit codes, wall time, host): a failing pipeline is a result, never an error of this
# script. The tools and their flags come from the environment that scripts/sweep.mk exports.
# A cell that another sweep on the same OUT is running (it holds CELL_DIR/.lock) is refused: exit 75.
# A cell is recorded only from one whole attempt: when a tool was killed from outside (SIGKILL, SIGTERM,
# SIGINT, SIGHUP) the cell is left without `done` (exit 75), and when its folder has no room for its
# results (a tool says ENOSPC/EDQUOT, or under 64 KiB are free after a failure) it is reported and left
# without `done` too (exit 74); either way the next run of the sweep runs it again. Leftovers of a killed
# attempt (hidden .NAME.tmp-PID-RANDOM temporaries, done.tmp) are removed first.
set -u
cell=$1 data=$2
: "${SWEEP_FUZZ:?}" "${SWEEP_RUN:?}" "${SWEEP_EVAL:?}"
read -r -a fuzz_cmd <<<"$SWEEP_FUZZ"
read -r -a run_cmd <<<"$SWEEP_RUN"
read -r -a eval_cmd <<<"$SWEEP_EVAL"
read -r -a eval_args <<<"${SWEEP_EVAL_ARGS:-}"
read -r -a fuzz_config <<<"${SWEEP_FUZZ_CONFIG_FLAG:--c}"
read -r -a in_flag <<<"${SWEEP_INPUT_FLAG:--i}"
read -r -a out_flag <<<"${SWEEP_OUTPUT_FLAG:--o}"

# This script's own steps are killed too (a sweep's process group, or one process: a command
# substitution's subshell, flock, rm): such a step must never let a partial attempt be recorded, so the
# steps that can run in-shell are builtins ($SRANDOM, $EPOCHREALTIME, $HOSTNAME, parameter expansion) and
# every external one is checked: killed by a signal = a killed attempt (exit 75).
cell=${cell%/}
id=${cell##*/}
out=${cell%/*} && out=${out%/*} # CELL_DIR is OUT/cells/ID
not_recorded() { # not_recorded CODE WHY: the cell stays without `done`, and says why
    rm -f "$cell/done.tmp" "$cell/eval.json" "$cell/run.slf"
    echo "sweep: error: cell $id was not recorded: $2; it runs again when the sweep is run again" >&2
    echo "$id ${attempt:-} $2" >>"$out/not-recorded.log" 2>/dev/null
    exit "$1"
}
own() { # own CMD...: one of this script's external steps; killed by a signal = a killed attempt
    "$@"
    local rc=$?
    [ "$rc" -ge 128 ] && not_recorded 75 "its step '$1' was killed by signal $((rc - 128))"
    return "$rc"
}
now_us() { # now_us VAR: microseconds since the epoch
    local t=${EPOCHREALTIME:-}
    [ -n "$t" ] || t=$(own date +%s%6N) || not_recorded 75 "cannot read the clock"
    printf -v "$1" '%s' "${t//[!0-9]/}"
}
exec 9>"$cell/.lock"
flock -n -E 75 9
case $? in
0) ;;
75)
    echo "sweep: error: cell $id is being run by another sweep on $out ($cell/.lock)" >&2
    exit 75
    ;;
129 | 130 | 137 | 143) not_recorded 75 "its step 'flock' was killed" ;;
*) echo "sweep: warning: cannot lock $cell/.lock (file system without locks?); running unlocked" >&2 ;;
esac
algo='' stage=''
. "$cell/cell.env" # algo=..., stage=... (written by expand.py)
mapfile -t args <"$cell/args"
own rm -f "$cell/done" "$cell/done.tmp" "$cell/eval.json" "$cell/run.slf" "$cell"/.*.tmp-* ||
    not_recorded 75 "cannot remove the files of an earlier attempt in $cell"
if [ -n "${SRANDOM:-}" ]; then
    printf -v attempt '%08x%08x' "$SRANDOM" "$SRANDOM"
else
    attempt=$(own od -An -N8 -tx8 /dev/urandom) || not_recorded 75 "cannot read /dev/urandom"
    attempt=${attempt//[!0-9a-f]/}
fi
[ ${#attempt} = 16 ] || not_recorded 75 "no attempt id ('$attempt')"
echo "$id $attempt" >>"$out/ran.log" || not_recorded 74 "cannot append to $out/ran.log"
now_us start
fuzz_rc=0 run_rc=0 eval_rc=0
if [ "$stage" = output ]; then
    "${run_cmd[@]}" "$algo" "${args[@]}" "${in_flag[@]}" "$data" "${out_flag[@]}" "$cell/run.slf" 2>"$cell/run.err"
    run_rc=$?
    "${fuzz_cmd[@]}" "${fuzz_config[@]}" "$cell/fuzz.json" "${in_flag[@]}" "$cell/run.slf" 2>"$cell/fuzz.err" |
        "${eval_cmd[@]}" "${eval_args[@]}" >"$cell/eval.json" 2>"$cell/eval.err"
    codes=("${PIPESTATUS[@]}")
    fuzz_rc=${codes[0]} eval_rc=${codes[1]}
    rm -f "$cell/run.slf"
else
    "${fuzz_cmd[@]}" "${fuzz_config[@]}" "$cell/fuzz.json" "${in_flag[@]}" "$data" 2>"$cell/fuzz.err" |
        "${run_cmd[@]}" "$algo" "${args[@]}" 2>"$cell/run.err" |
        "${eval_cmd[@]}" "${eval_args[@]}" >"$cell/eval.json" 2>"$cell/eval.err"
    codes=("${PIPESTATUS[@]}")
    fuzz_rc=${codes[0]} run_rc=${codes[1]} eval_rc=${codes[2]}
fi
now_us end

for tool_rc in "fuzz $fuzz_rc" "run $run_rc" "eval $eval_rc"; do
    set -- $tool_rc
    case $2 in
    129 | 130 | 137 | 143) not_recorded 75 "slam-$1 was killed by signal $(($2 - 128)) (SIG$(kill -l "$2"))" ;;
    esac
done
for err in "$cell"/*.err; do
    own grep -q -E 'No space left on device|Disk quota exceeded' "$err" &&
        not_recorded 74 "no space left in $cell (${err##*/}: $(grep -h -m1 -E 'No space left|Disk quota' "$err"))"
done
if [ "$fuzz_rc$run_rc$eval_rc" != 000 ]; then
    df_out=$(own df -P -B1 "$cell" 2>/dev/null) || df_out=''
    { read -r _ && read -r _ _ _ free _; } <<<"$df_out" || free=''
    [[ $free =~ ^[0-9]+$ ]] && [ "$free" -lt 65536 ] &&
        not_recorded 74 "no space left in $cell ($free bytes free after a failed pipeline)"
fi
wall_us=$((end - start))
{
    echo "fuzz_rc=$fuzz_rc"
    echo "run_rc=$run_rc"
    echo "eval_rc=$eval_rc"
    printf 'wall_s=%d.%03d\n' $((wall_us / 1000000)) $((wall_us % 1000000 / 1000))
    echo "host=$HOSTNAME"
    echo "slurm_job=${SLURM_ARRAY_JOB_ID:-}${SLURM_ARRAY_TASK_ID:+_$SLURM_ARRAY_TASK_ID}"
    echo "attempt=$attempt"
} >"$cell/done.tmp" || not_recorded 74 "cannot write $cell/done.tmp (no space left?)"
own sync "$cell/done.tmp" || not_recorded 74 "cannot sync $cell/done.tmp (no space left?)"
own mv "$cell/done.tmp" "$cell/done" || not_recorded 74 "cannot rename $cell/done.tmp to done"
