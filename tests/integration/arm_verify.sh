#!/usr/bin/env bash
# End-to-end: `bolt verify` on robot jobs (issue 13), on the small 6-DOF job of the repository:
# random and blocked query sets, JSON figures, --scene, the thinned lattice and t = 3 through the
# CLI, and every bad input (exit 2, one line naming file and field, nothing on stdout).
# Usage: arm_verify.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

JOB=$SRC/jobs/arm6/arm6-small.yaml
"$BOLT" build "$JOB" --out "$TMP/a.h5" --progress none >/dev/null 2>"$TMP/err" && ok || bad "build: $(cat "$TMP/err")"
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 60 --blocked 12 --reference-runs 2 --coverage-samples 200 --json \
    >"$TMP/v.json" 2>"$TMP/err" && ok || bad "verify: $(cat "$TMP/err")"
python3 - "$TMP/v.json" <<'PY' && ok || bad "verify figures"
import json, sys
v = json.load(open(sys.argv[1]))
r, b = v["random"], v["blocked"]
assert r["queries"] == 60, r
assert b["queries"] >= 12, b                     # drawn on until there are 12
assert v["pairs_drawn"] >= 60, v
assert v["stretch"] == 3.0, v                    # the d >= 4 default
assert v["roadmap_trusted"] is True, v           # built from these files, in this scene
for g in (v["random"], v["blocked"]):
    assert g["solved_with_reference"] <= g["with_reference"] and 0 <= g["solvable_success_rate"] <= 1, g
    assert set(g["bolt_mean_ms"]) == {"connect", "search", "validate", "repair", "simplify"}, g
assert abs(v["additive"] - 4 * v["delta"]) < 1e-9
assert 0.0 < v["coverage"] <= 1.0 and v["coverage_samples"] == 200, v
assert v["components"] >= 1 and v["largest_component"] <= v["vertices"], v
for g in (r, b):
    assert g["recheck_failed"] == 0, g
    assert g["solved"] >= 0.9 * g["queries"], g
    assert g["within_bound"] <= g["solved"], g
    assert g["mean_smoothed_ratio"] >= 0.5, g
    assert g["bolt_p50_ms"] > 0 and g["bolt_p95_ms"] >= g["bolt_p50_ms"], g
assert b["rrt_solved"] >= 1 and b["rrt_p50_ms"] > 0, b
assert b["with_reference"] == b["rrt_solved"], b
assert r["with_reference"] >= r["queries"] - b["queries"], r  # unblocked ones: the straight motion
sep = v["separation"]
assert (sep["bins"], sep["samples_per_bin"], sep["pair_bins"], sep["pair_samples"]) == (256, 1000, 32, 200), sep
assert sep["checks"] > 0 and sep["seconds"] >= 0, sep
for g in (r, b):
    assert g["separated_solved"] <= g["separated"] <= g["queries"], g
    assert 0 <= g["unseparated_success_rate"] <= 1, g
PY
# The same query set for the same seed; another seed, other queries.
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 60 --blocked 12 --reference-runs 2 --coverage-samples 200 --json \
    >"$TMP/v2.json" 2>/dev/null
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 60 --blocked 12 --reference-runs 2 --coverage-samples 200 --json \
    --seed 99 >"$TMP/v3.json" 2>/dev/null
python3 - "$TMP/v.json" "$TMP/v2.json" "$TMP/v3.json" <<'PY' && ok || bad "query sets by seed"
import json, sys
a, b, c = (json.load(open(f)) for f in sys.argv[1:])
key = lambda v: (v["pairs_drawn"], v["blocked"]["queries"], v["coverage"], v["random"]["mean_smoothed_ratio"] > 0)
assert key(a) == key(b), (key(a), key(b))
assert (a["pairs_drawn"], a["coverage"]) != (c["pairs_drawn"], c["coverage"]), (key(a), key(c))
PY
# A weighted search (--search-weight): the same query set, the bound w times the stretch bound.
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 60 --blocked 12 --reference-runs 2 --coverage-samples 200 --json \
    --search-weight 2 >"$TMP/vw.json" 2>"$TMP/err" && ok || bad "verify --search-weight: $(cat "$TMP/err")"
python3 - "$TMP/v.json" "$TMP/vw.json" <<'PY' && ok || bad "search weight figures"
import json, sys
a, w = (json.load(open(f)) for f in sys.argv[1:])
assert a["search_weight"] == 1 and w["search_weight"] == 2, (a["search_weight"], w["search_weight"])
assert (a["pairs_drawn"], a["blocked"]["queries"]) == (w["pairs_drawn"], w["blocked"]["queries"])
for g in (w["random"], w["blocked"]):
    assert g["recheck_failed"] == 0 and g["within_bound"] <= g["solved"], g
PY
# The quick search (the default, weight 1.5): every raw path within the unweighted bound, t x
# reference + 4 Delta (search_weight stays 1); with --quick-weight 1 the exact search alone.
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 60 --blocked 12 --reference-runs 2 --coverage-samples 200 --json \
    --quick-weight 1 --shortcut-rounds 1 >"$TMP/vq.json" 2>"$TMP/err" && ok || bad "verify --quick-weight: $(cat "$TMP/err")"
python3 - "$TMP/v.json" "$TMP/vq.json" <<'PY' && ok || bad "quick search figures"
import json, sys
q, e = (json.load(open(f)) for f in sys.argv[1:])
assert q["quick_weight"] == 1.5 and q["search_weight"] == 1, q["quick_weight"]
assert e["quick_weight"] == 1, e["quick_weight"]
assert (q["pairs_drawn"], q["blocked"]["queries"]) == (e["pairs_drawn"], e["blocked"]["queries"])
for g in (q["random"], q["blocked"]):
    # a kept quick path keeps the promise by itself; one searched again is the exact path
    assert g["within_bound"] >= g["solved_with_reference"] - g["quick_rejected"], g
for g in (e["random"], e["blocked"]):
    assert g["quick_rejected"] == 0, g
PY
# Text output: one row per set.
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 20 --blocked 2 --coverage-samples 50 >"$TMP/v.txt" 2>"$TMP/err" &&
    grep -q '^  random ' "$TMP/v.txt" && grep -q '^  blocked ' "$TMP/v.txt" && grep -q 'coverage estimate' "$TMP/v.txt" &&
    ok || bad "text output: $(cat "$TMP/v.txt" "$TMP/err")"
# In a scene: a wall right through the workspace blocks more straight motions.
cat >"$TMP/wall.xml" <<'XML'
<scene><box name="wall" size="0.05 2 2"><origin xyz="0.25 0 0.5"/></box></scene>
XML
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 40 --blocked 5 --coverage-samples 50 --scene "$TMP/wall.xml" --json \
    >"$TMP/vs.json" 2>"$TMP/err" && ok || bad "verify --scene: $(cat "$TMP/err")"
python3 - "$TMP/vs.json" <<'PY' && ok || bad "scene figures"
import json, sys
v = json.load(open(sys.argv[1]))
assert v["random"]["recheck_failed"] == 0 and v["blocked"]["recheck_failed"] == 0, v
assert v["roadmap_trusted"] is False, v          # another scene: edges checked lazily
PY
# Separated pairs: a floor under the arm leaves no valid state with the upper arm pointing down,
# and the shoulder lift's limits (+-pi) keep it from turning the other way: its range splits in
# two, and a pair with one state on each side is one no planner solves (RRTConnect does not).
cat >"$TMP/floor.xml" <<'XML'
<scene><box name="floor" size="4 4 0.1"><origin xyz="0 0 -0.06"/></box></scene>
XML
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 40 --blocked 5 --coverage-samples 20 --scene "$TMP/floor.xml" \
    --reference-runs 1 --time-limit 0.5 --json --records "$TMP/rec.csv" >"$TMP/vf.json" 2>"$TMP/err" && ok ||
    bad "verify on a floor: $(cat "$TMP/err")"
python3 - "$TMP/vf.json" "$TMP/rec.csv" <<'PY' && ok || bad "separated pairs on a floor"
import csv, json, sys
v = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
sep = v["separation"]
assert [b["joint"] for b in sep["bands"]] == ["shoulder_lift_joint"], sep
lo, hi = sep["bands"][0]["lo"], sep["bands"][0]["hi"]
assert 0 < lo < 0.5 and 2.6 < hi < 3.1416, sep      # pointing down (+pi/2) inside, horizontal outside
split = {" x ".join(p["joints"]) for p in sep["split_projections"]}
assert "shoulder_lift_joint" in split, split
b = v["blocked"]
assert b["separated"] >= 1 and b["separated_solved"] == 0, b
assert v["random"]["separated_solved"] == 0, v["random"]
# One row per query: the random set, then the blocked pairs drawn past it.
assert len(rows) == v["random"]["queries"] + b["queries"] - sum(int(r["blocked"]) for r in rows[:40]), len(rows)
for r in rows:
    s, g = float(r["start_shoulder_lift_joint"]), float(r["goal_shoulder_lift_joint"])
    apart = (s < lo and g > hi) or (s > hi and g < lo)
    assert (r["separated_by"] == "shoulder_lift_joint") == apart, r
    if apart:
        assert r["solved"] == "0" and r["rrt_runs_solved"] == "0" and r["blocked"] == "1", r
assert sum(r["separated_by"] != "" and r["blocked"] == "1" for r in rows) == b["separated"]
# The largest roadmap component each end sees, and the unsolved pairs with an end off the largest.
L = v["largest_component"]
for r in rows:
    assert 0 <= int(r["start_component"]) <= L and 0 <= int(r["goal_component"]) <= L, r
for g, inset in ((v["random"], lambda r: r["in_random_set"] == "1"), (b, lambda r: r["blocked"] == "1")):
    off = sum(inset(r) and r["solved"] == "0" and not r["separated_by"] and
              min(int(r["start_component"]), int(r["goal_component"])) < L for r in rows)
    assert g["unsolved_off_largest_component"] == off, (g, off)
PY
# A listed set of joints gets a grid of its own (here the only pair: automatic pairs off).
sed "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/fs.yaml"
printf 'verify:\n  separation_pair_samples: 0\n  separation_sets: [[elbow_joint, shoulder_lift_joint]]\n  separation_set_bins: 16\n' >>"$TMP/fs.yaml"
"$BOLT" verify "$TMP/a.h5" "$TMP/fs.yaml" --queries 20 --blocked 2 --coverage-samples 20 --scene "$TMP/floor.xml" \
    --reference-runs 1 --time-limit 0.2 --json >"$TMP/vfs.json" 2>"$TMP/err" &&
    python3 -c "
import json, sys
s = json.load(open(sys.argv[1]))['separation']
split = [' x '.join(p['joints']) for p in s['split_projections']]
assert split == ['shoulder_lift_joint', 'shoulder_lift_joint x elbow_joint'], split
assert s['set_bins'] == 16 and s['pair_samples'] == 0, s
assert s['sets'] == [['elbow_joint', 'shoulder_lift_joint']], s['sets']  # as the job lists them
" "$TMP/vfs.json" && ok || bad "separation_sets: $(cat "$TMP/err")"
# --separation-samples 0: no estimate, nothing separated.
"$BOLT" verify "$TMP/a.h5" "$JOB" --queries 20 --blocked 2 --coverage-samples 20 --scene "$TMP/floor.xml" \
    --reference-runs 1 --time-limit 0.2 --separation-samples 0 --json >"$TMP/vf0.json" 2>"$TMP/err" &&
    python3 -c "
import json, sys
v = json.load(open(sys.argv[1]))
assert v['separation']['bands'] == [] and v['separation']['checks'] == 0, v['separation']
assert v['random']['separated'] == 0 and v['blocked']['separated'] == 0
" "$TMP/vf0.json" && ok || bad "--separation-samples 0: $(cat "$TMP/err")"

# Bad input.
expect_refused "missing roadmap" "nothere.h5" "$BOLT" verify "$TMP/nothere.h5" "$JOB" --queries 5
printf 'not hdf5\n' >"$TMP/junk.h5"
expect_refused "not a roadmap" "junk.h5" "$BOLT" verify "$TMP/junk.h5" "$JOB" --queries 5
expect_refused "zero queries" "--queries" "$BOLT" verify "$TMP/a.h5" "$JOB" --queries 0
expect_refused "zero reference runs" "--reference-runs" "$BOLT" verify "$TMP/a.h5" "$JOB" --reference-runs 0
expect_refused "bad time limit" "--time-limit" "$BOLT" verify "$TMP/a.h5" "$JOB" --time-limit 0
expect_refused "search weight below 1" "--search-weight" "$BOLT" verify "$TMP/a.h5" "$JOB" --search-weight 0.5
expect_refused "quick weight below 1" "--quick-weight" "$BOLT" verify "$TMP/a.h5" "$JOB" --quick-weight 0.5
expect_refused "one separation bin" "--separation-bins" "$BOLT" verify "$TMP/a.h5" "$JOB" --separation-bins 1
expect_refused "records in no folder" "none/r.csv" "$BOLT" verify "$TMP/a.h5" "$JOB" --queries 3 --blocked 0 \
    --coverage-samples 1 --records "$TMP/none/r.csv"
[[ ! -e $TMP/none ]] && ok || bad "verify made a records folder on bad input"
# A stretch that is no promise (NaN; sealed again, so that the reader's own check sees it): refused
# by the reader, naming the attribute (the planner's quick search would take it).
/usr/bin/python3 - "$TMP/a.h5" "$TMP/nanstretch.h5" <<'PY'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f["/roadmap"].attrs["stretch"] = float("nan")
PY
/usr/bin/python3 "$SRC/tools/h5seal.py" "$TMP/nanstretch.h5"
expect_refused "a NaN stretch" "/roadmap@stretch" "$BOLT" verify "$TMP/nanstretch.h5" "$JOB" --queries 3
expect_refused "missing scene" "--scene" "$BOLT" verify "$TMP/a.h5" "$JOB" --scene "$TMP/none.xml"
printf '<scene><box name="b"/></scene>\n' >"$TMP/badscene.xml"
expect_refused "malformed scene" "badscene.xml" "$BOLT" verify "$TMP/a.h5" "$JOB" --scene "$TMP/badscene.xml"
sed 's/^  queries:.*//' "$JOB" >"$TMP/j.yaml"; printf 'verify:\n  reference_runs: 0\n' >>"$TMP/j.yaml"
sed -i "s#\.\./\.\./robots#$SRC/robots#g" "$TMP/j.yaml"
expect_refused "job reference_runs 0" "verify.reference_runs" "$BOLT" verify "$TMP/a.h5" "$TMP/j.yaml"
sed "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/k.yaml"; printf 'verify:\n  blocks: 3\n' >>"$TMP/k.yaml"
expect_refused "unknown verify key" "verify.blocks" "$BOLT" verify "$TMP/a.h5" "$TMP/k.yaml"
sed "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/sb.yaml"; printf 'verify:\n  separation_pair_bins: 1\n' >>"$TMP/sb.yaml"
expect_refused "job separation_pair_bins 1" "verify.separation_pair_bins" "$BOLT" verify "$TMP/a.h5" "$TMP/sb.yaml"
sed "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/ss.yaml"; printf 'verify:\n  separation_sets: [[wrist_1_joint, nojoint]]\n' >>"$TMP/ss.yaml"
expect_refused "separation set, unknown joint" "verify.separation_sets: 'nojoint' is not a planning joint" \
    "$BOLT" verify "$TMP/a.h5" "$TMP/ss.yaml"
# A model file the job names that is not there: the job's field, and the path.
sed "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/m.yaml"
sed -e 's#urdf: .*#urdf: /nonexistent/arm.urdf#' "$TMP/m.yaml" >"$TMP/nourdf.yaml"
expect_refused "missing urdf" "nourdf.yaml: space.robot.urdf: cannot open /nonexistent/arm.urdf" \
    "$BOLT" verify "$TMP/a.h5" "$TMP/nourdf.yaml"
expect_refused "build, missing urdf" "nourdf.yaml: space.robot.urdf: cannot open" \
    "$BOLT" build "$TMP/nourdf.yaml" --out "$TMP/nourdf.h5"
[[ ! -e $TMP/nourdf.h5 ]] && ok || bad "build wrote a file on a missing urdf"
sed -e 's#srdf: .*#srdf: /nonexistent/arm.srdf#' "$TMP/m.yaml" >"$TMP/nosrdf.yaml"
expect_refused "missing srdf" "nosrdf.yaml: space.robot.srdf: cannot open /nonexistent/arm.srdf" \
    "$BOLT" verify "$TMP/a.h5" "$TMP/nosrdf.yaml"
# A roadmap of another robot (the 12-joint dual arm's job) is refused by its joint count.
expect_refused "other robot" "/roadmap@dimension" "$BOLT" verify "$TMP/a.h5" "$SRC/jobs/dual_arm12/dual_arm12.yaml"
# A map roadmap with a robot job, and robot-only flags on a map job.
"$BOLT" build "$SRC/jobs/paper/level1-2d.yaml" --out "$TMP/m.h5" --progress none >/dev/null 2>&1
expect_refused "map roadmap, robot job" "/roadmap@dimension" "$BOLT" verify "$TMP/m.h5" "$JOB"
expect_refused "robot flag on a map job" "--blocked" "$BOLT" verify "$TMP/m.h5" "$SRC/jobs/paper/level1-2d.yaml" --blocked 3
expect_refused "records on a map job" "--records" "$BOLT" verify "$TMP/m.h5" "$SRC/jobs/paper/level1-2d.yaml" \
    --records "$TMP/r.csv"

# bolt render on an arm roadmap: three views of the tool positions over the links at a pose.
"$BOLT" render "$TMP/a.h5" --job "$JOB" --out "$TMP/arm.png" >/dev/null 2>"$TMP/err" &&
    [[ $(head -c 8 "$TMP/arm.png" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] && ok ||
    bad "render an arm roadmap: $(cat "$TMP/err")"
expect_refused "render: unknown pose" "--pose" "$BOLT" render "$TMP/a.h5" --job "$JOB" --out "$TMP/p.png" --pose nowhere
expect_refused "render: unknown link" "--link" "$BOLT" render "$TMP/a.h5" --job "$JOB" --out "$TMP/p.png" --link nolink
expect_refused "render: two arm roadmaps" "FILE" "$BOLT" render "$TMP/a.h5" "$TMP/a.h5" --job "$JOB" --out "$TMP/p.png"
[[ ! -e $TMP/p.png ]] && ok || bad "render wrote a picture on bad input"

# OMPL's SPARStwo as a roadmap file bolt verify reads (bolt spars2-ompl).
"$BOLT" spars2-ompl "$JOB" --out "$TMP/s.h5" --seconds 2 --json >"$TMP/s.json" 2>"$TMP/err" && ok ||
    bad "spars2-ompl: $(cat "$TMP/err")"
python3 - "$TMP/s.json" <<'PY' && ok || bad "spars2-ompl summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["algorithm"] == "ompl-spars2" and s["vertices"] > 0 and s["status"] in ("time cap", "complete"), s
assert 1.9 < s["seconds"] < 10, s
PY
"$BOLT" info "$TMP/s.h5" --json | python3 -c "import json,sys; d=json.load(sys.stdin); assert d['algorithm']=='ompl-spars2', d" &&
    ok || bad "spars2-ompl file metadata"
"$BOLT" verify "$TMP/s.h5" "$JOB" --queries 20 --blocked 2 --coverage-samples 20 --json >/dev/null 2>"$TMP/err" && ok ||
    bad "verify a SPARStwo roadmap: $(cat "$TMP/err")"
expect_refused "spars2-ompl zero seconds" "--seconds" "$BOLT" spars2-ompl "$JOB" --out "$TMP/z.h5" --seconds 0
expect_refused "spars2-ompl no folder" "--out" "$BOLT" spars2-ompl "$JOB" --out "$TMP/none/z.h5" --seconds 1
[[ ! -e $TMP/z.h5 ]] && ok || bad "spars2-ompl wrote a file on bad input"

finish arm_verify
