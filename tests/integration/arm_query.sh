#!/usr/bin/env bash
# End-to-end tests of `bolt query` on a robot job (issue 6): robots/arm6 with the small job
# (jobs/arm6/arm6-small.yaml, seconds), one query, via points, a batch, the current scene
# (--scene, or the job's space.robot.scene) with a post that blocks the roadmap's path (lazy
# invalidation) and with walls that cut start from goal (a clean failure, exit 1), a roadmap
# of edited model files (a warning), and every bad input (exit 2, one line naming the flag,
# line, file or field, nothing on stdout). Needs only the repository.
# Usage: arm_query.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
expect_bad() { # DESCRIPTION NEEDLE CMD...: exit 2, one stderr line containing NEEDLE, empty stdout
    local what=$1 needle=$2
    shift 2
    "$@" >"$T/out" 2>"$T/err"
    local rc=$?
    if [ $rc -ne 2 ]; then bad "$what: exit $rc, expected 2 ($(cat "$T/err"))"; return; fi
    if [ "$(wc -l <"$T/err")" -ne 1 ]; then bad "$what: error is not one line: $(cat "$T/err")"; return; fi
    if [ -s "$T/out" ]; then bad "$what: wrote to stdout: $(cat "$T/out")"; return; fi
    grep -qF -- "$needle" "$T/err" && ok || bad "$what: error does not name '$needle': $(cat "$T/err")"
}

J="$T/arm6.yaml"
sed -e "s#\.\./\.\./robots#$SRC/robots#g" "$SRC/jobs/arm6/arm6-small.yaml" >"$J"
R="$T/arm6.h5"
"$BOLT" build "$J" --out "$R" --progress none >/dev/null || bad "build failed"

# The stretched arm (shoulder lift and elbow 0) swung by the pan joint from -2.5 to 2.5 rad.
S="-2.5,0,0,-1.5708,0,0"
G="2.5,0,0,-1.5708,0,0"
V="0,-1.5708,0,-1.5708,0,0"  # arm straight up

# one query, JSON: the same fields as for maps; states in the roadmap's joint order
"$BOLT" query "$R" "$J" --from "$S" --to "$G" --json >"$T/q.json" 2>"$T/err" && ok || bad "query failed: $(cat "$T/err")"
[ ! -s "$T/err" ] && ok || bad "query wrote to stderr: $(cat "$T/err")"
python3 - "$T/q.json" <<'PY' && ok || bad "query JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert set(j) == {"solved", "status", "start", "goal", "via", "length", "raw_length", "path", "raw_path",
                  "timings_ms", "searches", "invalidated_edges", "invalidated_vertices", "repair_draws",
                  "repair_vertices"}, sorted(j)
assert j["solved"] and j["status"] == "Exact solution", j
assert j["path"][0] == [-2.5, 0, 0, -1.5708, 0, 0] and j["path"][-1] == [2.5, 0, 0, -1.5708, 0, 0], j["path"]
assert all(len(p) == 6 for p in j["path"] + j["raw_path"]), j
assert abs(j["length"] - 5.0) < 1e-9, j["length"]  # the straight swing is free without a scene
assert set(j["timings_ms"]) == {"total", "connect", "search", "validate", "repair", "simplify"}, j
PY
"$BOLT" query "$R" "$J" --from "$S" --to "$G" >"$T/q.txt" && grep -q "^solved: length 5 " "$T/q.txt" && ok ||
    bad "text query: $(cat "$T/q.txt")"

# via point: on the path, in order
"$BOLT" query "$R" "$J" --from "$S" --via "$V" --to "$G" --json >"$T/v.json" && ok || bad "via query failed"
python3 - "$T/v.json" <<'PY' && ok || bad "via path"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["solved"] and j["via"] == [[0, -1.5708, 0, -1.5708, 0, 0]], j
i = j["path"].index([0, -1.5708, 0, -1.5708, 0, 0])
assert 0 < i < len(j["path"]) - 1, j["path"]
PY

# batch: one JSON line per query, then the summary
printf '# start [via ...] goal\n%s %s\n\n%s %s %s  # via\n%s %s\n' "$S" "$G" "$S" "$V" "$G" "$G" "$V" >"$T/queries.txt"
"$BOLT" query "$R" "$J" --queries "$T/queries.txt" --json >"$T/b.jsonl" && ok || bad "batch failed"
python3 - "$T/b.jsonl" <<'PY' && ok || bad "batch JSON"
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
assert len(lines) == 4 and lines[-1]["summary"]["queries"] == 3 and lines[-1]["summary"]["solved"] == 3, lines[-1]
assert [q["query"] for q in lines[:3]] == [0, 1, 2] and all(q["solved"] for q in lines[:3]), lines
PY
"$BOLT" query "$R" "$J" --queries "$T/queries.txt" >"$T/b.txt" && grep -q "solved 3 of 3 queries" "$T/b.txt" && ok ||
    bad "batch text: $(cat "$T/b.txt")"

# --scene: a 10 x 10 x 50 cm post 0.6 m from the base in the straight swing (at pan 0 the
# stretched arm points along -x); the lattice vertices of the swing are found in collision and
# the path detours (arm folded). No warning: a different scene is not a different model.
cat >"$T/post.xml" <<'XML'
<scene>
  <box name="post" size="0.1 0.1 0.5"><origin xyz="-0.6 0 0.25"/></box>
</scene>
XML
"$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/post.xml" --json >"$T/p.json" 2>"$T/err" && ok ||
    bad "query with a post failed: $(cat "$T/err")"
[ ! -s "$T/err" ] && ok || bad "query with --scene wrote to stderr: $(cat "$T/err")"
python3 - "$T/p.json" <<'PY' && ok || bad "post JSON"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["solved"], j
assert j["invalidated_vertices"] + j["invalidated_edges"] > 0, j
assert j["length"] > 5.0 + 1e-6, j["length"]
PY
# the same post as the job's own scene (space.robot.scene): the same detour, no warning
sed -e "s#^    motion_resolution#    scene: $T/post.xml\n    motion_resolution#" "$J" >"$T/post_job.yaml"
"$BOLT" query "$R" "$T/post_job.yaml" --from "$S" --to "$G" --json >"$T/pj.json" 2>"$T/err" && ok ||
    bad "job-scene query failed: $(cat "$T/err")"
[ ! -s "$T/err" ] && ok || bad "job-scene query wrote to stderr: $(cat "$T/err")"
python3 - "$T/p.json" "$T/pj.json" <<'PY' && ok || bad "job scene and --scene differ"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
assert b["solved"] and b["raw_path"] == a["raw_path"], (a["raw_path"], b["raw_path"])
PY
# --scene replaces the job's scene: without the post the straight swing is back
printf '<scene/>\n' >"$T/empty.xml"
"$BOLT" query "$R" "$T/post_job.yaml" --from "$S" --to "$G" --scene "$T/empty.xml" --json >"$T/e.json" && ok ||
    bad "empty scene query failed"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert abs(j['length'] - 5.0) < 1e-9, j" "$T/e.json" && ok ||
    bad "--scene did not replace the job's scene"

# walls in the plane y = 0 on both sides of the base (a 30 cm gap around its axis): the
# shoulder cannot swing from one side to the other, so the query is not solved: exit 1, no error
cat >"$T/walls.xml" <<'XML'
<scene>
  <box name="wall_minus_x" size="1.85 0.02 3"><origin xyz="-1.075 0 0.5"/></box>
  <box name="wall_plus_x" size="1.85 0.02 3"><origin xyz="1.075 0 0.5"/></box>
</scene>
XML
"$BOLT" query "$R" "$J" --from -1.5708,0,0,-1.5708,0,0 --to 1.5708,0,0,-1.5708,0,0 --scene "$T/walls.xml" \
    --repair-samples 300 >"$T/w.txt" 2>"$T/err"
[ $? -eq 1 ] && grep -q "^not solved" "$T/w.txt" && [ ! -s "$T/err" ] && ok ||
    bad "walled-off query: $(cat "$T/w.txt" "$T/err")"

# a roadmap built from other model bytes (here: a comment added to the URDF) is a warning
cp "$SRC/robots/arm6/arm6.urdf" "$T/edited.urdf"
echo '<!-- edited -->' >>"$T/edited.urdf"
sed -e "s#urdf: .*#urdf: $T/edited.urdf#" "$J" >"$T/edited.yaml"
"$BOLT" query "$R" "$T/edited.yaml" --from "$S" --to "$G" >"$T/out" 2>"$T/err" && ok || bad "edited-model query failed"
[ "$(wc -l <"$T/err")" -eq 1 ] && grep -q "warning: .*/roadmap@robot_model_hash" "$T/err" && ok ||
    bad "edited model: expected one warning line: $(cat "$T/err")"

# bad input
expect_bad "start outside the joint limits" "--from: outside the joint limits (shoulder_pan_joint" \
    "$BOLT" query "$R" "$J" --from 4,0,0,-1.5708,0,0 --to "$G"
expect_bad "goal in self collision" "--to: state is in collision: base_link hits wrist_1_link (self collision)" \
    "$BOLT" query "$R" "$J" --from "$S" --to 0,0,3.1,0,0,0
expect_bad "via in the scene" "--via: state is in collision: forearm_link hits the scene $T/post.xml" \
    "$BOLT" query "$R" "$J" --from "$S" --via 0,0,0,-1.5708,0,0 --to "$G" --scene "$T/post.xml"
expect_bad "start in the job's scene" "--from: state is in collision" \
    "$BOLT" query "$R" "$T/post_job.yaml" --from 0,0,0,-1.5708,0,0 --to "$G"
expect_bad "start of the wrong dimension" "--from: has 3 coordinates, the space has 6" \
    "$BOLT" query "$R" "$J" --from 1,2,3 --to "$G"
expect_bad "not a number" "--to" "$BOLT" query "$R" "$J" --from "$S" --to 2.5,0,x,0,0,0
printf '%s %s\n%s 1,2\n' "$S" "$G" "$S" >"$T/bad1.txt"
expect_bad "batch line of the wrong dimension" "bad1.txt: line 2: goal" "$BOLT" query "$R" "$J" --queries "$T/bad1.txt"
printf '%s %s\n0,0,3.1,0,0,0 %s\n' "$S" "$G" "$G" >"$T/bad2.txt"
expect_bad "batch start in self collision" "bad2.txt: line 2: start: state is in collision" \
    "$BOLT" query "$R" "$J" --queries "$T/bad2.txt"
printf '%s 0,0,0,-1.5708,0,0\n' "$S" >"$T/bad3.txt"
expect_bad "batch goal in the scene" "bad3.txt: line 1: goal: state is in collision: forearm_link hits the scene" \
    "$BOLT" query "$R" "$J" --queries "$T/bad3.txt" --scene "$T/post.xml"
expect_bad "missing scene file" "none.xml: --scene: cannot open" \
    "$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/none.xml"
printf '<scene><box name="post" size="0.1 0.1"/></scene>\n' >"$T/s1.xml"
expect_bad "box without three sizes" "s1.xml: <box> 'post' (line 1): size" \
    "$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/s1.xml"
printf '<scene>\n  <box name="post" size="0.1 0.1 0.1">\n</scene>\n' >"$T/s2.xml"
expect_bad "malformed XML" "s2.xml: line" "$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/s2.xml"
printf '<scene>\n  <cone name="c"/>\n</scene>\n' >"$T/s3.xml"
expect_bad "unknown element" "s3.xml: <cone> 'c' (line 2)" \
    "$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/s3.xml"
printf '<scene>\n  <box name="p" size="1 1 1"><origin xyz="1 2"/></box>\n</scene>\n' >"$T/s4.xml"
expect_bad "origin with two numbers" "s4.xml: <box> 'p' (line 2) origin xyz" \
    "$BOLT" query "$R" "$J" --from "$S" --to "$G" --scene "$T/s4.xml"
printf 'boxes: []\n' >"$T/o.yaml"
expect_bad "--obstacles on a robot job" "--obstacles: works on map jobs only" \
    "$BOLT" query "$R" "$J" --from "$S" --to "$G" --obstacles "$T/o.yaml"
sed -e "s#group: arm#joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint]#" "$J" >"$T/arm3.yaml"
expect_bad "roadmap of other joints" "arm6.h5: /roadmap/joint_names" \
    "$BOLT" query "$R" "$T/arm3.yaml" --from 0,0,0 --to 1,0,0

finish arm_query
