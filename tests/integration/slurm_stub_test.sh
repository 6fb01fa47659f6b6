#!/usr/bin/env bash
# End-to-end test of tools/slurm/bolt-build.sbatch on a throw-away one-node Slurm cluster
# (tools/slurm/local_cluster.sh, in a temp directory), with tests/integration/data/fake_bolt.sh
# in place of bolt, so it needs no build of Bolt:
#   bash tests/integration/slurm_stub_test.sh
# A 2-task build of 60 steps (12 s uninterrupted) is interrupted three times while it runs:
#   1. scontrol requeue JOB               (Slurm requeues it: SIGTERM to script and tasks)
#   2. scancel --signal=USR1 JOB          (tasks only: they exit 75, the script requeues)
#   3. scancel --batch --signal=USR1 JOB  (script only, as --signal=B:USR1@120 does: the script
#                                          forwards it to the tasks, then requeues)
# and must then finish: job COMPLETED after 3 restarts under one job id, one appended log
# showing each requeue and resume (never from step 0), and the content hash of an
# uninterrupted build. Each wait is bounded; the whole job must end within 120 s of its
# submission. On failure the job log and the Slurm logs are shown.
# Exit 0 passed, 1 failed, 77 skipped (slurmctld/slurmd not installed; with CI=true that is a
# failure). Takes about 50 s.
set -euo pipefail

HERE=$(cd "$(dirname "$0")" && pwd)
SRC=$(cd "$HERE/../.." && pwd)
CLUSTER=$SRC/tools/slurm/local_cluster.sh
TEMPLATE=$SRC/tools/slurm/bolt-build.sbatch
FAKE=$HERE/data/fake_bolt.sh

for cmd in slurmctld slurmd sbatch srun scontrol squeue scancel; do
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

T=$(mktemp -d)
job_id=""
status=1
show_logs() {
    echo "---- job log ${job_id:+(job $job_id)}"
    cat "$T"/work/bolt-build-*.log 2>/dev/null || echo "(none)"
    [[ -z $job_id ]] || scontrol show job "$job_id" 2>/dev/null | sed 's/^/    /' || true
    for f in "$T"/cluster/log/slurmctld.log "$T"/cluster/log/slurmd.log; do
        [[ -f $f ]] || continue
        echo "---- last lines of $f"
        tail -n 20 "$f"
    done
}
cleanup() {
    trap '' PIPE # a reader that went away must not stop the cleanup
    "$CLUSTER" stop "$T/cluster" >/dev/null 2>&1 || true
    ((status == 0)) || show_logs
    rm -rf "$T"
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP # through the EXIT trap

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
# wait_until LIMIT_SECONDS DESCRIPTION COMMAND...: poll every 0.2 s
wait_until() {
    local limit=$1 what=$2 end=$((SECONDS + $1))
    shift 2
    until "$@"; do
        ((SECONDS < end)) || fail "not within ${limit} s: $what"
        sleep 0.2
    done
}

mkdir -p "$T/work" "$T/ref"
cd "$T/work"
printf 'name: slurm-stub\nsteps: 60\n' >job.yaml
OUT=$T/work/roadmap.h5

# The hash an uninterrupted build ends with (no Slurm involved).
FAKE_BOLT_STEP=0.001 "$FAKE" build job.yaml --out "$T/ref/roadmap.h5" --progress none >/dev/null
ref_hash=$("$FAKE" status "$T/ref/roadmap.h5" --json | sed -n 's/.*"content_hash": "\([^"]*\)".*/\1/p')
[[ -n $ref_hash ]] || fail "fake_bolt status gave no content_hash"

eval "$("$CLUSTER" start "$T/cluster")" # exports SLURM_CONF
echo "cluster up after ${SECONDS} s"

job_id=$(sbatch --parsable --ntasks=2 --export="ALL,BOLT=$FAKE,JOB=job.yaml,OUT=$OUT" "$TEMPLATE")
submitted=$SECONDS
LOG=$T/work/bolt-build-$job_id.log

step() { sed -n 's/^step //p' "$OUT" 2>/dev/null || true; }
state() { squeue -h -j "$job_id" -o %T 2>/dev/null || true; }
log_has() { grep -qF -- "$1" "$LOG" 2>/dev/null; }
# running_past RUN STEP: log says run RUN began and the build got past STEP in it
running_past() {
    local k
    k=$(step)
    log_has "run $1: " && [[ $(state) == RUNNING ]] && ((${k:-0} >= $2))
}

wait_until 30 "job $job_id running and at step 5" running_past 1 5
s=$(step)
echo "interrupt 1 at step $s: scontrol requeue"
scontrol requeue "$job_id"
wait_until 40 "run 2 resumed and 3 steps further" running_past 2 $((s + 3))
s=$(step)
echo "interrupt 2 at step $s: scancel --signal=USR1 (the tasks)"
scancel --signal=USR1 "$job_id"
wait_until 40 "run 3 resumed and 3 steps further" running_past 3 $((s + 3))
s=$(step)
echo "interrupt 3 at step $s: scancel --batch --signal=USR1 (the batch script)"
scancel --batch --signal=USR1 "$job_id"
wait_until 40 "run 4 resumed" running_past 4 $((s + 1))
remaining=$((120 - (SECONDS - submitted)))
((remaining > 0)) || fail "120 s passed since the submission"
job_gone() { [[ -z $(state) ]]; }
wait_until "$remaining" "job $job_id ended within 120 s of its submission" job_gone
echo "job ended $((SECONDS - submitted)) s after its submission"

info=$(scontrol show job -o "$job_id")
check "job state COMPLETED: $info" grep -q 'JobState=COMPLETED' <<<"$info"
check "3 restarts: $info" grep -q ' Restarts=3 ' <<<"$info"
check "one log per job id" test "$(find "$T/work" -name 'bolt-build-*.log' | wc -l)" -eq 1
check "run 1 started" log_has "run 1: started:"
for run in 2 3 4; do check "run $run resumed" log_has "run $run: resumed from $OUT"; done
check "no run restarted from step 0" test "$(grep -c 'new build' "$LOG")" -eq 2 # rank 0 and 1, run 1 only
check "every resume continues past step 0" bash -c "! grep 'resumed from .* at step 0/' '$LOG'"
check "interrupt 1: Slurm's requeue seen" log_has "run 1: checkpoint written (exit 75): Slurm requeues the job itself"
check "interrupt 2: the script requeued" log_has "run 2: checkpoint written (exit 75): requeued"
check "interrupt 3: SIGUSR1 forwarded" log_has "run 3: got SIGUSR1: forwarded SIGUSR1 to the job step"
check "interrupt 3: the script requeued" log_has "run 3: checkpoint written (exit 75): requeued"
check "finished with the uninterrupted hash $ref_hash" log_has "run 4: finished: build_status complete, content_hash $ref_hash"
check "status OUT --json says complete" grep -q '"build_status": "complete"' <<<"$("$FAKE" status "$OUT" --json)"

status=0
echo "slurm_stub_test: $checks checks passed in ${SECONDS} s"
