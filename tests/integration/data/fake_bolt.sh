#!/usr/bin/env bash
# A stand-in for the bolt binary that follows the contract tools/slurm/bolt-build.sbatch relies on,
# so the Slurm side can be tested without building Bolt:
#
#   fake_bolt.sh build JOB --out OUT [--progress lines|none]
#       JOB is a text file with a line "steps: N". Counts from the step saved in OUT (0 for a new
#       build) to N, one step per FAKE_BOLT_STEP seconds (default 0.2), saving its progress to OUT
#       (temp file + rename) after every step. SIGTERM or SIGUSR1 (any number of them): finish the
#       step, save, print "checkpoint", exit 75. At N: OUT says complete, exit 0. Re-running the
#       same command resumes from OUT. Bad arguments or JOB: one line on stderr, exit 2.
#       Every rank runs the same command line (rank from SLURM_PROCID / PMIX_RANK /
#       OMPI_COMM_WORLD_RANK, default 0); only rank 0 writes OUT and prints progress.
#   fake_bolt.sh status OUT --json   (and info OUT --json, the same)
#       {"content_hash": "...", "build_status": "complete"|"interrupted", "step": k, "steps": N}
#       The hash depends only on N and the step reached, so an interrupted and resumed build
#       ends with the same hash as an uninterrupted one.
set -euo pipefail

die2() {
    echo "fake_bolt: $*" >&2
    exit 2
}
rank=${SLURM_PROCID:-${PMIX_RANK:-${OMPI_COMM_WORLD_RANK:-0}}}
say() { echo "fake_bolt[rank $rank]: $*"; }

# OUT holds "step K", "steps N", "status S" lines.
field() { sed -n "s/^$1 //p" "$2" 2>/dev/null | head -n 1; }
hash_of() { printf 'fake-roadmap steps=%s reached=%s\n' "$1" "$2" | sha256sum | cut -c1-16; }

save() { # save STEP STATUS
    local tmp=$out.tmp.$$
    printf 'step %s\nsteps %s\nstatus %s\n' "$1" "$steps" "$2" >"$tmp" # builtin: in-process
    # Slurm delivers a step's signals to every process of a task (proctrack/linuxproc), so mv
    # itself may be killed by the SIGUSR1 meant for us: then rename again.
    { mv -f "$tmp" "$out" || { [[ ! -e $tmp ]] || mv -f "$tmp" "$out"; }; } 2>/dev/null
}

cmd_build() {
    [[ $# -ge 3 && $2 == --out ]] || die2 "usage: fake_bolt.sh build JOB --out OUT [--progress lines|none]"
    local job=$1 progress=none
    out=$3
    shift 3
    if [[ $# -ge 2 && $1 == --progress ]]; then progress=$2; fi
    [[ -r $job ]] || die2 "cannot read job file $job"
    steps=$(sed -n 's/^steps: *\([0-9][0-9]*\) *$/\1/p' "$job" | head -n 1)
    [[ -n $steps ]] || die2 "$job: no 'steps: N' line"

    local step=0 saved_steps
    if [[ -s $out ]]; then
        step=$(field step "$out")
        saved_steps=$(field steps "$out")
        [[ $step =~ ^[0-9]+$ && $saved_steps == "$steps" ]] || die2 "$out is not a checkpoint of $job"
        say "resumed from $out at step $step/$steps"
    else
        say "new build of $steps steps"
    fi

    local stop="" sig
    for sig in USR1 TERM; do
        # shellcheck disable=SC2064
        trap "stop+=' SIG$sig'" "$sig"
    done
    while ((step < steps)); do
        sleep "${FAKE_BOLT_STEP:-0.2}" &
        wait $! || true # a trapped signal cuts the wait short (or kills sleep): the step ends
        wait $! 2>/dev/null || true
        step=$((step + 1))
        if ((rank == 0)); then
            save "$step" interrupted
            if [[ $progress == lines ]] && ((step % 10 == 0)); then say "progress $step/$steps"; fi
        fi
        if [[ -n $stop ]]; then
            say "got$stop at step $step/$steps: checkpoint written, exit 75"
            exit 75
        fi
    done
    ((rank == 0)) && save "$step" complete
    say "finished $steps steps"
    exit 0
}

cmd_status() {
    [[ $# -eq 2 && $2 == --json ]] || die2 "usage: fake_bolt.sh status OUT --json"
    [[ -s $1 ]] || die2 "no such file: $1"
    local step steps status
    step=$(field step "$1")
    steps=$(field steps "$1")
    status=$(field status "$1")
    printf '{"content_hash": "%s", "build_status": "%s", "step": %s, "steps": %s}\n' \
        "$(hash_of "$steps" "$step")" "$status" "$step" "$steps"
}

[[ $# -ge 1 ]] || die2 "usage: fake_bolt.sh build|status ..."
sub=$1
shift
case $sub in
build) cmd_build "$@" ;;
status | info) cmd_status "$@" ;; # (bolt info OUT --json also has content_hash and build_status)
*) die2 "unknown command $sub" ;;
esac
