#!/usr/bin/env bash
# bolt build over MPI ranks through mpirun (issue 15): the same content hash for 1x1, 1x2, 2x1,
# 2x2 and 4x1 (ranks x threads) on an arm job and a map job; a checkpoint of one layout resumed
# by another; a stop signal to a worker rank or to mpirun; a killed worker rank; bad input
# refused on rank 0 with one line and exit 2 on every rank. Needs OpenMPI (tools/deps.txt);
# prints SKIP and exits 77 without mpirun, unless CI=true.
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
if ! command -v mpirun >/dev/null; then
    [ "${CI:-}" = true ] && { echo "FAIL: mpirun not found (CI installs openmpi-bin)"; exit 1; }
    echo "SKIP: mpirun not found (Debian openmpi-bin)"
    exit 77
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
run_ranks() { # run_ranks N ARGS...: bolt ARGS over N ranks (oversubscribed: 4 ranks on 2 cores)
    local n=$1
    shift
    mpirun -np "$n" --oversubscribe "$BOLT" "$@"
}
bg_ranks() { # bg_ranks N ARGS... &: as run_ranks, mpirun itself in the background ($! is its pid)
    local n=$1
    shift
    exec mpirun -np "$n" --oversubscribe "$BOLT" "$@"
}
now() { date +%s.%N; }
ranks_of() { pgrep -f "$BOLT build $1" | sort -n; } # the rank processes of a build, by pid
wait_checkpoint() { # wait_checkpoint FILE: until FILE holds a checkpoint (every rank is set up), at most 60 s
    for _ in $(seq 600); do
        "$BOLT" status "$1" >/dev/null 2>&1 && return 0
        sleep 0.1
    done
}
wait_gone() { # wait_gone PID: at most 60 s
    for _ in $(seq 600); do
        kill -0 "$1" 2>/dev/null || return 0
        sleep 0.1
    done
}
wait_ranks_gone() { # wait_ranks_gone 'JOB --out FILE': until no rank process of that build is left, at most 60 s
    for _ in $(seq 600); do
        [ -z "$(ranks_of "$1")" ] && return 0
        sleep 0.1
    done
}

{
    arm6_job mpi-arm
    cat <<EOF
budget:
  max_samples: 40000
checkpoint:
  interval: 0.3
  max_overhead: 1
parallel:
  sample_batch: 64
seed: 5
EOF
} >"$T/arm.yaml"
cat >"$T/map.yaml" <<EOF
name: mpi-map
space:
  map: $SRC/robots/maps/paper/level3.ppm
  dimension: 3
  clearance: 1.0
algorithm:
  name: bolt
  max_failures: 1500
  coverage_failures: 700
lattice:
  tile_size: 4
parallel:
  sample_batch: 32
seed: 2
EOF

# 1. The hash table: every ranks x threads layout gives the roadmap of one process.
for job in arm map; do
    "$BOLT" build "$T/$job.yaml" --out "$T/$job-ref.h5" --threads 1 --progress none >/dev/null 2>"$T/ref.err" ||
        bad "$job: the one-process build failed: $(cat "$T/ref.err")"
    REF=$(hash_of "$T/$job-ref.h5")
    for layout in 1x1 1x2 2x1 2x2 4x1; do
        n=${layout%x*}
        th=${layout#*x}
        out="$T/$job-$layout.h5"
        run_ranks "$n" build "$T/$job.yaml" --out "$out" --threads "$th" --progress none --json >"$T/o.json" 2>"$T/o.err"
        rc=$?
        got=$(hash_of "$out")
        [ $rc -eq 0 ] && [ "$got" = "$REF" ] && ok || bad "$job $layout: exit $rc, hash $got, one process $REF: $(tail -3 "$T/o.err")"
        if [ "$n" -gt 1 ]; then
            /usr/bin/python3 - "$T/o.json" "$n" <<'PY' && ok || bad "$job $layout: the workers did no work: $(cat "$T/o.json")"
import json, sys
c = json.load(open(sys.argv[1]))["cluster"]
assert c["ranks"] == int(sys.argv[2]), c
assert c["chunks_remote"] > 0, c
PY
        fi
        echo "mpi: $job $layout: exit $rc, hash $got (one process $REF)"
    done
done
REF=$(hash_of "$T/arm-ref.h5")

# 2. A checkpoint of one layout resumed by another: stopped by SIGUSR1 to mpirun (which forwards
#    it to every rank) under 2x1, stopped again under 1x2, finished under 4x1.
out="$T/cross.h5"
bg_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/c1.err" &
pid=$!
wait_checkpoint "$out"
kill -USR1 $pid
wait $pid
rc=$?
[ $rc -eq 75 ] && ok || bad "SIGUSR1 to mpirun: exit $rc (want 75): $(tail -3 "$T/c1.err")"
grep -q 'checkpoint .* written' "$T/c1.err" && ok || bad "SIGUSR1: no checkpoint line: $(cat "$T/c1.err")"
"$BOLT" build "$T/arm.yaml" --out "$out" --threads 2 --progress none >/dev/null 2>"$T/c2.err" &
pid=$!
for _ in $(seq 600); do grep -q resuming "$T/c2.err" && break; sleep 0.05; done
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 75 ] && ok || bad "SIGTERM to a one-process resume: exit $rc (want 75): $(tail -3 "$T/c2.err")"
run_ranks 4 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/c3.err" ||
    bad "4x1 resume failed: $(tail -3 "$T/c3.err")"
got=$(hash_of "$out")
[ "$got" = "$REF" ] && ok || bad "2x1 -> 1x2 -> 4x1 resumed: hash $got, uninterrupted $REF"

# 2b. SIGTERM to mpirun: it reaches the ranks, rank 0 writes its checkpoint (mpirun exits 1
#     whatever its ranks do: not checked), and the build resumes to the uninterrupted hash.
out="$T/mterm.h5"
bg_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/m1.err" &
pid=$!
wait_checkpoint "$out"
kill -TERM $pid
wait $pid
grep -q 'stopped by SIGTERM .* checkpoint .* written' "$T/m1.err" && ok || bad "SIGTERM to mpirun: $(cat "$T/m1.err")"
run_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/m2.err" ||
    bad "resume after SIGTERM to mpirun: $(tail -3 "$T/m2.err")"
[ "$(hash_of "$out")" = "$REF" ] && ok || bad "SIGTERM to mpirun and resume: hash $(hash_of "$out"), uninterrupted $REF"

# 3. SIGTERM to one worker rank: rank 0 stops with a checkpoint, every rank exits 75; resume.
out="$T/term.h5"
bg_ranks 3 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/t1.err" &
pid=$!
wait_checkpoint "$out"
worker=$(ranks_of "$T/arm.yaml --out $out" | tail -1)
t0=$(now)
kill -TERM "$worker"
wait $pid
rc=$?
secs=$(echo "$(now) - $t0" | bc)
[ $rc -eq 75 ] && ok || bad "SIGTERM to a worker: exit $rc (want 75): $(tail -3 "$T/t1.err")"
grep -q 'a worker rank got a stop signal' "$T/t1.err" && ok || bad "SIGTERM to a worker: $(cat "$T/t1.err")"
echo "mpi: SIGTERM to a worker rank: exit $rc after $secs s"
run_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/t2.err" ||
    bad "resume after a worker's SIGTERM: $(tail -3 "$T/t2.err")"
got=$(hash_of "$out")
[ "$got" = "$REF" ] && ok || bad "worker SIGTERM and resume: hash $got, uninterrupted $REF"

# 4. kill -9 of a worker rank: the build ends within 60 s, the file left is a valid checkpoint,
#    and the resumed build gives the uninterrupted hash. (mpirun ends every rank of a job one of
#    whose processes died: SIGTERM, then SIGKILL 1 s later, and exits 137; rank 0 writes its
#    checkpoint on the SIGTERM when it can in that second, else the last periodic one stands.)
out="$T/kill.h5"
bg_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/k1.err" &
pid=$!
wait_checkpoint "$out"
sleep 0.5
worker=$(ranks_of "$T/arm.yaml --out $out" | tail -1)
t0=$(now)
kill -9 "$worker"
wait_gone $pid
secs=$(echo "$(now) - $t0" | bc)
kill -0 $pid 2>/dev/null && {
    bad "kill -9 of a worker: still running after 60 s"
    kill -9 $pid
}
wait $pid
rc=$?
[ $rc -ne 0 ] && ok || bad "kill -9 of a worker: exit 0"
echo "mpi: kill -9 of a worker rank: mpirun exit $rc after $secs s"
# mpirun can exit before rank 0 has finished writing its checkpoint on the SIGTERM it got; a
# resume started meanwhile is refused by the file's lock (exit 2), so wait for the ranks to go.
wait_ranks_gone "$T/arm.yaml --out $out"
"$BOLT" status "$out" >/dev/null 2>"$T/k.err" && ok || bad "kill -9 of a worker: no valid checkpoint: $(cat "$T/k.err")"
run_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/k2.err" ||
    bad "resume after a killed worker: $(grep -m3 'bolt' "$T/k2.err" || tail -3 "$T/k2.err")"
got=$(hash_of "$out")
[ "$got" = "$REF" ] && ok || bad "killed worker and resume: hash $got, uninterrupted $REF"

# 4a. A slow worker rank (stopped for 3 s, then continued, less than parallel.worker_timeout): the
#     build goes on (rank 0 does what holds it up) and ends with the same roadmap.
out="$T/slow.h5"
bg_ranks 2 build "$T/arm.yaml" --out "$out" --threads 1 --progress none --json >"$T/s.json" 2>"$T/s1.err" &
pid=$!
wait_checkpoint "$out"
worker=$(ranks_of "$T/arm.yaml --out $out" | tail -1)
kill -STOP "$worker"
sleep 3
kill -CONT "$worker"
wait $pid
rc=$?
[ $rc -eq 0 ] && [ "$(hash_of "$out")" = "$REF" ] && ok || bad "a slow worker: exit $rc, hash $(hash_of "$out"), uninterrupted $REF"
# (Whether rank 0 took over some of its work depends on where the stop fell, e.g. not while it
# held nothing: reported, not checked.)
echo "mpi: a worker stopped for 3 s: exit $rc; $(/usr/bin/python3 -c 'import json,sys; c=json.load(open(sys.argv[1]))["cluster"]; print("tiles done twice", c["tiles_duplicated"], "chunks done twice", c["chunks_duplicated"])' "$T/s.json" 2>&1)"

# 4b. A hung worker rank (SIGSTOP): rank 0 counts it lost after parallel.worker_timeout, writes a
#     checkpoint, and ends every rank with exit 75; the resumed build gives the uninterrupted hash.
sed 's/^parallel:$/parallel:\n  worker_timeout: 3/' "$T/arm.yaml" >"$T/hang.yaml"
out="$T/hang.h5"
bg_ranks 2 build "$T/hang.yaml" --out "$out" --threads 1 --progress none >/dev/null 2>"$T/h1.err" &
pid=$!
wait_checkpoint "$out"
worker=$(ranks_of "$T/hang.yaml --out $out" | tail -1)
t0=$(now)
kill -STOP "$worker"
wait_gone $pid
secs=$(echo "$(now) - $t0" | bc)
kill -0 $pid 2>/dev/null && {
    bad "a hung worker: still running after 60 s"
    kill -9 $pid
}
wait $pid
rc=$?
kill -9 "$worker" 2>/dev/null
[ $rc -eq 75 ] && ok || bad "a hung worker: exit $rc (want 75): $(cat "$T/h1.err")"
grep -q 'rank 1: lost' "$T/h1.err" && ok || bad "a hung worker: no line naming it: $(cat "$T/h1.err")"
echo "mpi: SIGSTOP of a worker rank: exit $rc after $secs s"
"$BOLT" build "$T/hang.yaml" --out "$out" --threads 2 --progress none >/dev/null 2>"$T/h2.err" ||
    bad "resume after a hung worker: $(tail -3 "$T/h2.err")"
got=$(hash_of "$out")
[ "$got" = "$REF" ] && ok || bad "hung worker and resume: hash $got, uninterrupted $REF"

# 5. Bad input on rank 0: one bolt error line, exit 2 from every rank (so from mpirun), no rank
#    left waiting, the files left alone.
printf 'name: x\nspace:\n  map: %s/robots/maps/paper/level3.ppm\n  dimension: 2\nalgorithm:\n  name: bolt\n  max_failures: -3\n' \
    "$SRC" >"$T/bad.yaml"
bad_ranks() { # bad_ranks NAME WORD ARGS...
    local name=$1 word=$2
    shift 2
    timeout 60 mpirun -np 3 --oversubscribe "$BOLT" "$@" >"$T/b.out" 2>"$T/b.err"
    local rc=$? lines
    lines=$(grep -c '^bolt' "$T/b.err")
    if [ $rc -eq 2 ] && [ "$lines" -eq 1 ] && grep -q "^bolt: error: .*$word" "$T/b.err" && [ ! -s "$T/b.out" ]; then ok; else
        bad "$name: exit $rc, $lines bolt lines: $(cat "$T/b.err")"
    fi
}
bad_ranks "bad job" max_failures build "$T/bad.yaml" --out "$T/bad.h5" --progress none
head -c 4096 /dev/urandom >"$T/junk.h5"
cp "$T/junk.h5" "$T/junk.copy"
bad_ranks "bad checkpoint" junk.h5 build "$T/arm.yaml" --out "$T/junk.h5" --progress none
cmp -s "$T/junk.h5" "$T/junk.copy" && ok || bad "bad checkpoint: the file was changed"
bad_ranks "foreign checkpoint" "another build" build "$T/map.yaml" --out "$T/arm-ref.h5" --progress none
[ "$(hash_of "$T/arm-ref.h5")" = "$REF" ] && ok || bad "foreign checkpoint: the file was changed"
# (This test's builds only: under ctest -j2 other tests run the same bolt.)
pgrep -f "$BOLT build $T/" >/dev/null && bad "ranks left running: $(pgrep -af "$BOLT build $T/")" || ok

finish mpi
