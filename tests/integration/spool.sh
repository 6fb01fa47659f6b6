#!/usr/bin/env bash
# The spooled tile phase through the CLI (lattice.spool, issue 4): the same roadmap as merging
# tiles in memory; kill -9 during the tile phase and resume; a tile budget, then more tiles;
# switching lattice.spool between runs; missing, cut, damaged and foreign spools refused with
# one line and exit 2, the checkpoint left as it is; --fresh starts over. On a small 6-DOF arm
# build of robots/arm6. Needs only the repository.
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
PY=/usr/bin/python3
sum_of() { md5sum "$1" | cut -d' ' -f1; }

job() {  # SPOOL(true|false) SEED [MAX_TILES] > job file
    arm6_job spool-test
    cat <<EOF
  spool: $1
budget:
  max_samples: 3000
${3:+  max_tiles: $3}
checkpoint:
  interval: 0.2
  max_overhead: 1
seed: $2
EOF
}
job false 3 >"$T/direct.yaml"
job true 3 >"$T/spool.yaml"
job true 3 200 >"$T/spool200.yaml"
job false 3 200 >"$T/direct200.yaml"
job true 4 200 >"$T/other200.yaml"

# The roadmap merged in memory, and spooled: the same.
"$BOLT" build "$T/direct.yaml" --out "$T/ref.h5" --progress none >/dev/null 2>"$T/e" || bad "direct build: $(cat "$T/e")"
REF=$(hash_of "$T/ref.h5")
[ -n "$REF" ] && ok || bad "no reference hash"
"$BOLT" build "$T/spool.yaml" --out "$T/s.h5" --progress none >/dev/null 2>"$T/e" || bad "spooled build: $(cat "$T/e")"
[ "$(hash_of "$T/s.h5")" = "$REF" ] && ok || bad "spooled build: hash $(hash_of "$T/s.h5"), in memory $REF"
[ -e "$T/s.h5.tiles" ] && bad "the spool is left after the build" || ok

# kill -9 during the tile phase (and once later), resuming each time: the same roadmap.
RANDOM=$$
out="$T/k.h5"
delays=""
for k in 1 2 3 4; do
    d=$(printf '0.%03d' $((150 + RANDOM % 900)))
    [ $k -eq 4 ] && d=2.5
    delays="$delays $d"
    mode=""
    [ $((k % 2)) -eq 0 ] && mode=--background-checkpoints
    "$BOLT" build "$T/spool.yaml" --out "$out" $mode --progress none >/dev/null 2>"$T/k$k.err" &
    pid=$!
    sleep "$d"
    kill -9 $pid 2>/dev/null
    wait $pid 2>/dev/null
done
"$BOLT" build "$T/spool.yaml" --out "$out" --progress none >/dev/null 2>"$T/e" || bad "final resume: $(cat "$T/e")"
[ "$(hash_of "$out")" = "$REF" ] && ok || bad "kill -9 at$delays s and resume: hash $(hash_of "$out"), want $REF"
[ -e "$out.tiles" ] && bad "the spool is left after the resumed build" || ok

# A tile budget: the checkpoint counts the spooled tiles (bolt status says so), its roadmap is
# empty; more tiles later give the same roadmap.
"$BOLT" build "$T/spool200.yaml" --out "$T/b.h5" --progress none >/dev/null 2>"$T/e" || bad "200 tiles: $(cat "$T/e")"
[ -s "$T/b.h5.tiles" ] && ok || bad "no spool after a tile budget"
"$BOLT" status "$T/b.h5" >"$T/st" 2>&1 && grep -q "tile spool $T/b.h5.tiles: 200 tiles" "$T/st" && ok ||
    bad "status of a spooled checkpoint: $(cat "$T/st")"
[ "$("$BOLT" status "$T/b.h5" --json | "$PY" -c 'import json,sys; print(json.load(sys.stdin)["spooled_tiles"])')" = 200 ] &&
    ok || bad "status --json: no spooled_tiles 200"
mkdir -p "$T/keep" && cp "$T/b.h5" "$T/b.h5.tiles" "$T/keep/"
"$BOLT" build "$T/spool.yaml" --out "$T/b.h5" --progress none >/dev/null 2>"$T/e" || bad "after the budget: $(cat "$T/e")"
[ "$(hash_of "$T/b.h5")" = "$REF" ] && ok || bad "200 spooled tiles, then the rest: hash differs"

# Switching lattice.spool between runs: the checkpoint's way of running the tile phase wins.
cp "$T/keep/b.h5" "$T/keep/b.h5.tiles" "$T/"
"$BOLT" build "$T/direct.yaml" --out "$T/b.h5" --progress none >/dev/null 2>"$T/e" || bad "spooled, resumed direct: $(cat "$T/e")"
grep -q "warning: continuing the tile phase through" "$T/e" && ok || bad "no warning: $(cat "$T/e")"
[ "$(hash_of "$T/b.h5")" = "$REF" ] && ok || bad "spooled, resumed with spool false: hash differs"
"$BOLT" build "$T/direct200.yaml" --out "$T/d.h5" --progress none >/dev/null 2>&1 || bad "200 tiles in memory"
"$BOLT" build "$T/spool.yaml" --out "$T/d.h5" --progress none >/dev/null 2>"$T/e" || bad "in memory, resumed spooled: $(cat "$T/e")"
grep -q "warning: lattice.spool ignored" "$T/e" && ok || bad "no warning: $(cat "$T/e")"
[ "$(hash_of "$T/d.h5")" = "$REF" ] && ok || bad "in memory, resumed with spool true: hash differs"

# Bad spools: one line naming the spool and the field, exit 2, the checkpoint untouched.
refuse() {  # WHAT EXPECTED-TEXT
    local before rc lines
    before=$(sum_of "$T/b.h5")
    "$BOLT" build "$T/spool.yaml" --out "$T/b.h5" --progress none >/dev/null 2>"$T/e"
    rc=$?
    lines=$(wc -l <"$T/e")
    [ $rc -eq 2 ] && ok || bad "$1: exit $rc, want 2: $(cat "$T/e")"
    [ "$lines" -eq 1 ] && grep -q "$T/b.h5.tiles" "$T/e" && grep -q "$2" "$T/e" && ok || bad "$1: message: $(cat "$T/e")"
    [ "$(sum_of "$T/b.h5")" = "$before" ] && ok || bad "$1: the checkpoint changed"
}
restore() { cp "$T/keep/b.h5" "$T/keep/b.h5.tiles" "$T/"; }
restore && rm "$T/b.h5.tiles" && refuse "missing spool" "cannot open the tile spool"
restore && truncate -s $(($(stat -c %s "$T/b.h5.tiles") / 2)) "$T/b.h5.tiles" && refuse "spool cut in half" "record [0-9]*"
restore && size=$(stat -c %s "$T/b.h5.tiles") &&
    printf '\xff' | dd of="$T/b.h5.tiles" bs=1 seek=$((size / 3)) count=1 conv=notrunc status=none &&
    refuse "a damaged byte" "damaged"
restore && "$BOLT" build "$T/other200.yaml" --out "$T/o.h5" --progress none >/dev/null 2>&1 &&
    cp "$T/o.h5.tiles" "$T/b.h5.tiles" && refuse "another build's spool" "identity"
restore && head -c 100 /dev/urandom >"$T/b.h5.tiles" && refuse "not a spool" "header"
# --fresh starts over whatever the spool holds.
"$BOLT" build "$T/spool.yaml" --out "$T/b.h5" --fresh --progress none >/dev/null 2>"$T/e" && ok || bad "--fresh: $(cat "$T/e")"
[ "$(hash_of "$T/b.h5")" = "$REF" ] && ok || bad "--fresh over a bad spool: hash differs"
# A torn last record (a crash while appending) past the checkpoint's count is dropped.
restore && printf 'TILE\x05\x00\x00\x00' >>"$T/b.h5.tiles" &&
    "$BOLT" build "$T/spool.yaml" --out "$T/b.h5" --progress none >/dev/null 2>"$T/e" && ok || bad "torn tail: $(cat "$T/e")"
[ "$(hash_of "$T/b.h5")" = "$REF" ] && ok || bad "torn tail: hash differs"

finish spool
