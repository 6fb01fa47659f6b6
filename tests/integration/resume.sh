#!/usr/bin/env bash
# Resumable builds through the CLI (issue 5), on a small 6-DOF arm build of robots/arm6 (both
# phases, about 8 s uninterrupted): kill -9 at random moments and resume to the uninterrupted
# roadmap; SIGTERM / SIGUSR1 / double SIGINT; damaged, foreign and future checkpoints refused
# and left alone; a full disk at checkpoint time; bolt status; chunk layout seen by h5py.
# Needs only the repository (and Debian's python3-h5py).
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
PY=/usr/bin/python3
now() { date +%s.%N; }

{
    arm6_job resume-test
    cat <<EOF
budget:
  max_samples: 50000
checkpoint:
  interval: 0.3
  max_overhead: 1   # checkpoint as often as asked (the default stretches 0.3 s to 100x a write)
seed: 3
EOF
} >"$T/job.yaml"
JOB="$T/job.yaml"

# The uninterrupted build (its wall time sets when the group SIGTERMs below fall).
t_ref=$(now)
"$BOLT" build "$JOB" --out "$T/ref.h5" --progress none >/dev/null 2>"$T/ref.err" || bad "reference build: $(cat "$T/ref.err")"
ref_s=$(echo "$(now) - $t_ref" | bc)
REF=$(hash_of "$T/ref.h5")
[ -n "$REF" ] && ok || bad "no reference hash"

# 1. kill -9 at random moments, resuming each time; the last run finishes.
RANDOM=$$
delays=""
out="$T/k.h5"
for k in 1 2 3 4 5 6; do
    d=$(printf '0.%03d' $((200 + RANDOM % 1300)))  # 0.2 .. 1.5 s into the run
    [ $k -eq 1 ] && d=1.5                          # the first one falls in the tile phase, after a checkpoint
    delays="$delays $d"
    mode=""
    [ $((k % 2)) -eq 0 ] && mode=--background-checkpoints  # both ways of writing periodic checkpoints
    "$BOLT" build "$JOB" --out "$out" $mode --progress none >/dev/null 2>"$T/k$k.err" &
    pid=$!
    sleep "$d"
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
    if [ -e "$out" ]; then
        "$BOLT" info "$out" >/dev/null 2>&1 && ok || bad "kill $k (after $d s): the checkpoint left behind is not readable"
    fi
done
"$BOLT" build "$JOB" --out "$out" --progress none >/dev/null 2>"$T/final.err" || bad "final resume failed: $(cat "$T/final.err")"
GOT=$(hash_of "$out")
[ "$GOT" = "$REF" ] && ok || bad "kill -9 at$delays s and resume: hash $GOT, uninterrupted $REF"
grep -q resum "$T/final.err" && ok || bad "the final run did not resume: $(cat "$T/final.err")"
ls -a "$T" | grep -q '\.tmp\.' && bad "temp files left behind: $(ls -a "$T")" || ok

# 2. SIGTERM and SIGUSR1: checkpoint written, exit 75 within the bound (stated: 30 s), resume
#    gives the uninterrupted roadmap.
for sig in TERM USR1; do
    f="$T/s$sig.h5"
    "$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>"$T/s.err" &
    pid=$!
    sleep 2
    t0=$(now)
    kill -$sig $pid
    wait $pid
    rc=$?
    dt=$(echo "$(now) - $t0" | bc)
    [ $rc -eq 75 ] && ok || bad "SIG$sig: exit $rc, want 75: $(cat "$T/s.err")"
    [ "$(echo "$dt < 10" | bc)" = 1 ] && ok || bad "SIG$sig: took $dt s to exit"
    grep -q "stopped by SIG$sig" "$T/s.err" && ok || bad "SIG$sig: no message: $(cat "$T/s.err")"
    st=$("$BOLT" status "$f" --json | "$PY" -c 'import json,sys; print(json.load(sys.stdin)["build_status"])')
    [ "$st" = interrupted ] && ok || bad "SIG$sig: status '$st'"
    "$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 || bad "SIG$sig: resume failed"
    [ "$(hash_of "$f")" = "$REF" ] && ok || bad "SIG$sig: resumed roadmap differs"
done
echo "signal exit: last SIGTERM/SIGUSR1 took $dt s"
# 2b. Incremental checkpoints: after the first full checkpoint, periodic checkpoints and the stop
#     are records of FILE.log; bolt status reads them. A record torn by a kill -9 during its write
#     (its last bytes never written) is dropped on resume, its work done again, and the build ends
#     with the uninterrupted roadmap.
f="$T/log.h5"
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>"$T/log.err" &
pid=$!
sleep 2.5
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 75 ] && ok || bad "log: SIGTERM exit $rc, want 75: $(cat "$T/log.err")"
recs=$("$BOLT" status "$f" --json | "$PY" -c 'import json,sys; j=json.load(sys.stdin); print(j["log_records"] if j["build_status"]=="interrupted" else -1)')
[ "${recs:-0}" -ge 1 ] && ok || bad "log: status after the stop: log_records '$recs' (want >= 1, status interrupted)"
"$BOLT" status "$f" | grep -q "checkpoint log $f.log: the last $recs checkpoints" && ok || bad "log: bolt status text: $("$BOLT" status "$f")"
size=$(stat -c %s "$f.log")
truncate -s $((size - 10)) "$f.log"
"$BOLT" build "$JOB" --out "$f" --progress lines >/dev/null 2>"$T/log2.err" || bad "log: resume after a torn record failed: $(cat "$T/log2.err")"
"$PY" - "$T/log2.err" "$recs" <<'PYEOF' && ok || bad "log: resume event: $(grep resume "$T/log2.err")"
import json, sys
ev = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
r = [e for e in ev if e["event"] == "resume"][0]
assert r["log_records"] == int(sys.argv[2]) - 1 and r["log_torn_bytes"] > 0, r
PYEOF
[ "$(hash_of "$f")" = "$REF" ] && ok || bad "log: resumed after a torn record: hash $(hash_of "$f"), uninterrupted $REF"
[ -e "$f.log" ] && bad "log: $f.log left after the build finished" || ok

# A SIGTERM storm (a scheduler may send several) lasting until the process is gone: still exit
# 75 with the checkpoint, not death by a later SIGTERM (tools/soak.sh found that).
f="$T/storm.h5"
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>"$T/storm.err" &
pid=$!
sleep 2
while kill -TERM $pid 2>/dev/null; do sleep 0.002; done
wait $pid
rc=$?
[ $rc -eq 75 ] && ok || bad "SIGTERM storm: exit $rc, want 75: $(cat "$T/storm.err")"
grep -q "stopped by SIGTERM" "$T/storm.err" && ok || bad "SIGTERM storm: no message: $(cat "$T/storm.err")"
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 || bad "SIGTERM storm: resume failed"
[ "$(hash_of "$f")" = "$REF" ] && ok || bad "SIGTERM storm: resumed roadmap differs"

# SIGTERM to the whole process group, as a scheduler sends it, while a background checkpoint
# writer may be running: the writer stops, the build still writes its checkpoint and exits 75.
# (Three fresh builds stopped at different moments: a writer is in flight at about a third. The
# moments are fractions of the uninterrupted build's wall time, 2.9 s on an idle machine: fixed
# 1.7, 2.1 and 2.6 s let the last one come after a build that ran faster than that.)
f="$T/group.h5"
for frac in 0.55 0.65 0.75; do
    d=$(echo "$frac * $ref_s" | bc)
    setsid "$BOLT" build "$JOB" --out "$f" --fresh --background-checkpoints --progress none >/dev/null 2>"$T/g.err" &
    pid=$!
    sleep $d
    kill -TERM -- -$pid
    wait $pid
    rc=$?
    [ $rc -eq 75 ] && ok || bad "SIGTERM to the group after $d s: exit $rc: $(cat "$T/g.err")"
done
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 && [ "$(hash_of "$f")" = "$REF" ] && ok ||
    bad "SIGTERM to the group: resume differs"

# 3. Two SIGINTs: stop at once (130); the last checkpoint is intact, no temp file left.
f="$T/int.h5"
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 &
pid=$!
sleep 2
kill -INT $pid
kill -INT $pid
wait $pid
rc=$?
# Back to back, the two may merge into one (then a normal stop, 75) or land during the stop (130):
# either way the file must be intact. 3b checks the second one's own effect.
[ $rc -eq 130 ] || [ $rc -eq 75 ] && ok || bad "double SIGINT: exit $rc"
sleep 0.5  # a background checkpoint writer removes its temp file as its parent goes
"$BOLT" info "$f" >/dev/null 2>&1 && ok || bad "double SIGINT: the checkpoint is not readable"
ls -a "$T" | grep -q '\.tmp\.' && bad "double SIGINT left a temp file" || ok

# 3b. A stop that takes long (the first SIGINT is honoured at the next unit boundary: here the end
# of a one-tile lattice of 531,441 points, about 30 s of checks): a second SIGINT ends the build at
# once, exit 130 within 1 s, leaving no file behind (no checkpoint existed yet).
arm6_job long-tile | sed -e 's/^  spacing: .*/  spacing: 0.7/' -e 's/^  tile_size: .*/  tile_size: 1000/' >"$T/long.yaml"
echo "seed: 1" >>"$T/long.yaml"
f="$T/long.h5"
"$BOLT" build "$T/long.yaml" --out "$f" --threads 1 --progress none >/dev/null 2>"$T/long.err" &
pid=$!
sleep 1.5
kill -INT $pid
sleep 0.5
if kill -0 $pid 2>/dev/null; then
    ok
    t0=$(now)
    kill -INT $pid
    wait $pid
    rc=$?
    t1=$(now)
    [ $rc -eq 130 ] && ok || bad "second SIGINT: exit $rc (not 130): $(cat "$T/long.err")"
    python3 -c "import sys; sys.exit(0 if $t1 - $t0 < 1.0 else 1)" && ok ||
        bad "second SIGINT: the build took $(python3 -c "print(round($t1 - $t0, 2))") s to exit (at most 1 s)"
else
    wait $pid
    bad "the first SIGINT ended the one-tile build within 0.5 s (exit $?): the test needs a longer tile"
fi
[ -e "$f" ] && bad "second SIGINT left $f (no checkpoint existed)" || ok
ls -a "$T" | grep -q '\.tmp\.' && bad "second SIGINT left a temp file" || ok

# 4. bolt status on a checkpoint, and the JSON progress lines off a terminal.
"$BOLT" status "$T/sTERM.h5" >"$T/status.txt" 2>&1 && ok || bad "bolt status failed"
grep -q "checkpoint, budget reached" "$T/status.txt" && grep -q "phase sampling: tiles 729/729, samples 50000" "$T/status.txt" &&
    ok || bad "status: $(cat "$T/status.txt")"
"$BOLT" build "$JOB" --out "$T/p.h5" --fresh --progress lines >/dev/null 2>"$T/lines.err" || bad "progress lines build"
"$PY" - "$T/lines.err" <<'PYEOF' && ok || bad "progress lines: $(head -3 "$T/lines.err")"
import json, sys
events = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
kinds = {e["event"] for e in events}
assert {"progress", "checkpoint"} <= kinds, kinds
p = [e for e in events if e["event"] == "progress"]
assert p[-1]["phase"] == "sampling" and p[-1]["tiles_done"] == p[-1]["tiles_total"] == 729, p[-1]
PYEOF

# On a terminal (script(1) gives the build a pseudo-terminal): the live bar, redrawn in place.
if command -v script >/dev/null; then
    script -qec "'$BOLT' build '$JOB' --out '$T/tty.h5' --fresh" /dev/null >"$T/tty.out" 2>&1 || bad "build on a tty"
    grep -q $'\r\[tiles\] tiles [0-9]*/729 |' "$T/tty.out" && grep -q $'\r\[sampling\] samples' "$T/tty.out" &&
        grep -q "ETA" "$T/tty.out" && ok || bad "no progress bar on a terminal: $(head -c 300 "$T/tty.out" | od -c | head -5)"
else
    echo "skipped: the terminal progress bar (script(1) not installed)"
fi

# 5. Bad checkpoints: an error naming the file and the field, exit 2, the file untouched.
refuse() {  # name, expected text, file
    cp "$3" "$T/before"
    "$BOLT" build "$JOB" --out "$3" --progress none >/dev/null 2>"$T/e"
    rc=$?
    [ $rc -eq 2 ] && ok || bad "$1: exit $rc, want 2"
    [ "$(wc -l <"$T/e")" -eq 1 ] && grep -q "$(basename "$3")" "$T/e" && grep -q -- "$2" "$T/e" && ok ||
        bad "$1: error '$(cat "$T/e")' lacks the file or '$2'"
    cmp -s "$3" "$T/before" && ok || bad "$1: the file was changed"
}
CK="$T/sTERM.h5"  # a complete checkpoint of the job
size=$(stat -c %s "$CK")
for frac in 0 10 35 60 85 99; do
    head -c $((size * frac / 100)) "$CK" >"$T/trunc$frac.h5"
    refuse "truncated at $frac %" "trunc$frac.h5: " "$T/trunc$frac.h5"
done
"$PY" - "$CK" "$T/flip.h5" <<'PYEOF'
import h5py, sys
src, dst = sys.argv[1], sys.argv[2]
with h5py.File(src, "r") as f:
    needle = f["/roadmap/vertices"][100].tobytes()
data = bytearray(open(src, "rb").read())
at = data.find(needle)
assert at >= 0
data[at + 5] ^= 0x40
open(dst, "wb").write(data)
PYEOF
refuse "flipped bytes" "file_guard" "$T/flip.h5"
"$PY" "$SRC/tools/h5seal.py" "$T/flip.h5"  # made to pass the guard: the roadmap's own hash finds it
refuse "flipped bytes, sealed again" "content_hash" "$T/flip.h5"
sed 's/seed: 3/seed: 4/' "$JOB" >"$T/other.yaml"
"$BOLT" build "$T/other.yaml" --out "$T/other.h5" --progress none >/dev/null 2>&1 || bad "other job build"
refuse "another job's checkpoint" "another build" "$T/other.h5"
for attr in /checkpoint /roadmap; do
    cp "$CK" "$T/future.h5"
    "$PY" -c "import h5py, numpy; f = h5py.File('$T/future.h5', 'r+'); f['$attr'].attrs['format_version'] = numpy.int32(99)" &&
        "$PY" "$SRC/tools/h5seal.py" "$T/future.h5"  # as a newer Bolt would write it
    refuse "future format ($attr)" "unsupported version 99" "$T/future.h5"
done
# A format 2 checkpoint (tests/data/README.md) continues to the roadmap a fresh build makes and
# is written again in the current format (4).
cp "$SRC/tests/data/checkpoint-v2-default-8000.h5" "$T/v2.h5"
"$BOLT" build "$SRC/jobs/default.yaml" --out "$T/v2.h5" --progress none >/dev/null 2>"$T/v2.err" ||
    bad "resuming a format 2 checkpoint: $(cat "$T/v2.err")"
"$BOLT" build "$SRC/jobs/default.yaml" --out "$T/v2-fresh.h5" --progress none >/dev/null 2>&1 || bad "default job build"
[ "$(hash_of "$T/v2.h5")" = "$(hash_of "$T/v2-fresh.h5")" ] && ok ||
    bad "a format 2 checkpoint continued: $(hash_of "$T/v2.h5"), a fresh build $(hash_of "$T/v2-fresh.h5")"
grep -q "resuming" "$T/v2.err" && ok || bad "the format 2 checkpoint was not resumed: $(cat "$T/v2.err")"
v=$("$PY" -c "import h5py; print(int(h5py.File('$T/v2.h5', 'r')['checkpoint'].attrs['format_version']))")
[ "$v" = 4 ] && ok || bad "a continued format 2 checkpoint was written in format $v"
"$BOLT" build "$JOB" --out "$T/other.h5" --fresh --progress none >/dev/null 2>&1 && ok || bad "--fresh did not start over"
[ "$(hash_of "$T/other.h5")" = "$REF" ] && ok || bad "--fresh build differs from the reference"

# 6. A full disk at checkpoint time (a file-size limit: writes fail with EFBIG): the error is
#    reported, the build stops (exit 1), the previous checkpoint survives byte for byte.
f="$T/disk.h5"
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 &
pid=$!
sleep 1.2
kill -TERM $pid
wait $pid
cp "$f" "$T/disk.before"
limit=$(($(stat -c %s "$f") / 1024 + 4))  # KiB: the next, bigger checkpoint cannot fit
(
    ulimit -f $limit
    "$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>"$T/disk.err"
)
rc=$?
[ $rc -eq 1 ] && ok || bad "full disk: exit $rc, want 1: $(cat "$T/disk.err")"
grep -q "disk.h5" "$T/disk.err" && grep -qi "intact" "$T/disk.err" && ok || bad "full disk: message '$(cat "$T/disk.err")'"
cmp -s "$f" "$T/disk.before" && ok || bad "full disk: the previous checkpoint changed"
ls -a "$T" | grep -q '\.disk\.h5\.tmp\.' && bad "full disk: temp file left" || ok
"$BOLT" build "$JOB" --out "$f" --progress none >/dev/null 2>&1 && [ "$(hash_of "$f")" = "$REF" ] && ok ||
    bad "resume after the full disk differs"
# An unwritable folder (not testable as root: root ignores permissions).
if [ "$(id -u)" -ne 0 ]; then
    mkdir "$T/ro" && cp "$T/disk.before" "$T/ro/c.h5" && chmod a-w "$T/ro"
    "$BOLT" build "$JOB" --out "$T/ro/c.h5" --progress none >/dev/null 2>"$T/ro.err"
    rc=$?
    chmod u+w "$T/ro"
    [ $rc -eq 1 ] && cmp -s "$T/ro/c.h5" "$T/disk.before" && ok || bad "read-only folder: exit $rc: $(cat "$T/ro.err")"
else
    echo "skipped: the read-only folder case (running as root, which ignores folder permissions)"
fi

# 7. Layout: arrays of 1 MiB or more are chunked in >= 1 MiB chunks, nothing is compressed.
"$PY" - "$T/ref.h5" <<'PYEOF' && ok || bad "chunk layout"
import h5py, sys
big = 0
def check(name, obj):
    global big
    if isinstance(obj, h5py.Dataset):
        assert obj.compression is None, name
        if obj.nbytes >= 1 << 20:
            big += 1
            assert obj.chunks is not None, name
            chunk = obj.dtype.itemsize
            for c in obj.chunks:
                chunk *= c
            assert chunk >= 1 << 20, (name, obj.chunks)
with h5py.File(sys.argv[1], "r") as f:
    f.visititems(check)
    assert "checkpoint" in f and "edge_rank" in f["checkpoint"]
assert big >= 2, big
PYEOF

finish resume
