#!/usr/bin/env bash
# A throw-away one-node Slurm cluster for tests, entirely under one directory.
#
#   tools/slurm/local_cluster.sh start  DIR   start slurmctld + slurmd; print "export SLURM_CONF=..."
#   tools/slurm/local_cluster.sh stop   DIR   cancel jobs, stop both daemons, leave nothing running
#   tools/slurm/local_cluster.sh status DIR   say what runs; exit 0 when both daemons run
#
# Usage:  eval "$(tools/slurm/local_cluster.sh start /tmp/c1)"; sbatch ...; tools/slurm/local_cluster.sh stop /tmp/c1
#
# DIR holds everything: etc/slurm.conf, etc/mpi.conf, state/ (StateSaveLocation), spool/
# (SlurmdSpoolDir), tmp/ (the pmix plugin's directories), log/slurmctld.log, log/slurmd.log,
# run/*.pid. Nothing outside DIR is written and no system
# service is used: no munge (AuthType=auth/none, CredType=cred/none), no systemd, no cgroups
# (ProctrackType=proctrack/linuxproc, TaskPlugin=task/none), no accounting database.
# The node has the machine's real CPU topology (from `slurmd -C`); JobRequeue=1, KillWait=5,
# MpiDefault=pmix when the pmix MPI plugin is installed (else none), and
# AuthInfo=cred_expire=LOCAL_CLUSTER_CRED_EXPIRE (default 10 s; Slurm's default 120 s), which
# is also how long a requeued job stays pending (Reason=BeginTime) before it can run again.
#
# Ports: SlurmctldPort and SlurmdPort are two free TCP ports picked at random in 20000-39999
# on every start (checked against the listening sockets in /proc/net/tcp{,6}), so a cluster
# already running on this machine (the default 6817/6818, or another DIR) is not disturbed.
#
# `start` always gives a fresh cluster: it first stops whatever an earlier start in the same DIR
# left running (or removes its stale pid files if it was killed), and starts slurmctld with -c
# (no saved jobs). It waits at most LOCAL_CLUSTER_TIMEOUT seconds (default 30) for `sinfo` to
# show the node idle and fails with the tail of both logs otherwise.
# Only stdout carries the export line; progress and errors go to stderr.
# Must run as the user the jobs run as (SlurmUser = SlurmdUser = the caller; root here).
set -euo pipefail

usage() {
    echo "usage: $0 start|stop|status DIR" >&2
    exit 2
}
[[ $# -eq 2 ]] || usage
cmd=$1
mkdir -p "$2"
DIR=$(cd "$2" && pwd)
CONF=$DIR/etc/slurm.conf
export SLURM_CONF=$CONF # every client command below talks to this cluster only
TIMEOUT=${LOCAL_CLUSTER_TIMEOUT:-30}
export PATH=$PATH:/usr/sbin # slurmctld, slurmd
CRED_EXPIRE=${LOCAL_CLUSTER_CRED_EXPIRE:-10}

say() { echo "local_cluster: $*" >&2; }
die() {
    say "$*"
    exit 1
}

# pid from a pid file when that process is alive and is the named daemon; empty otherwise.
live_pid() {
    local file=$DIR/run/$1.pid pid
    [[ -s $file ]] || return 0
    pid=$(<"$file")
    [[ $pid =~ ^[0-9]+$ ]] || return 0
    if [[ -r /proc/$pid/cmdline ]] && tr '\0' ' ' <"/proc/$pid/cmdline" | grep -q "$1"; then
        echo "$pid"
    fi
}

# Processes started by this cluster's slurmd: the slurmstepd daemons, recognised by their
# working directory or an open file inside DIR (they inherit slurmd's cwd, DIR/log, and its log
# file; they overwrite their environment with their process title, so no marker survives
# there), and all their descendants (job tasks). They can outlive a slurmd that was killed.
# The list is taken before anything is killed, so tasks are found while still children of their
# slurmstepd.
uses_dir() {
    local link
    for link in "$1"/cwd "$1"/fd/*; do
        [[ $(readlink "$link" 2>/dev/null) == "$DIR"/* ]] && return 0
    done
    return 1
}
cluster_pids() {
    local p roots="" all
    for p in /proc/[0-9]*; do
        if [[ $(cat "$p/comm" 2>/dev/null) == slurmstepd ]] && uses_dir "$p"; then
            roots+=" ${p#/proc/}"
        fi
    done
    [[ -n $roots ]] || return 0
    # pid ppid of every process; walk down from the roots.
    local stat
    all=$(for p in /proc/[0-9]*; do
        stat=$(cat "$p/stat" 2>/dev/null) || continue
        stat=${stat##*) } # after "pid (comm) ": "state ppid ..."
        echo "${p#/proc/} $(cut -d' ' -f2 <<<"$stat")"
    done)
    awk -v roots="$roots" '
        { parent[$1] = $2 }
        END {
            n = split(roots, r, " "); for (i = 1; i <= n; i++) keep[r[i]] = 1
            do { added = 0; for (p in parent) if (!(p in keep) && (parent[p] in keep)) { keep[p] = 1; added = 1 } } while (added)
            for (p in keep) print p
        }' <<<"$all"
}

log_tails() {
    local f
    for f in "$DIR"/log/slurmctld.log "$DIR"/log/slurmd.log; do
        [[ -f $f ]] || continue
        echo "---- last lines of $f" >&2
        tail -n 15 "$f" >&2
    done
}

# Wait until no pid in "$@" is alive (at most $1 tenths of a second); 0 when all are gone.
wait_gone() {
    local tenths=$1 pid alive
    shift
    while ((tenths-- > 0)); do
        alive=0
        for pid in "$@"; do
            if kill -0 "$pid" 2>/dev/null && ! grep -q '^State:.*Z' "/proc/$pid/status" 2>/dev/null; then alive=1; fi
        done
        ((alive)) || return 0
        sleep 0.1
    done
    return 1
}

stop_cluster() {
    local ctld slurmd daemons=() rest=() pid
    ctld=$(live_pid slurmctld)
    slurmd=$(live_pid slurmd)
    [[ -z $slurmd ]] || daemons+=("$slurmd")
    [[ -z $ctld ]] || daemons+=("$ctld")
    # Cancel jobs while the controller still runs, so their steps are ended the normal way.
    if [[ -n $ctld ]] && timeout 10 squeue -h -o %i 2>/dev/null | grep -q .; then
        timeout 10 scancel --full --user="$(id -un)" 2>/dev/null || true
        for _ in $(seq 50); do
            timeout 5 squeue -h -o %i 2>/dev/null | grep -q . || break
            sleep 0.2
        done
    fi
    for pid in "${daemons[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
    if ! wait_gone 100 "${daemons[@]}"; then
        say "daemons did not stop within 10 s of SIGTERM: SIGKILL"
        for pid in "${daemons[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
        wait_gone 20 "${daemons[@]}" || true
    fi
    # Leftovers of a cluster whose slurmd died (slurmstepd, tasks): end them one by one.
    mapfile -t rest < <(cluster_pids)
    if ((${#rest[@]})); then
        say "ending leftover job processes: ${rest[*]}"
        for pid in "${rest[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
        wait_gone 30 "${rest[@]}" || for pid in "${rest[@]}"; do kill -KILL "$pid" 2>/dev/null || true; done
    fi
    rm -f "$DIR"/run/slurmctld.pid "$DIR"/run/slurmd.pid
}

# True when TCP port $1 is listened on (IPv4 or IPv6); /proc/net/tcp has ports in hex.
port_busy() {
    local hex
    hex=$(printf ':%04X' "$1")
    cat /proc/net/tcp /proc/net/tcp6 2>/dev/null | awk -v h="$hex" '$4 == "0A" && substr($2, length($2) - 4) == h { f = 1 } END { exit !f }'
}

# Two distinct free ports.
pick_ports() {
    local a b tries=0
    while ((tries++ < 200)); do
        a=$((20000 + RANDOM % 20000))
        b=$((a + 1))
        if ! port_busy "$a" && ! port_busy "$b"; then
            echo "$a $b"
            return 0
        fi
    done
    die "no free TCP port pair found in 20000-39999"
}

write_conf() {
    local ctld_port=$1 slurmd_port=$2 host user node mpi=none plugdir
    host=$(hostname -s)
    user=$(id -un)
    # "NodeName=vm CPUs=2 Boards=1 SocketsPerBoard=1 CoresPerSocket=2 ThreadsPerCore=1 RealMemory=N"
    node=$(slurmd -C | head -n 1)
    [[ $node == NodeName=* ]] || die "slurmd -C printed no node line: $node"
    plugdir=$(dirname "$(dpkg -L slurm-wlm-basic-plugins 2>/dev/null | grep -m1 '/mpi_pmix.so$' || echo /nonexistent/x)")
    [[ -f $plugdir/mpi_pmix.so ]] && mpi=pmix
    : >"$DIR/etc/plugstack.conf" # no SPANK plugins (the system's plugstack.conf is not ours)
    # The pmix plugin makes /tmp/spmix_appdir_UID_JOB.STEP by default: job ids restart at 1 in
    # every new cluster, and a directory left by a killed step makes the next step with that
    # id fail to launch (srun: "task 0 launch failed", yet exit status 0).
    echo "PMIxCliTmpDirBase=$DIR/tmp" >"$DIR/etc/mpi.conf"
    cat >"$CONF" <<EOF
# Written by tools/slurm/local_cluster.sh start $DIR; rewritten on every start.
ClusterName=bolt$(printf '%s' "$DIR" | cksum | cut -c1-6)
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/none
CredType=cred/none
# A requeued job waits cred_expire + 1 s before it may start again (default 120 s: too long
# for tests); 10 s is still ample to launch a step on this machine.
AuthInfo=cred_expire=$CRED_EXPIRE
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MailProg=/bin/true
SwitchType=switch/none
PlugStackConfig=$DIR/etc/plugstack.conf
MpiDefault=$mpi
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Look at pending jobs every second (defaults: 60 s main loop, 30 s backfill), so a requeued
# job starts as soon as it is eligible.
SchedulerParameters=sched_interval=1,bf_interval=1
JobRequeue=1
KillWait=5
InactiveLimit=0
MinJobAge=600
ReturnToService=2
SlurmdTimeout=60
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/run/slurmctld.pid
SlurmdPidFile=$DIR/run/slurmd.pid
SlurmctldLogFile=$DIR/log/slurmctld.log
SlurmdLogFile=$DIR/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=local Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
}

start_cluster() {
    if ! command -v slurmctld >/dev/null || ! command -v slurmd >/dev/null; then
        die "slurmctld/slurmd not installed"
    fi
    stop_cluster # leftovers of an earlier start in this DIR, live or killed
    mkdir -p "$DIR"/etc "$DIR"/state "$DIR"/spool "$DIR"/log "$DIR"/run "$DIR"/tmp
    rm -rf "${DIR:?}"/state/* "${DIR:?}"/spool/* "${DIR:?}"/log/* "${DIR:?}"/tmp/*
    local ports node state
    read -r -a ports <<<"$(pick_ports)"
    write_conf "${ports[0]}" "${ports[1]}"
    node=$(hostname -s)
    say "starting in $DIR (slurmctld port ${ports[0]}, slurmd port ${ports[1]})"
    slurmctld -c -f "$CONF" || { log_tails; die "slurmctld did not start"; }
    slurmd -c -f "$CONF" -N "$node" || { log_tails; die "slurmd did not start"; }
    local deadline=$((SECONDS + TIMEOUT))
    while :; do
        state=$(timeout 5 sinfo -h -N -n "$node" -o %T 2>/dev/null || true)
        [[ $state == idle ]] && break
        if ((SECONDS >= deadline)); then
            log_tails
            stop_cluster
            die "node $node not idle after ${TIMEOUT} s (sinfo says '${state:-nothing}')"
        fi
        sleep 0.3
    done
    say "node $node idle: $(sinfo -h -N -o '%c CPUs, partition %P')"
    echo "export SLURM_CONF=$CONF"
}

status_cluster() {
    local ctld slurmd
    ctld=$(live_pid slurmctld)
    slurmd=$(live_pid slurmd)
    echo "slurmctld: ${ctld:+running, pid }${ctld:-not running}"
    echo "slurmd:    ${slurmd:+running, pid }${slurmd:-not running}"
    [[ -n $ctld && -n $slurmd ]] || return 1
    echo "export SLURM_CONF=$CONF"
    timeout 5 sinfo -N -l || true
}

case $cmd in
start) start_cluster ;;
stop)
    stop_cluster
    say "stopped ($DIR)"
    ;;
status) status_cluster ;;
*) usage ;;
esac
