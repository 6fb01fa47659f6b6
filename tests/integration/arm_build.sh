#!/usr/bin/env bash
# End-to-end: arm builds through `bolt build` (issue 4). Needs only the repository.
# Usage: arm_build.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
expect_error() {  # NAME WORD CMD...: exit 2, one stderr line containing WORD, no output file
    local name=$1 word=$2; shift 2
    "$@" >"$TMP/out" 2>"$TMP/err"
    local rc=$? lines
    lines=$(wc -l <"$TMP/err")
    if [[ $rc -eq 2 && $lines -eq 1 ]] && grep -qF -- "$word" "$TMP/err" && [[ ! -e $TMP/bad.h5 ]]; then ok; else
        bad "$name: exit $rc, $lines stderr lines: $(cat "$TMP/err")"; fi
}
json_hash() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['content_hash'])" "$1"; }

# 1 and 2 threads: the same roadmap (tile phase and sampling phase).
JOB=$SRC/jobs/arm6/arm6-small.yaml
for t in 1 2; do
    if "$BOLT" build "$JOB" --out "$TMP/t$t.h5" --threads "$t" --json >"$TMP/t$t.json" 2>"$TMP/err"; then ok; else
        bad "build --threads $t: $(cat "$TMP/err")"; fi
done
h1=$(json_hash "$TMP/t1.json"); h2=$(json_hash "$TMP/t2.json")
[[ -n $h1 && $h1 == "$h2" ]] && ok || bad "1 vs 2 threads: $h1 vs $h2"
python3 - "$TMP/t2.json" <<'PY' && ok || bad "build summary"
import json, sys
d = json.load(open(sys.argv[1]))
l = d["lattice"]
assert d["status"] == "budget reached", d["status"]
assert l["tiles_done"] == l["tiles_total"] == 729, l
assert l["edges"] > 0 and l["vertices"] > 0 and d["samples"] == 20000, d
assert d["threads"] == 2
# From 4 joints on the interface and quality stretches default to t (docs/STRETCH.md).
assert d["stretch"] == 3.0 and d["interface_stretch"] == 3.0 and d["quality_stretch"] == 3.0, d
PY
# The file names its columns and its robot model.
"$BOLT" info "$TMP/t1.h5" --json >"$TMP/info.json" && ok || bad "info"
python3 - "$TMP/info.json" <<'PY' && ok || bad "info joint names / robot model"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["joint_names"] == ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                            "wrist_2_joint", "wrist_3_joint"], d["joint_names"]
assert d["robot_model"].endswith("robots/arm6/arm6.urdf") and len(d["robot_model_hash"]) == 16, d
assert d["space"] == "robot"
PY
if /usr/bin/python3 -c "import h5py" 2>/dev/null; then
    /usr/bin/python3 - "$TMP/t1.h5" <<'PY' && ok || bad "h5py joint_names"
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    names = [n.decode() for n in f["/roadmap/joint_names"][()]]
    assert names[0] == "shoulder_pan_joint" and len(names) == f["/roadmap/vertices"].shape[1], names
    assert f["/roadmap"].attrs["robot_model_hash"]
PY
else
    echo "SKIP: h5py not installed (system python3-h5py)"
fi

# A tile budget ends the build as "budget reached" and says how far it got.
sed -e "s#\.\./\.\./robots#$SRC/robots#g" -e 's/max_samples: 20000/max_tiles: 10/' "$JOB" >"$TMP/tiles.yaml"
"$BOLT" build "$TMP/tiles.yaml" --out "$TMP/tiles.h5" >"$TMP/out" 2>&1 && ok || bad "tile budget build"
grep -q "budget reached" "$TMP/out" && grep -q "10 of 729 tiles" "$TMP/out" && ok || bad "tile budget: $(cat "$TMP/out")"

# Bad robot jobs: one line naming the file and the field, exit 2, no output file.
w() { sed -e "s#\.\./\.\./robots#$SRC/robots#g" "$JOB" >"$TMP/$1.yaml"; }
w nourdf; sed -i '/urdf:/d' "$TMP/nourdf.yaml"
expect_error "missing urdf" "space.robot.urdf" "$BOLT" build "$TMP/nourdf.yaml" --out "$TMP/bad.h5"
w badgroup; sed -i 's/group: arm/group: legs/' "$TMP/badgroup.yaml"
expect_error "unknown group" "legs" "$BOLT" build "$TMP/badgroup.yaml" --out "$TMP/bad.h5"
w badspacing; sed -i 's/spacing: 1.5 .*/spacing: [1.0, 2.0]/' "$TMP/badspacing.yaml"
expect_error "spacing list length" "lattice.spacing" "$BOLT" build "$TMP/badspacing.yaml" --out "$TMP/bad.h5"
w negspacing; sed -i 's/spacing: 1.5 .*/spacing: -1/' "$TMP/negspacing.yaml"
expect_error "negative spacing" "lattice.spacing" "$BOLT" build "$TMP/negspacing.yaml" --out "$TMP/bad.h5"
w badtile; sed -i 's/tile_size: 2 .*/tile_size: 0/' "$TMP/badtile.yaml"
expect_error "zero tile size" "lattice.tile_size" "$BOLT" build "$TMP/badtile.yaml" --out "$TMP/bad.h5"
w badkey; printf 'parallel:\n  thread: 2\n' >>"$TMP/badkey.yaml"
expect_error "unknown parallel key" "parallel.thread" "$BOLT" build "$TMP/badkey.yaml" --out "$TMP/bad.h5"
w badurdf; printf '<robot name="x"><link name="a"/><joint name="j" type="revolute"><parent link="a"/></joint></robot>\n' >"$TMP/broken.urdf"
sed -i "s#urdf: .*#urdf: $TMP/broken.urdf#; /srdf:/d; /group:/d" "$TMP/badurdf.yaml"
expect_error "malformed urdf" "broken.urdf" "$BOLT" build "$TMP/badurdf.yaml" --out "$TMP/bad.h5"
w thinedges; sed -i 's/^lattice:/lattice:\n  thin: 1.0/' "$TMP/thinedges.yaml"  # arm6-small keeps lattice_edges on
expect_error "thinning with lattice edges" "lattice.thin" "$BOLT" build "$TMP/thinedges.yaml" --out "$TMP/bad.h5"
w badthin; sed -i 's/^lattice:/lattice:\n  thin: lots/' "$TMP/badthin.yaml"
expect_error "thin not a number" "lattice.thin" "$BOLT" build "$TMP/badthin.yaml" --out "$TMP/bad.h5"
w badpattern; sed -i 's/^lattice:/lattice:\n  pattern: hexagonal/' "$TMP/badpattern.yaml"
expect_error "unknown lattice pattern" "lattice.pattern" "$BOLT" build "$TMP/badpattern.yaml" --out "$TMP/bad.h5"
w centrededges; sed -i 's/^lattice:/lattice:\n  pattern: body_centred/' "$TMP/centrededges.yaml"  # lattice_edges on
expect_error "body-centred lattice with lattice edges" "lattice.pattern" "$BOLT" build "$TMP/centrededges.yaml" --out "$TMP/bad.h5"
w badquality; sed -i 's/^algorithm:/algorithm:\n  quality_stretch: 0.5/' "$TMP/badquality.yaml"
expect_error "quality stretch below 1" "algorithm.quality_stretch" "$BOLT" build "$TMP/badquality.yaml" --out "$TMP/bad.h5"
# A job's quality stretch is the one in use.
w quality2; sed -i 's/^algorithm:/algorithm:\n  quality_stretch: 2/' "$TMP/quality2.yaml"
sed -i 's/max_samples: 20000/max_tiles: 1/' "$TMP/quality2.yaml"
"$BOLT" build "$TMP/quality2.yaml" --out "$TMP/q2.h5" --json >"$TMP/q2.json" 2>"$TMP/err" &&
    python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['quality_stretch'] == 2.0" "$TMP/q2.json" && ok ||
    bad "quality_stretch: 2 not in use: $(cat "$TMP/err")"

# The lattice pattern: without lattice edges a 6-joint job's default is the body-centred lattice;
# a checkpoint of the cubic one resumes only under `lattice.pattern: cubic` (the pattern in use is
# part of the build identity), so a build is never continued with the other pattern.
w cubic; sed -i -e '/lattice_edges/d' -e '/switches:/d' -e 's/^lattice:/lattice:\n  pattern: cubic/' \
    -e 's/max_samples: 20000/max_tiles: 300/' "$TMP/cubic.yaml"
grep -v '^  pattern:' "$TMP/cubic.yaml" >"$TMP/auto.yaml"
"$BOLT" build "$TMP/cubic.yaml" --out "$TMP/pat.h5" --progress none --json >"$TMP/pat.json" 2>"$TMP/err" &&
    python3 -c "import json,sys; l=json.load(open(sys.argv[1]))['lattice']; assert l['pattern']=='cubic' and l['tiles_done']==300, l" \
    "$TMP/pat.json" && ok || bad "cubic tile budget: $(cat "$TMP/err")"
"$BOLT" build "$TMP/auto.yaml" --out "$TMP/pat.h5" --progress none >"$TMP/out" 2>"$TMP/err"
rc=$?
[[ $rc -ne 0 ]] && grep -q "another build" "$TMP/err" && [[ $(wc -l <"$TMP/err") -eq 1 ]] && ok ||
    bad "a cubic checkpoint resumed with the body-centred default: rc $rc, $(cat "$TMP/err")"
sed -i 's/max_tiles: 300/max_samples: 2000/' "$TMP/cubic.yaml"
"$BOLT" build "$TMP/cubic.yaml" --out "$TMP/pat.h5" --progress none --json >"$TMP/pat2.json" 2>"$TMP/err" &&
    python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['lattice']['tiles_done']==729 and d['samples']==2000, d" \
    "$TMP/pat2.json" && ok || bad "cubic checkpoint resumed as cubic: $(cat "$TMP/err")"
grep -v '^  pattern:' "$TMP/cubic.yaml" >"$TMP/auto.yaml"
"$BOLT" build "$TMP/auto.yaml" --out "$TMP/centred.h5" --progress none --json >"$TMP/c.json" 2>"$TMP/err" &&
    python3 - "$TMP/c.json" "$TMP/pat2.json" <<'PY' && ok || bad "body-centred default: $(cat "$TMP/err")"
import json, sys
c, k = (json.load(open(f)) for f in sys.argv[1:])
lc, lk = c["lattice"], k["lattice"]
assert lc["pattern"] == "body_centred" and lc["thin"] == 0.0 and lc["vertices"] == lc["valid"], lc
assert lk["thin"] == 1.0 and lk["points"] == 5 ** 6 and lc["points"] == 3 ** 6 + 2 ** 6, (lk, lc)
PY

finish arm_build
