#!/usr/bin/env bash
# slurm-cluster.sh start|stop D: a private single-node Slurm cluster (munge, slurmctld, slurmd) under
# folder D, for tests (../shared/DESIGN.md section 6). Runs as root; nothing outside D is touched.
# After start, clients need: export SLURM_CONF=D/slurm.conf
set -u
cmd=${1:?usage: slurm-cluster.sh start|stop D} D=$(mkdir -p "${2:?folder}" && cd "$2" && pwd)
export SLURM_CONF=$D/slurm.conf

start() {
    mkdir -p "$D/munge" "$D/state" "$D/spool" "$D/log"
    chmod 755 "$D" "$D/munge" # munged wants its socket's folders open to all (execute permission)
    mungekey --create --keyfile="$D/munge/munge.key" --force || return 1
    munged -F --socket="$D/munge/munge.socket.2" --key-file="$D/munge/munge.key" \
        --log-file="$D/log/munged.log" --pid-file="$D/munge/munged.pid" --seed-file="$D/munge/seed" \
        >"$D/log/munged.out" 2>&1 &
    echo $! >"$D/munged.pid"
    local node mem
    node=$(slurmd -C | head -1 | sed 's/ *RealMemory=[0-9]*//')
    mem=$(free -m | awk '/^Mem:/ { print int($2 * 0.9) }')
    cat >"$SLURM_CONF" <<EOF
ClusterName=sweeptest
SlurmctldHost=$(hostname -s)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$D/munge/munge.socket.2
SlurmUser=root
SlurmctldPort=$((20000 + RANDOM % 20000))
SlurmdPort=$((40000 + RANDOM % 20000))
StateSaveLocation=$D/state
SlurmdSpoolDir=$D/spool
SlurmctldPidFile=$D/slurmctld.pid.slurm
SlurmdPidFile=$D/slurmd.pid.slurm
SlurmctldLogFile=$D/log/slurmctld.log
SlurmdLogFile=$D/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
SchedulerParameters=batch_sched_delay=0
DependencyParameters=kill_invalid_depend
$node RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=FORCE:5
EOF
    for i in $(seq 100); do
        [ -S "$D/munge/munge.socket.2" ] && break
        kill -0 "$(cat "$D/munged.pid")" 2>/dev/null || { echo "slurm-cluster: munged failed:" >&2; cat "$D/log/munged.out" >&2; return 1; }
        sleep 0.1
    done
    slurmctld -D -f "$SLURM_CONF" >"$D/log/slurmctld.out" 2>&1 &
    echo $! >"$D/slurmctld.pid"
    slurmd -D -f "$SLURM_CONF" >"$D/log/slurmd.out" 2>&1 &
    echo $! >"$D/slurmd.pid"
    for i in $(seq 300); do
        [ "$(timeout 5 sinfo -h -o %T 2>/dev/null)" = idle ] && return 0
        sleep 0.2
    done
    echo "slurm-cluster: the node did not become idle within a minute; the logs' ends:" >&2
    tail -n 5 "$D"/log/* >&2
    return 1
}

stop() {
    if [ -f "$D/slurmctld.pid" ]; then
        timeout 5 scancel --user=root 2>/dev/null
        for i in $(seq 50); do [ -z "$(timeout 2 squeue -h 2>&1)" ] && break; sleep 0.2; done
    fi
    for daemon in slurmd slurmctld munged; do
        [ -f "$D/$daemon.pid" ] || continue
        pid=$(cat "$D/$daemon.pid")
        kill "$pid" 2>/dev/null
        for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null
        rm -f "$D/$daemon.pid"
    done
    return 0
}

case $cmd in
start) start ;;
stop) stop ;;
*) echo "usage: slurm-cluster.sh start|stop D" >&2; exit 2 ;;
esac
