#!/usr/bin/env bash
# tools/slurm/bolt-build.sbatch with the real bolt on a throw-away one-node Slurm cluster
# (tools/slurm/local_cluster.sh, in a temp directory; issue 15): a 2-rank build of a small arm
# job (robots/arm6) is pre-empted mid-build by `scontrol requeue`, then has one worker rank
# killed with kill -9, and must end COMPLETED under one job id after both requeues, with the
# content hash of an uninterrupted one-process build. For the killed rank: the job step ends,
# rank 0 has written a checkpoint within 60 s of the kill, and the template requeued the job.
#   bash tests/integration/slurm.sh BOLT SOURCE_DIR
# Exit 0 passed, 1 failed, 77 skipped (Slurm not installed; with CI=true that is a failure).
set -euo pipefail
BOLT=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SRC=$(cd "$2" && pwd)
CLUSTER=$SRC/tools/slurm/local_cluster.sh
TEMPLATE=$SRC/tools/slurm/bolt-build.sbatch

for cmd in slurmctld slurmd sbatch srun scontrol squeue; do
    if ! command -v "$cmd" >/dev/null 2>&1 && [[ ! -x /usr/sbin/$cmd ]]; then
        if [[ ${CI:-} == true ]]; then
            echo "FAIL: $cmd is not installed (CI=true: the Slurm test must run)"
            exit 1
        fi
        echo "SKIP: $cmd is not installed (apt-get install slurmctld slurmd slurm-client)"
        exit 77
    fi
done
export PATH=$PATH:/usr/sbin
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

T=$(mktemp -d)
job_id=""
status=1
show_logs() {
    echo "---- job log ${job_id:+(job $job_id)}"
    cat "$T"/work/bolt-build-*.log 2>/dev/null | tail -n 60 || echo "(none)"
    [[ -z $job_id ]] || scontrol show job "$job_id" 2>/dev/null | sed 's/^/    /' || true
    for f in "$T"/cluster/log/slurmctld.log "$T"/cluster/log/slurmd.log; do
        [[ -f $f ]] || continue
        echo "---- last lines of $f"
        tail -n 20 "$f"
    done
}
cleanup() {
    trap '' PIPE
    "$CLUSTER" stop "$T/cluster" >/dev/null 2>&1 || true
    ((status == 0)) || show_logs
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP

fail() {
    echo "FAIL: $*"
    exit 1
}
checks=0
check() { # check DESCRIPTION COMMAND...
    local what=$1
    shift
    "$@" || fail "$what"
    checks=$((checks + 1))
}
SECONDS=0
wait_until() { # wait_until LIMIT_SECONDS DESCRIPTION COMMAND...: poll every 0.2 s
    local limit=$1 what=$2 end=$((SECONDS + $1))
    shift 2
    until "$@"; do
        ((SECONDS < end)) || fail "not within ${limit} s: $what"
        sleep 0.2
    done
}

mkdir -p "$T/work" "$T/ref"
source "$SRC/tests/integration/lib.sh"
{
    arm6_job slurm-arm
    cat <<EOF
budget:
  max_samples: 150000
checkpoint:
  interval: 1
  max_overhead: 1
parallel:
  threads: 1
seed: 11
EOF
} >"$T/work/job.yaml"
OUT=$T/work/roadmap.h5

"$BOLT" build "$T/work/job.yaml" --out "$T/ref/ref.h5" --progress none >/dev/null 2>"$T/ref/err" ||
    fail "the one-process build: $(cat "$T/ref/err")"
ref_hash=$(hash_of "$T/ref/ref.h5")
[[ -n $ref_hash ]] || fail "no reference hash"
echo "reference build: ${SECONDS} s, hash $ref_hash"

eval "$("$CLUSTER" start "$T/cluster")" # exports SLURM_CONF
cd "$T/work"
job_id=$(sbatch --parsable --ntasks=2 --export="ALL,BOLT=$BOLT,JOB=$T/work/job.yaml,OUT=$OUT" "$TEMPLATE")
submitted=$SECONDS
LOG=$T/work/bolt-build-$job_id.log
state() { squeue -h -j "$job_id" -o %T 2>/dev/null || true; }
log_has() { grep -qF -- "$1" "$LOG" 2>/dev/null; }
progress() { # tiles done + samples of the checkpoint in OUT
    "$BOLT" status "$OUT" --json 2>/dev/null | /usr/bin/python3 -c \
        'import json,sys; j=json.load(sys.stdin); print(j.get("tiles_done",0)+j.get("samples",0))' 2>/dev/null || echo 0
}
# running_past RUN N: run RUN began and its checkpoint got past N tiles + samples
running_past() { log_has "run $1: " && [[ $(state) == RUNNING ]] && (($(progress) > $2)); }
rank_pid() { # the pid of rank $1 of this job's step
    local p
    for p in $(pgrep -f "build $T/work/job.yaml"); do
        if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "SLURM_PROCID=$1" &&
            tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx "SLURM_JOB_ID=$job_id"; then
            echo "$p"
            return 0
        fi
    done
    return 1
}

# 1. Pre-empted: scontrol requeue (SIGTERM to the script and the ranks).
wait_until 60 "job $job_id running with a checkpoint" running_past 1 0
p=$(progress)
echo "requeue at progress $p ($((SECONDS - submitted)) s after submission)"
scontrol requeue "$job_id"
wait_until 60 "run 1's stop checkpoint" log_has "run 1: checkpoint written"
p=$(progress)
wait_until 90 "run 2 resumed and past its start (progress $p)" running_past 2 "$p"

# 2. A worker rank killed: rank 0 checkpoints (it sees the loss, or gets the SIGTERM that
#    --kill-on-bad-exit=1 sends) and the template requeues. The step's exit status is 137 (the
#    killed task) or 75 (rank 0's own, when its MPI_Abort(75) ends the step first): a race in
#    srun, and both are a stop with a checkpoint.
p=$(progress)
worker=""
for _ in $(seq 50); do
    worker=$(rank_pid 1) && break
    sleep 0.2
done
[[ -n $worker ]] || fail "no rank 1 process found among: $(pgrep -af "$BOLT build" | head -5)"
killed_at=$(date +%s)
kill -9 "$worker"
echo "kill -9 of rank 1 (pid $worker) at progress $p"
written_after_kill() {
    "$BOLT" status "$OUT" --json 2>/dev/null | /usr/bin/python3 -c \
        "import json,sys; j=json.load(sys.stdin); sys.exit(0 if j['build_status']=='interrupted' and j['written_at']>=$killed_at else 1)" 2>/dev/null
}
wait_until 60 "a checkpoint written after the kill" written_after_kill
echo "checkpoint after the kill: $(($(date +%s) - killed_at)) s"
wait_until 60 "run 2 requeued after the killed rank" log_has "run 2: checkpoint written (exit 75): requeued"
wait_until 90 "run 3 started" running_past 3 0

job_gone() { [[ -z $(state) ]]; }
wait_until 240 "job $job_id ended" job_gone
echo "job ended $((SECONDS - submitted)) s after its submission"
info=$(scontrol show job -o "$job_id")
check "job state COMPLETED: $info" grep -q 'JobState=COMPLETED' <<<"$info"
check "2 restarts: $info" grep -q ' Restarts=2 ' <<<"$info"
check "run 2 resumed" log_has "run 2: resumed from $OUT"
check "run 3 resumed" log_has "run 3: resumed from $OUT"
check "the requeue: Slurm's requeue seen" log_has "run 1: checkpoint written (exit 75): Slurm requeues the job itself"
if log_has "run 2: job step exit status"; then
    echo "the killed rank: the step exited with the killed task's status, taken as a stop (rank 0's checkpoint)"
else
    echo "the killed rank: the step exited with rank 0's 75"
fi
check "the killed rank: requeued" log_has "run 2: checkpoint written (exit 75): requeued"
check "finished with the uninterrupted hash $ref_hash" log_has "run 3: finished: build_status budget reached, content_hash $ref_hash"
check "bolt info agrees" test "$(hash_of "$OUT")" = "$ref_hash"
status=0
echo "slurm: $checks checks passed in ${SECONDS} s"
