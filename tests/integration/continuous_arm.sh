#!/usr/bin/env bash
# End to end: continuous joints (robots/arm6c, jobs/arm6/arm6c-small.yaml). The build gives one
# roadmap at 1 and 2 threads, and stopped by SIGTERM and resumed; the file flags the continuous columns (h5py reads
# /roadmap/continuous) and `bolt info` lists them; a query across the seam of the shoulder pan
# joint goes the short way round (0.28 rad, not 6); `bolt verify` solves random and blocked
# pairs with every path re-checked; `bolt export --format ompl` writes the compound joint space
# and refuses a real vector space for it; the roadmap is refused for the job of the same arm
# with revolute joints (robots/arm6). Needs only the repository.
# Usage: continuous_arm.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
PY=/usr/bin/python3  # Debian's python3-h5py is for the system interpreter
T=$(mktemp -d)
TMP=$T
trap 'rm -rf "$T"' EXIT

J="$T/arm6c.yaml"
sed -e "s#\.\./\.\./robots#$SRC/robots#g" "$SRC/jobs/arm6/arm6c-small.yaml" >"$J"
R="$T/c.h5"
"$BOLT" build "$J" --out "$R" --threads 2 --progress none >/dev/null || bad "build (2 threads) failed"
"$BOLT" build "$J" --out "$T/c1.h5" --threads 1 --progress none >/dev/null || bad "build (1 thread) failed"
h2=$(hash_of "$R")
h1=$(hash_of "$T/c1.h5")
[ -n "$h2" ] && [ "$h1" = "$h2" ] && ok || bad "1 and 2 threads differ: $h1 $h2"

# Stopped by SIGTERM (a checkpoint, exit 75) and resumed: the uninterrupted roadmap.
S="$T/s.h5"
"$BOLT" build "$J" --out "$S" --threads 1 --progress none >/dev/null 2>&1 &
pid=$!
sleep 0.6
kill -TERM $pid 2>/dev/null
wait $pid
rc=$?
if [ $rc -eq 75 ]; then
    ok
    "$BOLT" build "$J" --out "$S" --threads 2 --progress none >/dev/null || bad "resume failed"
else
    # Ended before SIGTERM came (exit 0), or, on a loaded machine, killed before it could catch
    # it (exit 143, nothing written): build again (resumes or starts) so the check below holds.
    echo "note: the build exited $rc, not 75 (SIGTERM came too early or too late): built again"
    "$BOLT" build "$J" --out "$S" --threads 2 --progress none >/dev/null || bad "build after exit $rc failed"
fi
[ "$(hash_of "$S")" = "$h2" ] && ok || bad "stopped and resumed: hash $(hash_of "$S"), uninterrupted $h2"

"$BOLT" info "$R" | grep -qF "continuous (wrap round at +-pi): shoulder_pan_joint wrist_1_joint wrist_2_joint wrist_3_joint" &&
    ok || bad "info does not list the continuous joints: $("$BOLT" info "$R")"
$PY - "$R" <<'PY' && ok || bad "h5py: /roadmap/continuous or the seam edges"
import sys, math
import h5py
import numpy as np
with h5py.File(sys.argv[1], "r") as f:
    flags = f["/roadmap/continuous"][()]
    assert list(flags) == [1, 0, 0, 1, 1, 1], flags
    v = f["/roadmap/vertices"][()]
    e = f["/roadmap/edges"][()]
    w = f["/roadmap/edge_weights"][()]
    assert (np.abs(v[:, flags == 1]) <= math.pi).all()
    diff = np.abs(v[e[:, 0]] - v[e[:, 1]])
    arc = np.where(flags == 1, np.minimum(diff, 2 * math.pi - diff), diff)
    assert np.allclose(arc.sum(axis=1), w, rtol=0, atol=1e-12)  # weights are the shorter arcs
    assert (diff[:, flags == 1] > math.pi).any(), "no edge crosses the seam"
PY

# The stretched arm swung by the pan joint from 3 to -3 rad: 0.283 rad through pi (arm6: 6 rad).
"$BOLT" query "$R" "$J" --from "3,0,0,-1.5708,0,0" --to "-3,0,0,-1.5708,0,0" --json >"$T/q.json" 2>"$T/err" && ok ||
    bad "query failed: $(cat "$T/err")"
python3 - "$T/q.json" <<'PY' && ok || bad "query across the seam"
import json, math, sys
j = json.load(open(sys.argv[1]))
assert j["solved"], j
assert abs(j["length"] - (2 * math.pi - 6)) < 1e-9, j["length"]
assert all(abs(p[0]) <= math.pi for p in j["path"]), j["path"]
PY

"$BOLT" verify "$R" "$J" --queries 20 --blocked 5 --reference-runs 1 --coverage-samples 200 --time-limit 2 --json \
    >"$T/v.json" 2>"$T/err" && ok || bad "verify failed: $(cat "$T/err")"
python3 - "$T/v.json" <<'PY' && ok || bad "verify report: $(head -c 600 "$T/v.json")"
import json, sys
j = json.load(open(sys.argv[1]))
for g in (j["random"], j["blocked"]):
    assert g["recheck_failed"] == 0, g           # every returned path re-checked
    assert g["within_bound"] <= g["solved"], g
r = j["random"]
assert r["queries"] == 20 and r["solved"] >= 0.9 * r["queries"], r
PY

"$BOLT" export "$R" --format ompl --out "$T/c.ompl" >/dev/null && [ -s "$T/c.ompl" ] && ok || bad "ompl export"
expect_refused "real vector export of continuous joints" "/roadmap/continuous" \
    "$BOLT" export "$R" --format ompl --ompl-space real --out "$T/r.ompl"
[ ! -e "$T/r.ompl" ] && ok || bad "a refused export left a file"
expect_refused "unknown --ompl-space" "--ompl-space" "$BOLT" export "$R" --format ompl --ompl-space so3 --out "$T/x.ompl"
expect_refused "--ompl-space on csv" "--ompl-space" "$BOLT" export "$R" --format csv --ompl-space joints --out "$T/x"

# The same joint names with revolute joints (arm6): the roadmap is not for that arm.
J6="$T/arm6.yaml"
sed -e "s#\.\./\.\./robots#$SRC/robots#g" "$SRC/jobs/arm6/arm6-small.yaml" >"$J6"
expect_refused "continuous roadmap, revolute job" "/roadmap/continuous" \
    "$BOLT" query "$R" "$J6" --from "3,0,0,-1.5708,0,0" --to "-3,0,0,-1.5708,0,0"

finish continuous_arm
