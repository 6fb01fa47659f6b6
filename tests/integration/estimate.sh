#!/usr/bin/env bash
# End-to-end: `bolt estimate` (issue 13) on the repository's jobs: the figures and their
# arithmetic, the prediction against the real tile phase of a small arm job, bad input.
# Usage: estimate.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# A 6-joint job without lattice edges, predicted against the real tile phase (within 2x): its
# default lattice (body-centred, every valid point kept), and the cubic one thinned at Delta.
sed -e "s#\.\./\.\./robots#$SRC/robots#g" -e '/lattice_edges/d' -e '/switches:/d' -e 's/spacing: 1.5 .*/spacing: 0.9/' \
    -e 's/max_samples: .*/max_samples: 1/' "$SRC/jobs/arm6/arm6-small.yaml" >"$TMP/centred.yaml"
sed -e 's/^lattice:/lattice:\n  pattern: cubic/' "$TMP/centred.yaml" >"$TMP/thin.yaml"
grep -q '^  pattern: cubic' "$TMP/thin.yaml" || bad "thin.yaml: no lattice section"
for v in centred thin; do
    "$BOLT" estimate "$TMP/$v.yaml" --json >"$TMP/e-$v.json" 2>"$TMP/err" && ok || bad "estimate $v: $(cat "$TMP/err")"
    "$BOLT" build "$TMP/$v.yaml" --out "$TMP/$v.h5" --progress none --json >"$TMP/b-$v.json" 2>"$TMP/err" && ok ||
        bad "build $v: $(cat "$TMP/err")"
done
python3 - "$TMP/e-thin.json" "$TMP/b-thin.json" "$TMP/e-centred.json" "$TMP/b-centred.json" <<'PY' && ok || bad "estimate against the build"
import json, math, sys
e, b, ec, bc = (json.load(open(f)) for f in sys.argv[1:])
l, lc = b["lattice"], bc["lattice"]
assert e["dimension"] == 6 and e["stretch"] == 3.0 and e["lattice_thin"] == 1.0, e
assert e["lattice_pattern"] == l["pattern"] == "cubic", (e, l)
assert ec["lattice_thin"] == 0.0 and ec["lattice_pattern"] == lc["pattern"] == "body_centred", (ec, lc)
for est, lat in ((e, l), (ec, lc)):
    assert est["lattice_points"] == lat["points"], (est["lattice_points"], lat["points"])   # exact
    for key, real in (("lattice_valid", lat["valid"]), ("lattice_kept", lat["vertices"])):
        assert 0.5 <= est[key] / real <= 2.0, (key, est[key], real)
assert l["vertices"] < l["valid"], l
assert lc["vertices"] == lc["valid"], lc  # not thinned
# 2^(d-1) = 32 times fewer points, give or take the odd counts along each joint
assert 20 * lc["points"] < l["points"] < 40 * lc["points"], (l["points"], lc["points"])
# Delta balls: free volume over (2 Delta)^d / d!
d, delta = e["dimension"], e["delta"]
assert abs(e["delta_balls"] - e["volume"] * e["valid_fraction"] / ((2 * delta) ** d / math.factorial(d))) < 1e-6 * e["delta_balls"]
assert e["state_check_us"] > 0 and e["motion_check_us"] > 0 and e["tile_phase_seconds"] > 0
PY
"$BOLT" estimate "$SRC/jobs/paper/level3-2d.yaml" >"$TMP/e.txt" 2>"$TMP/err" && grep -q 'Delta balls' "$TMP/e.txt" &&
    grep -q 'lattice points' "$TMP/e.txt" && ok || bad "estimate text: $(cat "$TMP/e.txt" "$TMP/err")"

expect_refused "missing job" "nothere.yaml" "$BOLT" estimate "$TMP/nothere.yaml"
sed -e 's/delta_fraction: 0.15/delta_fraction: 7/' "$TMP/thin.yaml" >"$TMP/bad.yaml"
expect_refused "bad job value" "algorithm.delta_fraction" "$BOLT" estimate "$TMP/bad.yaml"
sed -e "s#\.\./\.\./robots#$SRC/robots#g" -e 's#urdf: .*arm6.urdf#urdf: /nonexistent/arm.urdf#' "$SRC/jobs/arm6/arm6-small.yaml" >"$TMP/nourdf.yaml"
expect_refused "missing urdf" "nourdf.yaml: space.robot.urdf: cannot open /nonexistent/arm.urdf" \
    "$BOLT" estimate "$TMP/nourdf.yaml"
expect_refused "too few samples" "--samples" "$BOLT" estimate "$TMP/thin.yaml" --samples 5

finish estimate
