#!/usr/bin/env bash
# Soak test of resumable builds (issue 17): N kill -9 at random moments, resumed each time.
#
#   tools/soak.sh N [--bolt PATH] [--json FILE] [--seed S] [--threads T] [--keep]
#
# Two jobs, both made here: a small 6-DOF arm job on robots/arm6 (729 lattice tiles, then the
# sampling phase, about 7 s uninterrupted at 2 threads) and a 2-D job on the paper's level3 map
# (a fine thinned lattice of 676 tiles, then sampling to M = 20000, about 5 s). Both write a
# checkpoint every 0.25 s (max_overhead 1: not stretched) and a JSON progress line every 0.02 s.
# Each is first built uninterrupted, with its tile phase in memory and with lattice.spool (the
# two must give the same content hash: the reference). Then the N kills (half per job, the arm
# job takes the odd one) are spent in cycles: a cycle starts with no output file, gets 3-6
# events at moments drawn one per equal slice of the uninterrupted run (so that they spread over
# the start-up, the tile checks, the spool merge, the sampling phase and the checkpoint writes),
# resumes after each one with the same `bolt build JOB --out F`, runs the last resume to its end
# and compares the content hash with the reference. Cycles alternate the spooled and in-memory
# tile phase; runs alternate writing periodic checkpoints in place and --background-checkpoints.
# An event is one of:
#   kill -9     to the build (or, with the forked writer, to its whole process group), at a
#               moment of the build's timeline, or at the first checkpoint write after it (the
#               temp file .F.tmp.PID is there), or during start-up (reading the checkpoint), or
#               while the spool is merged (every tile is in the spool, the end-of-tile-phase
#               checkpoint not yet written);
#   SIGTERM storm  5 SIGTERMs 10 ms apart (to the build or its group): exit 75 with a checkpoint
#               that says interrupted (or 0 if it had finished), within 30 s;
#   full disk   the build run as (ulimit -f BLOCKS; exec bolt build ...) with BLOCKS below the
#               checkpoint's size, or a little above the largest file there: a write fails with
#               EFBIG, the build must stop with exit 1 saying the last checkpoint is intact, and
#               the next run resume it (bolt ignores SIGXFSZ; a kill by it would count as a kill).
# A stop's phase is what was seen when it landed: start (no progress line yet), tiles (or
# tiles-spooled), merge, sampling, checkpoint-write (a temp file was there), end (after the last
# checkpoint). After every run every file it left is checked: the output by `bolt info` and
# `bolt status` (and its build identity), the spool against the checkpoint's count of spooled
# tiles (records torn by a full disk past that count are allowed: resume drops them); a file that
# fails is "unreadable". Also checked: a run that finds a checkpoint resumes it; no process of a
# build outlives it; a finished build leaves no spool; temp files left by a kill are gone by the
# end of the cycle.
#
# Output: one line per run ("soak: arm c3 r14 kill-9 -> rc -9, phase merge, ok"), a line per
# job, and the summary
#   soak: K kills over 2 jobs: M/R resumed builds ended with the uninterrupted hash,
#         U unreadable files, S SIGTERM storms, D full-disk runs (W s)
# A resumed build is a cycle with at least one stop, M of them matched. --json FILE writes the
# figures (per job: reference hash, kills by phase, resumed builds, matches, unreadable files,
# storm and full-disk outcomes, wall seconds) and every run's record, enough to replay one: job,
# variant, mode, aim, target, jitter, ulimit. Exit status 0 only when every resumed build matched
# and nothing was unreadable or wrong. The work folder (mktemp -d) is removed at exit unless
# something failed or --keep is given. tools/soak.sh 100 took 11 minutes on 2 cores (671 s, docs/BENCHMARKS.md);
# tools/soak.sh 4 about 1.5 minutes. Needs python3 (standard library only).
set -u
SRC=$(cd "$(dirname "$0")/.." && pwd)
usage() {
    echo "usage: tools/soak.sh N [--bolt PATH] [--json FILE] [--seed S] [--threads T] [--keep]" >&2
    exit 2
}
[ $# -ge 1 ] || usage
N=$1
shift
if ! [[ $N =~ ^[0-9]+$ ]] || [ "$N" -lt 2 ]; then usage; fi
BOLT=${BOLT:-$SRC/build/tools/bolt}
JSON=""
SEED=$(($$ ^ $(date +%s)))
THREADS=""
KEEP=0
CMDLINE="tools/soak.sh $N $*"
while [ $# -gt 0 ]; do
    case $1 in
    --bolt) BOLT=$2; shift 2 ;;
    --json) JSON=$2; shift 2 ;;
    --seed) SEED=$2; shift 2 ;;
    --threads) THREADS=$2; shift 2 ;;
    --keep) KEEP=1; shift ;;
    *) usage ;;
    esac
done
[ -x "$BOLT" ] || { echo "soak: no bolt at $BOLT (--bolt PATH or BOLT=PATH)" >&2; exit 2; }
BOLT=$(cd "$(dirname "$BOLT")" && pwd)/$(basename "$BOLT")
[ -n "$JSON" ] && JSON=$(cd "$(dirname "$JSON")" && pwd)/$(basename "$JSON")
PY=python3
HELPER=$SRC/tools/soak_run.py
T=$(mktemp -d)
FAILED=0
cleanup() {  # shellcheck disable=SC2317 # the EXIT trap
    if [ "$KEEP" -eq 1 ] || [ "$FAILED" -ne 0 ]; then
        echo "soak: work folder kept: $T"
    else
        rm -rf "$T"
    fi
}
trap cleanup EXIT
RANDOM=$((SEED % 32768))
EVENTS=$T/events.jsonl
CYCLES=$T/cycles.jsonl
: >"$EVENTS"
: >"$CYCLES"
threads_arg=()
[ -n "$THREADS" ] && threads_arg=(--threads "$THREADS")
rand() { echo $(((RANDOM << 15 | RANDOM) % $1)); }  # 0 .. $1-1
ms() { printf '%d.%03d' $(($1 / 1000)) $(($1 % 1000)); }
json_field() { "$PY" -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
hash_of() { "$BOLT" info "$1" --json 2>/dev/null | "$PY" -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])'; }

# The jobs. Each in two variants, the tile phase in memory (mem) and spooled (spool).
arm_job() {  # SPOOL
    cat <<EOF
name: soak-arm6
space:
  robot:
    urdf: $SRC/robots/arm6/arm6.urdf
    srdf: $SRC/robots/arm6/arm6.srdf
    group: arm
    motion_resolution: 0.05
algorithm:
  name: bolt
  delta_fraction: 0.15
  max_failures: 300
  coverage_failures: 150
  switches:
    lattice_edges: true
lattice:
  spacing: 1.2     # 6 points per joint: 46656 points in 729 tiles
  tile_size: 2
  spool: $1
budget:
  max_samples: 50000
checkpoint:
  interval: 0.25
  max_overhead: 1  # as often as asked (the default stretches 0.25 s to 100 x a write)
progress:
  interval: 0.02
seed: 3
EOF
}
map_job() {  # SPOOL
    cat <<EOF
name: soak-level3-2d
space:
  map: $SRC/robots/maps/paper/level3.ppm
  dimension: 2
  clearance: 1.0
algorithm:
  name: bolt
  delta_fraction: 0.03
  max_failures: 20000
  coverage_failures: 2000
lattice:
  spacing: 0.03    # 1634 x 1634 points in 676 tiles, thinned to one per Delta
  tile_size: 64
  thin: 1
  spool: $1
checkpoint:
  interval: 0.25
  max_overhead: 1
progress:
  interval: 0.02
seed: 1
EOF
}
for v in mem spool; do
    s=false
    [ $v = spool ] && s=true
    arm_job $s >"$T/arm-$v.yaml"
    map_job $s >"$T/map-$v.yaml"
done

RUN_ID=0
run() {  # NAME VARIANT CYCLE MODE [helper args...]: prints the helper's line (RUN_ID: the caller's)
    local name=$1 variant=$2 cycle=$3 mode=$4
    shift 4
    "$PY" "$HELPER" run --bolt "$BOLT" --job "$T/$name-$variant.yaml" --out "$T/$name.h5" --events "$EVENTS" \
        --name "$name" --variant "$variant" --cycle "$cycle" --run-id $RUN_ID --mode "$mode" \
        --timeline "$T/$name-$variant.tl.json" --build-hash "$BUILD_HASH" "${threads_arg[@]}" "$@"
}

# soak_job NAME KILLS: the reference builds, then the cycles.
META_JOBS=""
soak_job() {
    local name=$1 kills=$2 t0 ref refs v storms disks cycle
    t0=$(date +%s.%N)
    BUILD_HASH=""
    for v in mem spool; do
        rm -f "$T/$name.h5" "$T/$name.h5.tiles"
        "$PY" "$HELPER" run --bolt "$BOLT" --job "$T/$name-$v.yaml" --out "$T/$name.h5" --events "$T/ref-events.jsonl" \
            --name "$name" --variant "$v" --mode finish --timeline-out "$T/$name-$v.tl.json" "${threads_arg[@]}" >/dev/null
        local h
        h=$(hash_of "$T/$name.h5")
        if [ $v = mem ]; then
            ref=$h
            FINAL_BYTES=$(stat -c %s "$T/$name.h5")
            BUILD_HASH=$("$BOLT" status "$T/$name.h5" --json | "$PY" -c 'import json,sys; print(json.load(sys.stdin)["build_hash"])')
        else refs=$h; fi
    done
    local ref_s
    ref_s=$(json_field "$T/$name-mem.tl.json" wall)
    echo "soak: $name: uninterrupted content hash $ref (spooled tile phase: $refs), $(printf '%.1f' "$ref_s") s"
    if [ -z "$ref" ] || [ "$ref" != "$refs" ]; then
        echo "soak: $name: PROBLEM the spooled and in-memory builds differ" >&2
        FAILED=1
    fi
    storms=$(((kills + 4) / 5))
    disks=$(((kills + 4) / 5))
    local kl=$kills sl=$storms dl=$disks
    cycle=0
    while [ $((kl + sl + dl)) -gt 0 ]; do
        cycle=$((cycle + 1))
        local variant=mem
        [ $((cycle % 2)) -eq 0 ] && variant=spool
        local tl="$T/$name-$variant.tl.json" end_ms startup_ms merge_ms
        end_ms=$("$PY" -c 'import json,sys; t=json.load(open(sys.argv[1])); print(int(t["end"]*1000), int(t["startup"]*1000), int(t["merge"]*1000))' "$tl")
        read -r end_ms startup_ms merge_ms <<<"$end_ms"
        rm -f "$T/$name.h5" "$T/$name.h5.tiles"
        local m=$((3 + $(rand 4))) i interrupted=0 completed=0
        for ((i = 0; i < m && kl + sl + dl > 0; i++)); do
            # The moment: uniform in the i-th of m equal slices of the uninterrupted run.
            local target=$((end_ms * i / m + $(rand $((end_ms / m + 1))))) pick mode aim jitter=0 bg=() grp=() extra=()
            RUN_ID=$((RUN_ID + 1))
            pick=$(rand $((kl + sl + dl)))
            if [ "$pick" -lt "$kl" ]; then mode="kill"
            elif [ "$pick" -lt $((kl + sl)) ]; then mode="storm"
            else mode="disk"; fi
            [ $((RUN_ID % 2)) -eq 1 ] && bg=(--background)
            [ ${#bg[@]} -gt 0 ] && [ "$(rand 2)" -eq 1 ] && grp=(--group)
            aim=position
            local r
            r=$(rand 100)
            if [ $mode = kill ]; then
                if [ "$r" -lt 10 ]; then aim="start"; jitter=$(ms "$(rand $((startup_ms * 12 / 10 + 1)))")
                elif [ "$r" -lt 35 ]; then aim="write"; jitter=$(ms "$(rand 20)")
                elif [ "$r" -lt 50 ] && [ $variant = spool ]; then aim="merge"; jitter=$(ms "$(rand $((merge_ms + 1)))")
                fi
            elif [ $mode = storm ] && [ "$r" -lt 30 ]; then aim="write"; jitter=$(ms "$(rand 20)")
            fi
            if [ $mode = disk ]; then
                # Below the checkpoint there (the first write fails), or a little above the largest
                # file there (a later write fails: a checkpoint, or an append to the spool).
                local ck=0 sp=0 lim
                [ -e "$T/$name.h5" ] && ck=$(stat -c %s "$T/$name.h5")
                [ -e "$T/$name.h5.tiles" ] && sp=$(stat -c %s "$T/$name.h5.tiles")
                local big=$((ck > sp ? ck : sp))
                if [ "$ck" -gt 4096 ] && [ "$(rand 10)" -lt 3 ]; then
                    lim=$(((ck * (20 + $(rand 75)) / 100) / 1024))
                else
                    lim=$(((big + (FINAL_BYTES * (1 + $(rand 25)) / 100)) / 1024))
                fi
                [ "$lim" -lt 1 ] && lim=1
                extra=(--limit-kb "$lim")
            fi
            local line rc fin acted phase ok
            line=$(run "$name" "$variant" "$cycle" "$mode" --aim "$aim" --target "$(ms "$target")" --jitter "$jitter" \
                --rng "$(rand 1000000)" "${bg[@]}" "${grp[@]}" "${extra[@]}")
            read -r rc fin acted phase ok _ <<<"$line"
            local what=$mode
            [ $mode = kill ] && what="kill -9${grp:+ to the group}, aimed $aim at $(ms "$target") s"
            [ $mode = storm ] && what="SIGTERM storm${grp:+ to the group}, aimed $aim at $(ms "$target") s"
            [ $mode = disk ] && what="full disk (ulimit -f ${extra[1]})"
            echo "soak: $name c$cycle r$RUN_ID $variant${bg:+ bg}: $what -> exit $rc, phase $phase, $ok"
            [ "$ok" = ok ] || FAILED=1
            case $mode in
            kill) [ "$rc" = -9 ] && kl=$((kl - 1)) && interrupted=$((interrupted + 1)) ;;
            storm) [ "$acted" = 1 ] && sl=$((sl - 1)); [ "$rc" != 0 ] && interrupted=$((interrupted + 1)) ;;
            disk) dl=$((dl - 1)); [ "$rc" != 0 ] && interrupted=$((interrupted + 1)) ;;
            esac
            if [ "$rc" = 2 ]; then
                echo "soak: $name: the checkpoint was refused; this cycle starts over" >&2
                break
            fi
            if [ "$fin" = 1 ]; then completed=1; break; fi
        done
        if [ $completed -eq 0 ]; then
            local line rc ok
            RUN_ID=$((RUN_ID + 1))
            line=$(run "$name" "$variant" "$cycle" finish)
            read -r rc _ _ _ ok _ <<<"$line"
            echo "soak: $name c$cycle r$RUN_ID $variant: resume to the end -> exit $rc, $ok"
            [ "$ok" = ok ] || FAILED=1
        fi
        local got temps
        got=$(hash_of "$T/$name.h5")
        temps=$(find "$T" -maxdepth 1 -name ".$name.h5.tmp.*" | wc -l)
        [ "$temps" -eq 0 ] || { echo "soak: $name: PROBLEM $temps temp files left at the end of cycle $cycle" >&2; FAILED=1; }
        if [ "$got" = "$ref" ]; then echo "soak: $name cycle $cycle ($variant, $interrupted stops): hash $got = reference"
        else echo "soak: $name cycle $cycle ($variant, $interrupted stops): hash '$got', reference $ref: MISMATCH"; FAILED=1; fi
        printf '{"job": "%s", "cycle": %d, "variant": "%s", "interruptions": %d, "hash": "%s", "temp_files_left": %d}\n' \
            "$name" "$cycle" "$variant" "$interrupted" "$got" "$temps" >>"$CYCLES"
    done
    local wall
    wall=$(echo "$(date +%s.%N) - $t0" | bc)
    META_JOBS="$META_JOBS${META_JOBS:+, }\"$name\": {\"job\": $("$PY" -c 'import json,sys; print(json.dumps(open(sys.argv[1]).read()))' "$T/$name-mem.yaml"), \"reference_hash\": \"$ref\", \"reference_hash_spooled\": \"$refs\", \"reference_seconds\": $ref_s, \"wall_seconds\": $wall}"
}

T0=$(date +%s.%N)
echo "soak: $N kills, seed $SEED, bolt $BOLT, work folder $T"
FINAL_BYTES=0  # the uninterrupted build's file size (full-disk limits)
for job in arm map; do
    k=$((N / 2))
    [ $job = arm ] && k=$(((N + 1) / 2))
    soak_job $job $k
done
WALL=$(echo "$(date +%s.%N) - $T0" | bc)
printf '{"command": "%s", "N": %d, "seed": %d, "bolt": "%s", "threads": "%s", "date": "%s", "machine": "%s", "wall_seconds": %s, "jobs": {%s}}\n' \
    "$CMDLINE" "$N" "$SEED" "$BOLT" "${THREADS:-job default (all cores)}" "$(date -u +%Y-%m-%dT%H:%M:%SZ)" \
    "$(nproc) cores, $(uname -m)" "$WALL" "$META_JOBS" >"$T/meta.json"
"$PY" - "$T/meta.json" "$CYCLES" <<'PYEOF'
import json, sys
m = json.load(open(sys.argv[1]))
cycles = [json.loads(l) for l in open(sys.argv[2])]
for name, j in m["jobs"].items():
    j["cycles"] = [c for c in cycles if c["job"] == name]
json.dump(m, open(sys.argv[1], "w"))
PYEOF
"$PY" "$HELPER" summary --events "$EVENTS" --meta "$T/meta.json" ${JSON:+--json "$JSON"}
rc=$?
[ $rc -eq 0 ] || FAILED=1
exit $FAILED
