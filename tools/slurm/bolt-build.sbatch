#!/usr/bin/env bash
#SBATCH --job-name=bolt-build
#SBATCH --ntasks=1
#SBATCH --signal=B:USR1@120
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=bolt-build-%j.log
#
# A resumable Bolt build as a Slurm batch job: `bolt build JOB --out OUT` over MPI ranks, which
# checkpoints to OUT and requeues itself when it is signalled (time limit, preemption, requeue)
# and resumes from OUT in the next run, until the build finishes.
#
#   sbatch --ntasks=4 --export=ALL,JOB=jobs/arm.yaml,OUT=arm.h5 tools/slurm/bolt-build.sbatch
#
# Environment (read at run time, so --export=ALL,... or exported before sbatch):
#   JOB           the job file (required)
#   OUT           the roadmap / checkpoint file (required)
#   BOLT          the bolt binary (default: bolt on PATH)
#   MAX_REQUEUES  requeue at most this many times (SLURM_RESTART_COUNT, default 20)
#   SRUN_OPTS     srun options (default --kill-on-bad-exit=1: when a rank dies, Slurm sends the
#                 others SIGTERM and gives them KillWait seconds, so rank 0 can write a
#                 checkpoint; without it the PMIx plugin SIGKILLs them 1 s later; README.md)
# Command-line options of sbatch override the #SBATCH lines above (--ntasks, --time,
# --output, --signal=B:USR1@SECONDS: leave enough seconds to write a checkpoint).
#
# What it does: `srun --mpi=pmix $SRUN_OPTS "$BOLT" build "$JOB" --out "$OUT" --progress lines`
# in the background. SIGUSR1 or SIGTERM to this script (--signal=B:USR1, scancel, preemption,
# scontrol requeue) is forwarded once to the ranks as SIGUSR1 by `kill -USR1 <srun>`, which
# srun passes on to every task (SIGTERM to srun would make it SIGKILL the step at once). Bolt
# then writes a checkpoint and every rank exits 75. Step exit status:
#   75     requeue the job (scontrol requeue), which runs again under the same job id, appends
#          to the same log and resumes from OUT; after MAX_REQUEUES requeues the job fails (75).
#          Not when Slurm is ending the job already: requeued by Slurm (scontrol requeue,
#          preemption in requeue mode) it runs again anyway; cancelled (scancel, time limit,
#          preemption in cancel mode) it stays so, and the same sbatch resumes it from OUT.
#   0      the build finished: log its content hash, exit 0 (exit 1 unless `bolt status OUT
#          --json` says "complete" or "budget reached": srun exits 0 after a failed launch)
#   other  a rank died (137) and rank 0 wrote a checkpoint in this run (bolt status OUT says
#          "interrupted", written after the run began): as 75, the job is requeued and resumes.
#          Otherwise: log it and fail the job with that status (2 = bad input)
# One line per event on stdout: "bolt-build: TIME job ID run N: EVENT".
set -euo pipefail

BOLT=${BOLT:-bolt}
MAX_REQUEUES=${MAX_REQUEUES:-20}
SRUN_OPTS=${SRUN_OPTS---kill-on-bad-exit=1}
run_started=$(printf '%(%s)T' -1)
restarts=${SLURM_RESTART_COUNT:-0}
job_id=${SLURM_JOB_ID:-none}

# printf's own clock, not date: Slurm's SIGTERM to this run would kill a date process.
log() { printf 'bolt-build: %(%Y-%m-%dT%H:%M:%S)T job %s run %s: %s\n' -1 "$job_id" "$((restarts + 1))" "$*"; }
fail() {
    log "$2"
    exit "$1"
}

[[ -n ${JOB:-} && -n ${OUT:-} ]] || fail 2 "JOB and OUT must be set (sbatch --export=ALL,JOB=...,OUT=...)"
[[ -r $JOB ]] || fail 2 "cannot read JOB=$JOB"
command -v "$BOLT" >/dev/null || fail 2 "BOLT=$BOLT is not an executable"
[[ $MAX_REQUEUES =~ ^[0-9]+$ ]] || fail 2 "MAX_REQUEUES=$MAX_REQUEUES is not a number"

if [[ -e $OUT ]]; then
    log "resumed from $OUT (restart $restarts of at most $MAX_REQUEUES, ${SLURM_NTASKS:-1} tasks)"
else
    log "started: $BOLT build $JOB --out $OUT (${SLURM_NTASKS:-1} tasks)"
fi

srun_pid=""
forwarded=0
got_signal=0
# shellcheck disable=SC2317 # called by the traps below
on_signal() {
    got_signal=1
    if [[ -z $srun_pid ]] || ! kill -0 "$srun_pid" 2>/dev/null; then
        log "got SIG$1 (no job step running)"
    elif ((forwarded)); then
        log "got SIG$1 (SIGUSR1 already forwarded to the job step)"
    else
        forwarded=1
        kill -USR1 "$srun_pid" 2>/dev/null || true
        log "got SIG$1: forwarded SIGUSR1 to the job step (srun pid $srun_pid)"
    fi
}
trap 'on_signal USR1' USR1
trap 'on_signal TERM' TERM

# shellcheck disable=SC2086 # SRUN_OPTS is a list of options
srun --mpi=pmix $SRUN_OPTS "$BOLT" build "$JOB" --out "$OUT" --progress lines &
srun_pid=$!

# A trapped signal cuts `wait` short (status 128 + signal): wait again. Bash keeps a finished
# child's status for the next `wait`; 127 means that status was already collected.
rc=127
while :; do
    got_signal=0
    if wait "$srun_pid"; then status=0; else status=$?; fi
    ((status == 127)) && break
    rc=$status
    ((got_signal)) || break
done
srun_pid=""

# A rank that died ends the step with its signal's status (137), but rank 0 may have written a
# checkpoint on the SIGTERM that --kill-on-bad-exit=1 sends: then the run ended like a stop.
if ((rc != 0 && rc != 75)); then
    summary=$("$BOLT" status "$OUT" --json 2>/dev/null | tr -d '\n' || true)
    build_status=$(sed -n 's/.*"build_status" *: *"\([^"]*\)".*/\1/p' <<<"$summary")
    written=$(sed -n 's/.*"written_at" *: *\([0-9]*\).*/\1/p' <<<"$summary")
    if [[ $build_status == interrupted && -n $written ]] && ((written >= run_started)); then
        log "job step exit status $rc (a rank died), but rank 0 wrote a checkpoint in this run: treated as exit 75"
        rc=75
    fi
fi

case $rc in
0)
    summary=$("$BOLT" info "$OUT" --json 2>&1 | tr -d '\n' || true)
    hash=$(sed -n 's/.*"content_hash" *: *"\([^"]*\)".*/\1/p' <<<"$summary")
    build_status=$(sed -n 's/.*"build_status" *: *"\([^"]*\)".*/\1/p' <<<"$summary")
    # srun also exits 0 when the step failed to launch ("task 0 launch failed"): trust OUT only.
    [[ -n $hash ]] || fail 1 "job step exited 0 but '$BOLT info $OUT --json' gave no content_hash: $summary"
    case $build_status in
    complete | "budget reached") ;;
    *) fail 1 "job step exited 0 but $OUT says build_status '${build_status}' (content_hash $hash)" ;;
    esac
    log "finished: build_status $build_status, content_hash $hash"
    exit 0
    ;;
75)
    # Who ends this run? Slurm counts a requeue (its own or ours) in Restarts at once; a job
    # that scancel, its time limit or preemption without requeue ends is COMPLETING instead.
    info=$(scontrol show job -o "$job_id" 2>/dev/null || true)
    state=$(sed -n 's/.*JobState=\([^ ]*\).*/\1/p' <<<"$info")
    now_restarts=$(sed -n 's/.* Restarts=\([0-9]*\).*/\1/p' <<<"$info")
    if ((${now_restarts:-0} > restarts)); then
        log "checkpoint written (exit 75): Slurm requeues the job itself (scontrol requeue, preemption); the next run resumes from $OUT"
        exit 0
    fi
    if [[ $state != RUNNING ]]; then
        fail 75 "checkpoint written (exit 75): the job is being ended by Slurm (JobState=${state:-unknown}: scancel, time limit or preemption), not requeued; submit it again to resume from $OUT"
    fi
    if ((restarts >= MAX_REQUEUES)); then
        fail 75 "checkpoint written (exit 75) but the job was requeued $restarts times already (MAX_REQUEUES=$MAX_REQUEUES): giving up"
    fi
    # Slurm answers a requeue by sending SIGTERM to every process of this run, scontrol
    # included, which would then die before it reports success: it runs with SIGTERM ignored.
    if out=$(
        trap '' TERM
        exec scontrol requeue "$job_id" 2>&1
    ); then
        log "checkpoint written (exit 75): requeued, the next run resumes from $OUT"
        exit 0 # Slurm now ends this run (SIGCONT, SIGTERM)
    fi
    fail 75 "checkpoint written (exit 75); requeue refused: ${out//$'\n'/ }"
    ;;
*)
    fail "$rc" "job step failed with exit status $rc: not requeued"
    ;;
esac
