#!/usr/bin/env bash
# End-to-end tests of the bolt CLI: every subcommand, and every kind of bad input
# (one line naming the file and the field, exit code 2, no output file left behind).
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

MAPS="$SRC/robots/maps/paper"
mkjob() { # name map dim extra...
    local name=$1 map=$2 dim=$3
    shift 3
    {
        echo "name: $name"
        echo "space:"
        echo "  map: $map"
        echo "  dimension: $dim"
        echo "algorithm:"
        echo "  name: bolt"
        echo "  max_failures: 1500"
        echo "  coverage_failures: 500"
        for l in "$@"; do echo "$l"; done
        echo "verify:"
        echo "  queries: 100"
    } > "$T/$name.yaml"
    echo "$T/$name.yaml"
}
# expect_bad DESCRIPTION FIELD-SUBSTRING OUTPUT-FILE-OR-- CMD...
expect_bad() {
    local what=$1 needle=$2 outfile=$3
    shift 3
    local err rc
    err=$("$@" 2>&1 >/dev/null)
    rc=$?
    if [ $rc -ne 2 ]; then bad "$what: exit $rc, expected 2 ($err)"; return; fi
    if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then bad "$what: error is not one line: $err"; return; fi
    case "$err" in *"$needle"*) ;; *) bad "$what: error does not name '$needle': $err"; return ;; esac
    if [ "$outfile" != "--" ] && [ -e "$outfile" ]; then bad "$what: left $outfile behind"; return; fi
    ok
}

JOB=$(mkjob l3 "$MAPS/level3.ppm" 2)
# build, info, determinism
"$BOLT" build "$JOB" --out "$T/a.h5" > "$T/build.txt" || bad "build failed"
[ -s "$T/a.h5" ] && ok || bad "no roadmap written"
grep -q "vertices" "$T/build.txt" && ok || bad "build summary missing"
"$BOLT" build "$JOB" --out "$T/b.h5" --json > "$T/b.json" || bad "second build failed"
"$BOLT" build "$JOB" --out "$T/c.h5" --seed 99 > /dev/null || bad "seeded build failed"
ha=$("$BOLT" info "$T/a.h5" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])')
hb=$("$BOLT" info "$T/b.h5" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])')
hc=$("$BOLT" info "$T/c.h5" --json | python3 -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])')
[ -n "$ha" ] && [ "$ha" = "$hb" ] && ok || bad "same seed, different hash: $ha $hb"
[ "$ha" != "$hc" ] && ok || bad "--seed did not change the roadmap"
"$BOLT" info "$T/a.h5" | grep -q "content hash $ha" && ok || bad "info text lacks the hash"
python3 - "$T/b.json" <<'PY' && ok || bad "build --json fields"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "complete" and j["vertices"] > 0 and j["edges"] > 0, j
assert abs(j["stretch"] - 3.356) < 0.01 and abs(j["delta"] - 6.93) < 0.01, j
PY
# verify
"$BOLT" verify "$T/a.h5" "$JOB" --queries 200 --json > "$T/v.json" || bad "verify failed"
python3 - "$T/v.json" <<'PY' && ok || bad "verify: not every query solved within the bound"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["queries"] == 200 and j["solved"] == 200 and j["within_bound"] == 200, j
assert 0.99 <= j["mean_raw_ratio"] < 1.5, j
PY
# render: one panel and SPARS2 next to Bolt
"$BOLT" render "$T/a.h5" --job "$JOB" --out "$T/a.png" > /dev/null || bad "render failed"
sed 's/name: bolt/name: spars2/' "$JOB" > "$T/s.yaml"
"$BOLT" build "$T/s.yaml" --out "$T/s.h5" > /dev/null || bad "spars2 build failed"
"$BOLT" render "$T/s.h5" "$T/a.h5" --job "$JOB" --out "$T/cmp.png" > /dev/null || bad "compare render failed"
for p in a cmp; do
    [ "$(head -c 4 "$T/$p.png" | tail -c 3)" = "PNG" ] && ok || bad "$p.png is not a PNG"
done
# query
"$BOLT" query "$T/a.h5" "$JOB" --from 2,2 --to 47,47 --json > "$T/q.json" && ok || bad "query failed"
python3 -c 'import json,sys; j=json.load(open(sys.argv[1])); assert j["solved"] and j["length"] >= 90' "$T/q.json" && ok || bad "query result"
expect_bad "query start in collision" "--from" -- "$BOLT" query "$T/a.h5" "$JOB" --from 6,2 --to 47,47
expect_bad "query goal outside bounds" "--to" -- "$BOLT" query "$T/a.h5" "$JOB" --from 2,2 --to 60,47
expect_bad "query wrong dimension" "--from" -- "$BOLT" query "$T/a.h5" "$JOB" --from 2,2,2 --to 47,47
# run (the default job)
"$BOLT" run "$SRC/jobs/default.yaml" --out-dir "$T/run" > "$T/run.txt" || bad "run failed"
[ -s "$T/run/default-level3-2d.h5" ] && [ -s "$T/run/default-level3-2d.png" ] && ok || bad "run outputs missing"
grep -q "solved" "$T/run.txt" && ok || bad "run summary lacks the verification"

# bad input: job and map files
expect_bad "missing job" "nope.yaml" "$T/o1.h5" "$BOLT" build "$T/nope.yaml" --out "$T/o1.h5"
J=$(mkjob missingmap "$T/none.ppm" 2)
expect_bad "missing map" "space.map: cannot open $T/none.ppm" "$T/o2.h5" "$BOLT" build "$J" --out "$T/o2.h5"
printf 'P6\n50 50\n255\nshort' > "$T/trunc.ppm"
J=$(mkjob truncmap "$T/trunc.ppm" 2)
expect_bad "truncated map" "pixel data" "$T/o3.h5" "$BOLT" build "$J" --out "$T/o3.h5"
printf 'GIF89a' > "$T/gif.ppm"
J=$(mkjob gifmap "$T/gif.ppm" 2)
expect_bad "not a map" "magic" "$T/o4.h5" "$BOLT" build "$J" --out "$T/o4.h5"
J=$(mkjob dim4 "$MAPS/level1.ppm" 4)
expect_bad "wrong dimension" "space.dimension" "$T/o5.h5" "$BOLT" build "$J" --out "$T/o5.h5"
sed 's/  dimension: 2/  dimension: 2\n  clearance: -1/' "$JOB" > "$T/clr.yaml"
expect_bad "negative clearance" "space.clearance" "$T/o6.h5" "$BOLT" build "$T/clr.yaml" --out "$T/o6.h5"
sed 's/  name: bolt/  name: bolt\n  delta_fraction: 0/' "$JOB" > "$T/dlt.yaml"
expect_bad "zero Delta" "algorithm.delta_fraction" "$T/o7.h5" "$BOLT" build "$T/dlt.yaml" --out "$T/o7.h5"
printf 'space: [unclosed\n' > "$T/syntax.yaml"
expect_bad "YAML syntax" "syntax.yaml" "$T/o8.h5" "$BOLT" build "$T/syntax.yaml" --out "$T/o8.h5"
sed 's/^seed:.*//; s/^name: l3/name: l3\ncolour: red/' "$JOB" > "$T/unk.yaml"
expect_bad "unknown key" "colour" "$T/o9.h5" "$BOLT" build "$T/unk.yaml" --out "$T/o9.h5"
expect_bad "output folder missing" "--out" -- "$BOLT" build "$JOB" --out "$T/no/such/dir/x.h5"
# bad input: roadmap files
printf 'not hdf5' > "$T/junk.h5"
expect_bad "info on junk" "junk.h5" -- "$BOLT" info "$T/junk.h5"
head -c 2000 "$T/a.h5" > "$T/trunc.h5"
expect_bad "info on truncated" "trunc.h5" -- "$BOLT" info "$T/trunc.h5"
J3=$(mkjob l3d "$MAPS/level3.ppm" 3)
expect_bad "verify with a job of another dimension" "dimension" -- "$BOLT" verify "$T/a.h5" "$J3" --queries 5
expect_bad "unknown subcommand" "" -- "$BOLT" frobnicate

# bench smoke run (the full benchmark is a separate script)
"$BOLT" bench --maps "$MAPS" --levels 1 3 --dims 2 --seeds 1 --queries 30 --max-failures 300 --coverage-failures 100 \
    --ompl-cap 1 --no-ablation --json "$T/bench/r.json" --markdown "$T/bench/b.md" --plots "$T/bench" > /dev/null || bad "bench failed"
[ -s "$T/bench/r.json" ] && [ -s "$T/bench/b.md" ] && [ -s "$T/bench/reduction_2d.png" ] && ok || bad "bench outputs missing"
python3 -c 'import json,sys; r=json.load(open(sys.argv[1]))["runs"]; assert {x["variant"] for x in r} == {"bolt","spars2","ompl"}, r' "$T/bench/r.json" && ok || bad "bench variants"

finish cli
