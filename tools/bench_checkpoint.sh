#!/usr/bin/env bash
# Checkpoint cost on a roadmap of more than 1M vertices (issue 5): the 6-DOF arm6-beta lattice
# (jobs/arm6/arm6-beta.yaml) cut to its first TILES tiles. Prints the final checkpoint's write
# time and size, the overhead of periodic checkpoints (measured at a short interval against a
# build that writes only at the end, in the same script, and projected to the default 300 s),
# and the time to resume (load + restore) from the 1M-vertex checkpoint.
#   tools/bench_checkpoint.sh [BOLT] [TILES] [SHORT_INTERVAL]
set -eu
BOLT=${1:-build/tools/bolt}
TILES=${2:-5500}
SHORT=${3:-10}
SRC=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
sed "s|\.\./\.\./robots|$SRC/robots|" "$SRC/jobs/arm6/arm6-beta.yaml" >"$TMP/job.yaml"
printf 'budget:\n  max_tiles: %s\n' "$TILES" >>"$TMP/job.yaml"
now() { date +%s.%N; }

run() {  # out interval -> wall seconds; events in $TMP/$1.err
    local t0 t1
    t0=$(now)
    "$BOLT" build "$TMP/job.yaml" --out "$TMP/$1.h5" --fresh --threads 2 --checkpoint-interval "$2" \
        --progress lines --json >"$TMP/$1.json" 2>"$TMP/$1.err"
    t1=$(now)
    echo "$t1 - $t0" | bc
}
wall_end=$(run end 0)
wall_short=$(run short "$SHORT")
resume=()
for i in 1 2 3; do
    t0=$(now)
    "$BOLT" build "$TMP/job.yaml" --out "$TMP/end.h5" --progress lines >/dev/null 2>"$TMP/resume$i.err"
    resume+=("$(echo "$(now) - $t0" | bc)")
done
/usr/bin/python3 - "$TMP" "$wall_end" "$wall_short" "$SHORT" "${resume[@]}" <<'PYEOF'
import json, sys, statistics
tmp, wall_end, wall_short, short = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
resumes = sorted(float(x) for x in sys.argv[5:])
def events(name):
    return [json.loads(l) for l in open(f"{tmp}/{name}.err") if l.startswith("{")]
end = json.load(open(f"{tmp}/end.json"))
ck_end = [e for e in events("end") if e["event"] == "checkpoint"]
ck_short = [e for e in events("short") if e["event"] == "checkpoint"]
last = ck_end[-1]
w = last["seconds"]
print(f"roadmap: {end['vertices']} vertices, {end['edges']} edges, {end['lattice']['tiles_done']} tiles, status {end['status']}")
print(f"final checkpoint: {last['bytes']/1e6:.1f} MB, written in {w:.2f} s "
      f"({last['bytes']/1e6/w:.0f} MB/s); {last['bytes']/end['vertices']:.0f} B per vertex")
print(f"build writing only at the end: {wall_end:.1f} s wall ({len(ck_end)} checkpoints)")
print(f"build with a checkpoint every {short:g} s: {wall_short:.1f} s wall ({len(ck_short)} checkpoints, "
      f"{sum(e['seconds'] for e in ck_short):.1f} s writing)")
print(f"measured overhead at {short:g} s: {100*(wall_short-wall_end)/wall_end:+.1f} % "
      f"(writing time / build time: {100*sum(e['seconds'] for e in ck_short[:-1])/wall_end:.1f} %)")
print(f"projected overhead at the default 300 s with this roadmap (largest write / interval): {100*w/300:.2f} %")
res = [[e for e in events(f"resume{i}") if e["event"] == "resume"][0] for i in (1, 2, 3)]
inner = sorted(e["read_s"] + e["restore_s"] for e in res)
print(f"resume (read + verify the checkpoint, restore the builder): median {statistics.median(inner):.2f} s of "
      f"{', '.join(f'{x:.2f}' for x in inner)} (read {res[0]['read_s']:.2f} s, restore {res[0]['restore_s']:.2f} s in run 1)")
print(f"whole process (start, load the robot, resume, see the budget is reached, exit): median "
      f"{statistics.median(resumes):.2f} s")
PYEOF
