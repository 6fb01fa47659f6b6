# Shared by the CLI end-to-end scripts (source it after setting BOLT): pass/fail counters, the
# check helpers and the closing line.
#   ok                     count a passed check
#   bad MESSAGE...         count a failed one and print it
#   hash_of FILE           content hash of a roadmap file (bolt info --json)
#   finish NAME            print "NAME: P passed, F failed"; status 0 when nothing failed
#   expect_refused NAME WORD CMD...
#                          CMD exits 2 with one stderr line containing WORD and nothing on
#                          stdout (needs TMP)
#   arm6_job NAME          the start of a small 6-DOF job on robots/arm6 (needs SRC), ending
#                          inside its lattice: section (the caller may add lattice keys, then
#                          budget, checkpoint and seed)
pass=0
fail=0
ok() { pass=$((pass + 1)); }
bad() {
    echo "FAIL: $*"
    fail=$((fail + 1))
}
hash_of() { "$BOLT" info "$1" --json 2>/dev/null | python3 -c 'import json,sys; print(json.load(sys.stdin)["content_hash"])'; }
expect_refused() {
    local name=$1 word=$2; shift 2
    "$@" >"$TMP/refused.out" 2>"$TMP/refused.err"
    local rc=$? lines
    lines=$(wc -l <"$TMP/refused.err")
    if [[ $rc -eq 2 && $lines -eq 1 && ! -s $TMP/refused.out ]] && grep -qF -- "$word" "$TMP/refused.err"; then ok; else
        bad "$name: exit $rc, $lines stderr lines: $(cat "$TMP/refused.err")"; fi
}
finish() {
    echo "$1: $pass passed, $fail failed"
    [ "$fail" -eq 0 ]
}
arm6_job() {
    cat <<EOF
name: $1
space:
  robot:
    urdf: $SRC/robots/arm6/arm6.urdf
    srdf: $SRC/robots/arm6/arm6.srdf
    group: arm
    motion_resolution: 0.05
algorithm:
  name: bolt
  delta_fraction: 0.15
  max_failures: 300
  coverage_failures: 150
  switches:
    lattice_edges: true
lattice:
  spacing: 1.2     # 6 points per joint: 46656 points in 729 tiles
  tile_size: 2
EOF
}
