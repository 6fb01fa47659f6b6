#!/usr/bin/env bash
# End-to-end tests of `bolt query` with the Bolt planner: one query, via points, a batch file,
# added box obstacles (repair), JSON output, and every kind of bad query (one line on stderr
# naming the flag, line or field; exit code 2).
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
expect_bad() { # DESCRIPTION FIELD-SUBSTRING CMD...
    local what=$1 needle=$2
    shift 2
    local err rc
    err=$("$@" 2>&1 >/dev/null)
    rc=$?
    if [ $rc -ne 2 ]; then bad "$what: exit $rc, expected 2 ($err)"; return; fi
    if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then bad "$what: error is not one line: $err"; return; fi
    case "$err" in *"$needle"*) ;; *) bad "$what: error does not name '$needle': $err"; return ;; esac
    ok
}

cat > "$T/l3.yaml" <<YAML
space:
  map: $SRC/robots/maps/paper/level3.ppm
  dimension: 2
algorithm:
  name: bolt
  max_failures: 2000
  coverage_failures: 700
YAML
J="$T/l3.yaml"
R="$T/l3.h5"
"$BOLT" build "$J" --out "$R" > /dev/null || bad "build failed"

# one query, JSON: path from start to goal, lengths and timings
"$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --json > "$T/q.json" && ok || bad "query failed"
python3 - "$T/q.json" <<'PY' && ok || bad "query JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["solved"] and j["status"] == "Exact solution", j
assert j["path"][0] == [2, 2] and j["path"][-1] == [47, 47], j["path"]
assert 90 <= j["length"] <= j["raw_length"] + 1e-9, j
assert set(j["timings_ms"]) == {"total", "connect", "search", "validate", "repair", "simplify"}, j
PY

# a weighted search: solved, its raw path within 3 times the shortest (the exact search's, the
# quick search off); the default quick search (weight 1.5): within 1.5 times the shortest
"$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --json --search-weight 3 > "$T/qw.json" && ok || bad "weighted query failed"
"$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --json --quick-weight 1 > "$T/qe.json" && ok || bad "exact query failed"
python3 - "$T/qe.json" "$T/qw.json" "$T/q.json" <<'PY' && ok || bad "weighted query JSON"
import json, sys
a, w, q = (json.load(open(f)) for f in sys.argv[1:])
for x in (w, q):
    assert x["solved"] and x["path"][0] == [2, 2] and x["path"][-1] == [47, 47], x
assert a["raw_length"] - 1e-9 <= w["raw_length"] <= 3 * a["raw_length"] + 1e-9, (a["raw_length"], w["raw_length"])
assert a["raw_length"] - 1e-9 <= q["raw_length"] <= 1.5 * a["raw_length"] + 1e-9, (a["raw_length"], q["raw_length"])
PY
# --shortcut-rounds 2: random shortcuts too, still a path from start to goal no longer than raw
"$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --json --shortcut-rounds 2 > "$T/qr.json" && ok || bad "rounds query failed"
python3 - "$T/qr.json" <<'PY' && ok || bad "rounds query JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["solved"] and j["path"][0] == [2, 2] and j["path"][-1] == [47, 47] and j["length"] <= j["raw_length"] + 1e-9, j
PY

# via points: the path passes through each, in order
"$BOLT" query "$R" "$J" --from 2,2 --via 2,47 --via 40,40 --to 47,47 --json > "$T/v.json" && ok || bad "via query failed"
python3 - "$T/v.json" <<'PY' && ok || bad "via path"
import json, sys
j = json.load(open(sys.argv[1]))
p = j["path"]
assert j["solved"] and j["via"] == [[2, 47], [40, 40]], j
i = p.index([2, 47]); k = p.index([40, 40])
assert 0 < i < k < len(p) - 1, p
PY

# batch with added obstacles: one JSON object per query, then a summary; a box across the
# roadmap's path forces invalidation and a detour
cat > "$T/obs.yaml" <<'YAML'
# boxes of map cells, both ends included
boxes:
  - {x: [28, 34], y: [40, 46]}
  - {x: [38, 40], y: [30, 34]}
YAML
printf '# start [via ...] goal\n2,2 47,47\n\n2,20 2,47 40,40  # via\n' > "$T/queries.txt"
"$BOLT" query "$R" "$J" --queries "$T/queries.txt" --obstacles "$T/obs.yaml" --json > "$T/b.jsonl" && ok || bad "batch failed"
python3 - "$T/b.jsonl" "$SRC" <<'PY' && ok || bad "batch JSON"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert len(lines) == 3 and lines[-1]["summary"]["queries"] == 2 and lines[-1]["summary"]["solved"] == 2, lines[-1]
for q in lines[:2]:
    assert q["solved"], q
    for x, y in q["path"]:   # no path state inside an added box
        assert not (27 <= x <= 35 and 39 <= y <= 47) and not (37 <= x <= 41 and 29 <= y <= 35), (x, y)
PY
"$BOLT" query "$R" "$J" --queries "$T/queries.txt" --obstacles "$T/obs.yaml" > "$T/b.txt" && ok || bad "batch text failed"
grep -q "solved 2 of 2 queries" "$T/b.txt" && ok || bad "batch summary: $(cat "$T/b.txt")"
# an impossible query is a failure (exit 1), not bad input
printf 'boxes:\n  - {x: [0, 49], y: [24, 26]}\n' > "$T/wall.yaml"
"$BOLT" query "$R" "$J" --from 2,2 --to 2,47 --obstacles "$T/wall.yaml" --repair-samples 300 > "$T/w.txt"
[ $? -eq 1 ] && grep -q "not solved" "$T/w.txt" && ok || bad "walled-off query: $(cat "$T/w.txt")"

# bad queries
expect_bad "start outside the bounds" "--from" "$BOLT" query "$R" "$J" --from 60,2 --to 47,47
expect_bad "goal in collision" "--to" "$BOLT" query "$R" "$J" --from 2,2 --to 6,2
expect_bad "via of the wrong dimension" "--via" "$BOLT" query "$R" "$J" --from 2,2 --via 2,47,1 --to 47,47
expect_bad "second via in collision" "--via 2" "$BOLT" query "$R" "$J" --from 2,2 --via 2,47 --via 6,2 --to 47,47
expect_bad "not a number" "--from" "$BOLT" query "$R" "$J" --from 2,x --to 47,47
expect_bad "start inside an added box" "in collision (with the added obstacles)" \
    "$BOLT" query "$R" "$J" --from 30,42 --to 47,47 --obstacles "$T/obs.yaml"
expect_bad "no query" "--queries" "$BOLT" query "$R" "$J"
expect_bad "both forms" "--queries" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --queries "$T/queries.txt"
expect_bad "--from without --to" "--to" "$BOLT" query "$R" "$J" --from 2,2
expect_bad "bad time limit" "--time-limit" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --time-limit 0
expect_bad "search weight below 1" "--search-weight" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --search-weight 0.9
expect_bad "quick weight below 1" "--quick-weight" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --quick-weight 0.9
printf '2,2 47,47\n2,2 47\n' > "$T/bad1.txt"
expect_bad "batch line of the wrong dimension" "line 2: goal" "$BOLT" query "$R" "$J" --queries "$T/bad1.txt"
printf '2,2\n' > "$T/bad2.txt"
expect_bad "batch line without a goal" "line 1" "$BOLT" query "$R" "$J" --queries "$T/bad2.txt"
printf '2,2 60,60\n' > "$T/bad3.txt"
expect_bad "batch goal outside" "line 1: goal" "$BOLT" query "$R" "$J" --queries "$T/bad3.txt"
expect_bad "missing batch file" "--queries" "$BOLT" query "$R" "$J" --queries "$T/none.txt"
printf 'boxes:\n  - {x: [1, 2], z: [3, 4]}\n' > "$T/o1.yaml"
expect_bad "obstacle with an unknown key" "boxes[0].z" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --obstacles "$T/o1.yaml"
printf 'boxes:\n  - {x: [5, 2], y: [3, 4]}\n' > "$T/o2.yaml"
expect_bad "obstacle range reversed" "boxes[0].x" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --obstacles "$T/o2.yaml"
printf '{"boxes": [{"x": [1, 2], "y": [70, 80]}]}\n' > "$T/o3.json"
expect_bad "obstacle outside the map (JSON)" "boxes[0].y" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --obstacles "$T/o3.json"
expect_bad "missing obstacle file" "--obstacles" "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --obstacles "$T/none.yaml"
printf '<scene/>\n' > "$T/scene.xml"
expect_bad "--scene on a map job" "--scene: works on robot jobs only" \
    "$BOLT" query "$R" "$J" --from 2,2 --to 47,47 --scene "$T/scene.xml"

finish query
