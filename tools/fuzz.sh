#!/usr/bin/env bash
# Fuzzing (issue 17): every reader of outside input under libFuzzer, ASan and UBSan.
#
#   tools/fuzz.sh SECONDS [TARGET...] [--json FILE]
#                     each target (default: all of tests/fuzz) for SECONDS; --json merges each
#                     target's figures into FILE (tools/fuzz_results.py; docs/bench/issue17)
#
# Builds the fuzz targets with clang (-DBOLT_FUZZ=ON, in BOLT_FUZZ_BUILD_DIR, default build-asan,
# the folder tools/sanitize.sh asan also uses), makes the seed corpora from the repository's own
# inputs (jobs, maps, robots, scenes, query and obstacle files, meshes, and roadmap, composite,
# checkpoint and spool files written by this build's `bolt`; ../shared/robots' URDFs, SRDFs and
# small meshes too when present), replays the kept regression inputs (tests/fuzz/regressions/
# TARGET/, which must all pass), then runs the targets, BOLT_FUZZ_PARALLEL at a time (default:
# the number of cores). Limits per input: 10 s (a hang), 2 GB of RSS and 1 GB in one allocation
# (an unbounded allocation); every one is a finding. The corpus each target grows is kept in
# BOLT_FUZZ_WORK (default BUILD/fuzz/corpus) for the next run. A finding's input is left in
# BUILD/fuzz/findings/TARGET/: fix the reader, then copy the input to tests/fuzz/regressions/
# TARGET/ (the plain test suite replays those too). Exit 0 only when no target found anything.
set -euo pipefail
SRC=$(cd "$(dirname "$0")/.." && pwd)
cd "$SRC"
usage() {
    echo "usage: tools/fuzz.sh SECONDS [TARGET...] [--json FILE]" >&2
    exit 2
}
[ $# -ge 1 ] || usage
SECS=$1
shift
if ! [[ $SECS =~ ^[0-9]+$ ]] || [ "$SECS" -lt 1 ]; then usage; fi
ALL=(fuzz_job fuzz_map fuzz_urdf fuzz_srdf fuzz_scene fuzz_queries fuzz_obstacles fuzz_mesh
    fuzz_roadmap_h5 fuzz_checkpoint_h5 fuzz_tile_spool)
CMDLINE="tools/fuzz.sh $SECS $*"
TARGETS=()
JSON=""
while [ $# -gt 0 ]; do
    case $1 in
    --json) [ $# -ge 2 ] || usage; JSON=$(realpath -m "$2"); shift 2 ;;
    -*) usage ;;
    *) TARGETS+=("$1"); shift ;;
    esac
done
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=("${ALL[@]}")
for t in "${TARGETS[@]}"; do
    [[ " ${ALL[*]} " == *" $t "* ]] || { echo "fuzz: no target '$t' (one of: ${ALL[*]})" >&2; exit 2; }
done
BUILD=${BOLT_FUZZ_BUILD_DIR:-build-asan}
JOBS=${BOLT_JOBS:-$(nproc)}
PAR=${BOLT_FUZZ_PARALLEL:-$(nproc)}
BUILD=$(realpath -m "$BUILD")
WORK=$(realpath -m "${BOLT_FUZZ_WORK:-$BUILD/fuzz/corpus}")
FIND=$BUILD/fuzz/findings
SHARED=${BOLT_SHARED_DIR:-$SRC/../shared}

command -v clang++ >/dev/null || { echo "fuzz: needs clang (tools/bootstrap.sh test installs it)" >&2; exit 2; }
cmake -S . -B "$BUILD" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBOLT_WERROR=ON -DBOLT_FUZZ=ON >/dev/null
cmake --build "$BUILD" -j "$JOBS" --target bolt_fuzz_targets bolt
BOLT=$BUILD/tools/bolt
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"
export LSAN_OPTIONS="suppressions=$SRC/tools/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$SRC/tools/sanitizers/ubsan.supp"

# --- seeds ---------------------------------------------------------------------------------
SEEDS=$BUILD/fuzz/seeds
rm -rf "$SEEDS"
mkdir -p "$SEEDS" "$WORK" "$FIND"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
seed_dir() { mkdir -p "$SEEDS/$1" && echo "$SEEDS/$1"; }
prefixed() {  # TARGET BYTE FILE NAME: the file behind one selector byte (octal)
    # shellcheck disable=SC2059 # the byte is the format on purpose
    { printf "\\$2"; cat "$3"; } >"$(seed_dir "$1")/$4"
}
small_files() {  # DIR MAXBYTES PATTERN...: regular files under DIR below MAXBYTES
    local dir=$1 max=$2
    shift 2
    [ -d "$dir" ] || return 0
    local args=() p
    for p in "$@"; do args+=(${args[@]:+-o} -iname "$p"); done
    find "$dir" -type f \( "${args[@]}" \) -size -"$max"c
}
have_shared=0
[ -d "$SHARED/robots" ] && have_shared=1
[ $have_shared -eq 1 ] || echo "fuzz: no $SHARED/robots: its URDFs, SRDFs and meshes are not in the seeds"

d=$(seed_dir fuzz_job)
find jobs -name '*.yaml' -print0 | while IFS= read -r -d '' f; do cp "$f" "$d/$(echo "$f" | tr / _)"; done
d=$(seed_dir fuzz_map)
cp robots/maps/paper/*.ppm "$d/"
printf 'P5\n4 3\n255\n\0\377\0\377\0\377\0\377\0\377\0\377' >"$d/p5.pgm"
printf 'P2\n# comment\n3 2\n15\n0 15 0\n15 0 15\n' >"$d/p2.pgm"
printf 'P6\n2 1\n255\n\377\377\377\0\0\0' >"$d/p6.ppm"
d=$(seed_dir fuzz_urdf)
cp robots/*/*.urdf "$d/"
d=$(seed_dir fuzz_srdf)
cp robots/*/*.srdf "$d/"
if [ $have_shared -eq 1 ]; then
    i=0
    while IFS= read -r f; do i=$((i + 1)); cp "$f" "$(seed_dir fuzz_urdf)/shared$i.urdf"; done \
        < <(small_files "$SHARED/robots" 400000 '*.urdf')
    while IFS= read -r f; do i=$((i + 1)); cp "$f" "$(seed_dir fuzz_srdf)/shared$i.srdf"; done \
        < <(small_files "$SHARED/robots" 400000 '*.srdf')
fi
d=$(seed_dir fuzz_scene)
cp robots/scenes/*.xml "$d/"
printf '\006%s\n' '# start [via ...] goal' '0,0,0,0,0,0 1,1,1,1,1,1' '0,-1.57,0,-1.57,0,0 0.5,0.5,0,0,0,0 1,1,1,1,1,1  # via' \
    >"$(seed_dir fuzz_queries)/arm6.txt"
printf '\001%s\n' '10.5,20 30,40.25' '' '1e1,2 3,4 5,6' >"$(seed_dir fuzz_queries)/map2d.txt"
printf 'boxes:\n  - {x: [1, 3], y: [2, 5]}\n  - x: [10, 63]\n    y: [0, 0]\n' >"$(seed_dir fuzz_obstacles)/two.yaml"
printf 'boxes: []\n' >"$(seed_dir fuzz_obstacles)/none.yaml"
# Meshes: selector byte 0 = .stl, 1 = .dae, 2 = .obj (tests/fuzz/fuzz_mesh.cpp).
cat >"$T/tri.stl" <<'EOF'
solid t
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
endsolid t
EOF
prefixed fuzz_mesh 000 "$T/tri.stl" ascii.stl
/usr/bin/python3 - "$T/bin.stl" <<'EOF'
import struct, sys
with open(sys.argv[1], "wb") as f:
    f.write(b"\0" * 80 + struct.pack("<I", 2))
    for tri in (((0, 0, 0), (1, 0, 0), (0, 1, 0)), ((0, 0, 1), (1, 0, 1), (0, 1, 1))):
        f.write(struct.pack("<3f", 0, 0, 1) + b"".join(struct.pack("<3f", *v) for v in tri) + b"\0\0")
EOF
prefixed fuzz_mesh 000 "$T/bin.stl" binary.stl
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\n' >"$T/t.obj"
prefixed fuzz_mesh 002 "$T/t.obj" tet.obj
cat >"$T/t.dae" <<'EOF'
<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit meter="1" name="meter"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries>
    <geometry id="g" name="g"><mesh>
      <source id="p"><float_array id="pa" count="9">0 0 0 1 0 0 0 1 0</float_array>
        <technique_common><accessor source="#pa" count="3" stride="3">
          <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
        </accessor></technique_common></source>
      <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
      <triangles count="1"><input semantic="VERTEX" source="#v" offset="0"/><p>0 1 2</p></triangles>
    </mesh></geometry>
  </library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n">
    <instance_geometry url="#g"/></node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
EOF
prefixed fuzz_mesh 001 "$T/t.dae" tri.dae
if [ $have_shared -eq 1 ]; then
    i=0
    while IFS= read -r f; do
        i=$((i + 1))
        case "${f,,}" in *.stl) b=000 ;; *.dae) b=001 ;; *) b=002 ;; esac
        prefixed fuzz_mesh $b "$f" "shared$i.${f##*.}"
    done < <(small_files "$SHARED/robots" 64000 '*.stl' '*.dae' '*.obj')
fi
# HDF5 and spool files, written by this build's bolt (selector byte 0/1: tests/fuzz/*_h5.cpp).
cat >"$T/map.yaml" <<EOF
name: fuzz-seed-map
space:
  map: $SRC/robots/maps/paper/level1.ppm
  dimension: 2
algorithm:
  name: bolt
  max_failures: 300
  coverage_failures: 100
seed: 1
EOF
"$BOLT" build "$T/map.yaml" --out "$T/map.h5" --progress none >/dev/null
prefixed fuzz_roadmap_h5 000 "$T/map.h5" map.h5
prefixed fuzz_checkpoint_h5 000 "$T/map.h5" map-full.h5
prefixed fuzz_checkpoint_h5 001 "$T/map.h5" map-summary.h5
part_job() {  # SIDE
    cat <<EOF
name: fuzz-seed-$1
space:
  robot:
    urdf: $SRC/robots/dual_arm12/dual_arm12.urdf
    srdf: $SRC/robots/dual_arm12/dual_arm12.srdf
    joints: [$1_shoulder_pan_joint, $1_shoulder_lift_joint, $1_elbow_joint, $1_wrist_1_joint, $1_wrist_2_joint, $1_wrist_3_joint]
    ignore_passive_links: true
    motion_resolution: 0.1
algorithm:
  name: bolt
  delta_fraction: 0.3
  max_failures: 50
  coverage_failures: 25
  switches:
    lattice: false
budget:
  max_samples: 300
seed: 1
EOF
}
for side in left right; do
    part_job $side >"$T/$side.yaml"
    "$BOLT" build "$T/$side.yaml" --out "$T/$side.h5" --progress none >/dev/null
done
cat >"$T/both.yaml" <<EOF
name: fuzz-seed-both
space:
  robot:
    urdf: $SRC/robots/dual_arm12/dual_arm12.urdf
    srdf: $SRC/robots/dual_arm12/dual_arm12.srdf
    group: both_arms
algorithm:
  name: bolt
seed: 1
EOF
"$BOLT" compose "$T/both.yaml" "$T/left.h5" "$T/right.h5" --out "$T/both.h5" >/dev/null
prefixed fuzz_roadmap_h5 001 "$T/both.h5" composite.h5
cat >"$T/spool.yaml" <<EOF
name: fuzz-seed-spool
space:
  robot:
    urdf: $SRC/robots/arm6/arm6.urdf
    srdf: $SRC/robots/arm6/arm6.srdf
    group: arm
    motion_resolution: 0.1
algorithm:
  name: bolt
  delta_fraction: 0.15
lattice:
  spacing: 1.2
  tile_size: 2
  spool: true
budget:
  max_tiles: 3
seed: 3
EOF
rc=0
"$BOLT" build "$T/spool.yaml" --out "$T/spool.h5" --progress none >/dev/null 2>&1 || rc=$?
[ -s "$T/spool.h5.tiles" ] || { echo "fuzz: the spool seed build (exit $rc) left no spool" >&2; exit 1; }
{ cat "$T/spool.h5.tiles"; printf '\003'; } >"$(seed_dir fuzz_tile_spool)/three.tiles"
prefixed fuzz_checkpoint_h5 000 "$T/spool.h5" interrupted-full.h5
prefixed fuzz_checkpoint_h5 001 "$T/spool.h5" interrupted-summary.h5

# --- regressions, then the runs ------------------------------------------------------------
for t in "${TARGETS[@]}"; do
    reg=tests/fuzz/regressions/$t
    if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
        "$BUILD/tests/fuzz/$t" -runs=0 "$reg"/* >"$T/$t.reg.log" 2>&1 ||
            { tail -n 30 "$T/$t.reg.log" >&2; echo "fuzz: $t fails on a kept regression input" >&2; exit 1; }
        echo "fuzz: $t: $(find "$reg" -type f | wc -l) regression inputs pass"
    fi
done
# shellcheck disable=SC2317 # max_len and run_one run under xargs
max_len() { case $1 in fuzz_mesh | fuzz_*_h5 | fuzz_tile_spool | fuzz_urdf) echo 200000 ;; *) echo 20000 ;; esac; }
LOGS=$BUILD/fuzz/logs
mkdir -p "$LOGS"
# shellcheck disable=SC2317
run_one() {  # TARGET
    local t=$1
    mkdir -p "$WORK/$t" "$FIND/$t"
    local rc=0
    (cd "$T" && TMPDIR="$T" "$BUILD/tests/fuzz/$t" -max_total_time="$SECS" -timeout=10 -rss_limit_mb=2048 \
        -malloc_limit_mb=1024 -max_len="$(max_len "$t")" -print_final_stats=1 -artifact_prefix="$FIND/$t/" \
        "$WORK/$t" "$SEEDS/$t") >"$LOGS/$t.log" 2>&1 || rc=$?
    local runs
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$LOGS/$t.log" | tail -n 1)
    local found
    found=$(find "$FIND/$t" -type f | wc -l)
    if [ "$rc" -eq 0 ] && [ "$found" -eq 0 ]; then
        echo "fuzz: $t: ${runs:-?} inputs in $SECS s, corpus $(find "$WORK/$t" -type f | wc -l), no finding"
    else
        echo "fuzz: $t: FINDING (exit $rc) after ${runs:-?} inputs: $(grep -m1 -E 'ERROR|SUMMARY|bad refusal|Timeout|out-of-memory|malloc' "$LOGS/$t.log" || echo see the log)"
        echo "fuzz:   input kept in $FIND/$t/, log $LOGS/$t.log"
        return 1
    fi
}
export -f run_one max_len
export SECS SRC BUILD WORK FIND SEEDS LOGS T
echo "fuzz: ${#TARGETS[@]} targets, $SECS s each, $PAR at a time"
status=0
printf '%s\n' "${TARGETS[@]}" | xargs -P "$PAR" -I{} bash -c 'run_one {}' || status=1
[ -n "$JSON" ] && /usr/bin/env python3 "$SRC/tools/fuzz_results.py" "$JSON" "$SECS" "$CMDLINE" "$BUILD/fuzz" "${TARGETS[@]}"
[ $status -eq 0 ] && echo "fuzz: ${#TARGETS[@]} targets, no finding"
exit $status
