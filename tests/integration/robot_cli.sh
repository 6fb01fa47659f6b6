#!/usr/bin/env bash
# End-to-end test of `bolt robot-info` and `bolt acm`.
# Usage: robot_cli.sh BOLT_COMMAND SOURCE_DIR SHARED_DIR
# BOLT_COMMAND is the bolt executable.
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$2
SHARED=$3/robots
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

# expect_ok NAME CMD...: exit code 0
expect_ok() {
    local name=$1; shift
    if "$@" >"$TMP/out" 2>"$TMP/err"; then ok; else bad "$name (exit $?): $(head -3 "$TMP/err")"; fi
}
# expect_error NAME WORD CMD...: exit code 2, exactly one line on stderr, containing WORD
expect_error() {
    local name=$1 word=$2; shift 2
    "$@" >"$TMP/out" 2>"$TMP/err"
    local rc=$?
    local lines
    lines=$(wc -l <"$TMP/err")
    if [[ $rc -eq 2 && $lines -eq 1 ]] && grep -qF -- "$word" "$TMP/err"; then
        ok
    else
        bad "$name: exit $rc, $lines stderr lines: $(cat "$TMP/err")"
    fi
}

# Our models.
for m in arm6/arm6 dual_arm12/dual_arm12; do
    expect_ok "robot-info $m" "$BOLT" robot-info "$SRC/robots/$m.urdf" --srdf "$SRC/robots/$m.srdf" --samples 200
    grep -q "named state home: free" "$TMP/out" && ok || bad "$m home not free"
    expect_ok "robot-info --json $m" "$BOLT" robot-info "$SRC/robots/$m.urdf" --json --samples 50
    grep -q '"microseconds_per_configuration"' "$TMP/out" && ok || bad "$m json"
    expect_ok "acm $m" "$BOLT" acm "$SRC/robots/$m.urdf" --srdf "$SRC/robots/$m.srdf" --out "$TMP/$(basename $m).srdf"
    # The committed SRDF is what `bolt acm` writes with the default options.
    cmp -s "$TMP/$(basename $m).srdf" "$SRC/robots/$m.srdf" && ok || bad "$m.srdf differs from bolt acm output"
done
expect_ok "robot-info --chain" "$BOLT" robot-info "$SRC/robots/dual_arm12/dual_arm12.urdf" --chain torso_link:left_tool0 --samples 10
grep -q "planning variables: 6" "$TMP/out" && ok || bad "chain gives 6 variables"

# The real third-party models.
if [[ -d "$SHARED" ]]; then
    while read -r urdf srdf; do
        expect_ok "robot-info $urdf" "$BOLT" robot-info "$SHARED/$urdf" --srdf "$SHARED/$srdf" --samples 20
        expect_ok "acm $urdf" "$BOLT" acm "$SHARED/$urdf" --out "$TMP/acm.srdf" --samples 200
        grep -q 'reason="Adjacent"' "$TMP/acm.srdf" && ok || bad "acm $urdf has no adjacent pairs"
    done <<'LIST'
ur5/ur5_robot.urdf ur5/ur5_joint_limited_robot.srdf
ur5/ur5_joint_limited_robot.urdf ur5/ur5_joint_limited_robot.srdf
panda/panda.urdf panda/panda.srdf
panda/erd_primitive/panda_collision.urdf panda/erd_primitive/panda.srdf
yumi/yumi.urdf yumi/yumi.srdf
baxter/baxter.urdf baxter/baxter_manipulation.srdf
baxter/baxter_stl.urdf baxter/baxter_manipulation.srdf
dual_ur5/dual_ur5.urdf dual_ur5/dual_ur5.srdf
LIST
elif [ "${BOLT_REQUIRE_SHARED:-}" = 1 ]; then
    bad "../shared/robots not present, and BOLT_REQUIRE_SHARED=1 (CI): the third-party models must be tested"
else
    echo "../shared/robots not present: third-party models skipped"
fi

# Bad input: one line naming file and element, exit code 2.
ARM=$SRC/robots/arm6/arm6.urdf
printf '<robot name="x">\n  <link name="a">\n</robot>\n' >"$TMP/malformed.urdf"
expect_error "malformed XML" "malformed.urdf: line" "$BOLT" robot-info "$TMP/malformed.urdf"
sed 's|<cylinder radius="0.075" length="0.06"/>|<mesh filename="package://nowhere/base.stl"/>|' "$ARM" >"$TMP/missing_mesh.urdf"
expect_error "missing mesh" "link 'base_link' collision mesh 'package://nowhere/base.stl'" "$BOLT" robot-info "$TMP/missing_mesh.urdf"
sed '0,/<limit [^>]*>/s|<limit [^>]*>||' "$ARM" >"$TMP/nolimit.urdf"
expect_error "joint without limits" "joint 'shoulder_pan_joint'" "$BOLT" acm "$TMP/nolimit.urdf" --out "$TMP/x.srdf"
cat >"$TMP/mimic.urdf" <<'XML'
<robot name="c"><link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j2"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="j1"/></joint>
</robot>
XML
expect_error "mimic cycle" "mimic cycle" "$BOLT" robot-info "$TMP/mimic.urdf"
sed 's|link2="shoulder_link"|link2="no_such_link"|' "$SRC/robots/arm6/arm6.srdf" >"$TMP/unknown_link.srdf"
expect_error "unknown SRDF link" "unknown_link.srdf: <disable_collisions> link2='no_such_link'" "$BOLT" robot-info "$ARM" --srdf "$TMP/unknown_link.srdf"
sed 's|name="elbow_joint"|name="knee_joint"|' "$SRC/robots/arm6/arm6.srdf" >"$TMP/unknown_joint.srdf"
expect_error "unknown SRDF joint" "joint 'knee_joint'" "$BOLT" robot-info "$ARM" --srdf "$TMP/unknown_joint.srdf"
expect_error "chain that does not connect" "chain 'left_tool0' -> 'right_tool0'" "$BOLT" robot-info "$SRC/robots/dual_arm12/dual_arm12.urdf" --chain left_tool0:right_tool0
expect_error "missing file" "nothere.urdf" "$BOLT" robot-info "$TMP/nothere.urdf"
cat >"$TMP/table.xml" <<'XML'
<scene><box name="table" size="2 2 0.04"><origin xyz="0 0 -0.05"/></box></scene>
XML
expect_ok "robot-info --scene" "$BOLT" robot-info "$ARM" --srdf "$SRC/robots/arm6/arm6.srdf" --scene "$TMP/table.xml" --samples 50
grep -q "obstacles: 1" "$TMP/out" && ok || bad "scene obstacle count"
echo '<scene><box name="t" size="1 1"/></scene>' >"$TMP/bad_scene.xml"
expect_error "bad scene" "bad_scene.xml: <box> 't'" "$BOLT" robot-info "$ARM" --scene "$TMP/bad_scene.xml"

finish robot_cli
