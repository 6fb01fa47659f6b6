#!/usr/bin/env bash
# End-to-end: a composite roadmap (issue 13: 12 joints as two 6-joint roadmaps) on the
# repository's dual arm: each arm built on its own (ignore_passive_links), packed with
# `bolt compose`, verified with `bolt verify` (the parts' product searched, arm-arm collisions
# checked by the whole robot's checker); every bad input exits 2 with one line naming file and field.
# Usage: composite.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

part_job() {  # part_job SIDE
    cat <<JOB
name: dual_arm12-$1
space:
  robot:
    urdf: $SRC/robots/dual_arm12/dual_arm12.urdf
    srdf: $SRC/robots/dual_arm12/dual_arm12.srdf
    joints: [$1_shoulder_pan_joint, $1_shoulder_lift_joint, $1_elbow_joint, $1_wrist_1_joint, $1_wrist_2_joint, $1_wrist_3_joint]
    ignore_passive_links: true
    motion_resolution: 0.05
algorithm:
  name: bolt
  delta_fraction: 0.2
  max_failures: 400
  coverage_failures: 200
  switches:
    lattice: false
budget:
  max_samples: 6000
seed: 1
JOB
}
part_job left >"$TMP/left.yaml"
part_job right >"$TMP/right.yaml"
cat >"$TMP/both.yaml" <<JOB
name: dual_arm12-both
space:
  robot:
    urdf: $SRC/robots/dual_arm12/dual_arm12.urdf
    srdf: $SRC/robots/dual_arm12/dual_arm12.srdf
    group: both_arms
    motion_resolution: 0.05
algorithm:
  name: bolt
seed: 1
JOB
for side in left right; do
    "$BOLT" build "$TMP/$side.yaml" --out "$TMP/$side.h5" --progress none >/dev/null 2>"$TMP/err" && ok ||
        bad "build $side: $(cat "$TMP/err")"
done
"$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" "$TMP/right.h5" --out "$TMP/both.h5" --json >"$TMP/c.json" \
    2>"$TMP/err" && ok || bad "compose: $(cat "$TMP/err")"
python3 - "$TMP/c.json" <<'PY' && ok || bad "compose figures"
import json, sys
c = json.load(open(sys.argv[1]))
assert len(c["joint_names"]) == 12 and len(c["parts"]) == 2, c
assert c["vertices"] == sum(p["vertices"] for p in c["parts"]), c
assert all(n.startswith("left_") for n in c["parts"][0]["joint_names"]), c
assert len(c["content_hash"]) == 16, c
PY
# The same parts give the same composite.
"$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" "$TMP/right.h5" --out "$TMP/again.h5" --json >"$TMP/c2.json" 2>/dev/null
python3 -c 'import json,sys; a,b=(json.load(open(f)) for f in sys.argv[1:]); assert a["content_hash"]==b["content_hash"]' \
    "$TMP/c.json" "$TMP/c2.json" && ok || bad "compose is not deterministic"
"$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 40 --blocked 8 --reference-runs 2 --coverage-samples 100 \
    --time-limit 0.5 --json >"$TMP/v.json" 2>"$TMP/err" && ok || bad "verify: $(cat "$TMP/err")"
python3 - "$TMP/v.json" "$TMP/c.json" <<'PY' && ok || bad "verify figures: $(cat "$TMP/v.json")"
import json, sys
v, c = (json.load(open(f)) for f in sys.argv[1:])
assert v["composite"] is True and v["content_hash"] == c["content_hash"], v
r, b = v["random"], v["blocked"]
assert r["queries"] == 40 and b["queries"] >= 8, v
assert v["vertices"] == c["vertices"], v
assert abs(v["additive"] - 4 * sum(p["delta"] for p in v["parts"])) < 1e-9, v
for g in (r, b):
    assert g["recheck_failed"] == 0, g          # every path passes the whole robot's fine re-check
    assert g["within_bound"] <= g["solved"], g
    assert g["solved"] >= 1 and g["solvable_success_rate"] >= 0.75, g
assert 0 < v["coverage"] <= 1, v
PY
# Text output names the composite.
"$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 10 --blocked 1 --coverage-samples 20 >"$TMP/v.txt" 2>&1 &&
    grep -q "composite of 2 parts" "$TMP/v.txt" && ok || bad "text output: $(cat "$TMP/v.txt")"

# bolt query loads the composite: a query through a via point, solved or reported unsolved
# (exit 1), the path's ends the query's own states.
Q0=0,-1.2,1.2,0,0,0,0,-1.2,1.2,0,0,0
QV=0.6,-1.2,1.2,0,0,0,-0.6,-1.2,1.2,0,0,0
Q1=1.2,-1.0,1.0,0,0,0,-1.2,-1.0,1.0,0,0,0
"$BOLT" query "$TMP/both.h5" "$TMP/both.yaml" --from $Q0 --via $QV --to $Q1 --json >"$TMP/q.json" 2>"$TMP/err"
rc=$?
python3 - "$TMP/q.json" "$rc" "$Q0" "$Q1" <<'PY' && ok || bad "composite query (exit $rc): $(cat "$TMP/q.json" "$TMP/err")"
import json, sys
j = json.loads(open(sys.argv[1]).readline())
rc, q0, q1 = int(sys.argv[2]), [float(x) for x in sys.argv[3].split(",")], [float(x) for x in sys.argv[4].split(",")]
assert (rc == 0) == j["solved"] and rc in (0, 1), (rc, j)
if j["solved"]:
    assert j["path"][0] == q0 and j["path"][-1] == q1, j
    assert j["length"] <= j["raw_length"] + 1e-9, j
PY
expect_refused "a composite query of 6 values" "--from" \
    "$BOLT" query "$TMP/both.h5" "$TMP/both.yaml" --from 0,0,0,0,0,0 --to $Q1
expect_refused "a composite query with --scene" "--scene" \
    "$BOLT" query "$TMP/both.h5" "$TMP/both.yaml" --from $Q0 --to $Q1 --scene "$SRC/robots/scenes/ur5_cell.xml"
expect_refused "a composite query with --search-weight" "--search-weight" \
    "$BOLT" query "$TMP/both.h5" "$TMP/both.yaml" --from $Q0 --to $Q1 --search-weight 1.5

expect_refused "one part" "at least two" "$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" --out "$TMP/x.h5"
expect_refused "the same arm twice" "is also in part 0" \
    "$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" "$TMP/left.h5" --out "$TMP/x.h5"
# A part built for another robot: its model hash, in the part file.
"$BOLT" build "$SRC/jobs/arm6/arm6-small.yaml" --out "$TMP/arm6.h5" --progress none >/dev/null 2>&1
expect_refused "another robot's roadmap" "$TMP/arm6.h5: /roadmap@robot_model_hash" \
    "$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" "$TMP/arm6.h5" --out "$TMP/x.h5"
[ ! -e "$TMP/x.h5" ] && ok || bad "a refused compose wrote its output"
expect_refused "an unwritable output" "$TMP/nope/x.h5" \
    "$BOLT" compose "$TMP/both.yaml" "$TMP/left.h5" "$TMP/right.h5" --out "$TMP/nope/x.h5"
expect_refused "a scene on a composite" "--scene" \
    "$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 2 --scene "$SRC/robots/scenes/ur5_cell.xml"
expect_refused "a search weight on a composite" "--search-weight" \
    "$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 2 --search-weight 1.5
expect_refused "a quick weight on a composite" "--quick-weight" \
    "$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 2 --quick-weight 1.5
expect_refused "shortcut rounds on a composite" "--shortcut-rounds" \
    "$BOLT" verify "$TMP/both.h5" "$TMP/both.yaml" --queries 2 --shortcut-rounds 0
expect_refused "a composite of other joints" "/composite/joint_names" \
    "$BOLT" verify "$TMP/both.h5" "$SRC/jobs/arm6/arm6-small.yaml" --queries 2
head -c 5000 "$TMP/both.h5" >"$TMP/cut.h5"
expect_refused "a truncated composite" "$TMP/cut.h5" "$BOLT" verify "$TMP/cut.h5" "$TMP/both.yaml" --queries 2
printf 'name: x\nspace:\n  robot:\n    urdf: %s\n    ignore_passive_links: maybe\n' \
    "$SRC/robots/dual_arm12/dual_arm12.urdf" >"$TMP/badkey.yaml"
expect_refused "a bad ignore_passive_links" "space.robot.ignore_passive_links" \
    "$BOLT" build "$TMP/badkey.yaml" --out "$TMP/y.h5"
finish composite
