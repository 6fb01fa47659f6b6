#!/usr/bin/env bash
# Checkpoint overhead at the default settings on a long build (issue 5: "at most 2 % of build
# time at the default interval"). The coarse 6-DOF job jobs/arm6/arm6.yaml keeps adding vertices
# for hours; it is run twice at 2 threads on the same work:
#   1. "off": periodic checkpoints off (--checkpoint-interval 0; the end-of-phase and final
#      writes stay), stopped by budget.max_seconds = SECONDS;
#   2. "defaults": checkpoint.interval 300 s and max_overhead 0.01 (the defaults), stopped by
#      budget.max_samples = the samples run 1 reached.
# Both must end with the same roadmap (content hash), so the wall-time difference is the cost of
# the periodic checkpoints. Prints both wall times, the overhead and every checkpoint written.
#   tools/bench_checkpoint_long.sh [BOLT] [SECONDS] [RESULTS.json]
set -eu
BOLT=${1:-build/tools/bolt}
SECONDS_BUDGET=${2:-1800}
JSON=${3:-}
SRC=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
sed "s|\.\./\.\./robots|$SRC/robots|" "$SRC/jobs/arm6/arm6.yaml" >"$TMP/base.yaml"
now() { date +%s.%N; }

cp "$TMP/base.yaml" "$TMP/off.yaml"
printf 'budget:\n  max_seconds: %s\n' "$SECONDS_BUDGET" >>"$TMP/off.yaml"
t0=$(now)
"$BOLT" build "$TMP/off.yaml" --out "$TMP/off.h5" --fresh --threads 2 --checkpoint-interval 0 \
    --progress lines --json >"$TMP/off.json" 2>"$TMP/off.err"
wall_off=$(echo "$(now) - $t0" | bc)
samples=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/off.json")
if [ "$samples" -eq 0 ]; then
    echo "bench_checkpoint_long: $SECONDS_BUDGET s ended inside the tile phase; give more seconds" >&2
    exit 2
fi

cp "$TMP/base.yaml" "$TMP/defaults.yaml"
printf 'budget:\n  max_samples: %s\n' "$samples" >>"$TMP/defaults.yaml"
t0=$(now)
"$BOLT" build "$TMP/defaults.yaml" --out "$TMP/defaults.h5" --fresh --threads 2 \
    --progress lines --json >"$TMP/defaults.json" 2>"$TMP/defaults.err"
wall_def=$(echo "$(now) - $t0" | bc)

/usr/bin/python3 - "$TMP" "$wall_off" "$wall_def" "$JSON" "$SECONDS_BUDGET" <<'PYEOF'
import json, sys
tmp, wall_off, wall_def, out_json, budget = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
def events(name):
    return [json.loads(l) for l in open(f"{tmp}/{name}.err") if l.startswith("{")]
off, dflt = json.load(open(f"{tmp}/off.json")), json.load(open(f"{tmp}/defaults.json"))
ck_off = [e for e in events("off") if e["event"] == "checkpoint"]
ck_def = [e for e in events("defaults") if e["event"] == "checkpoint"]
same = off["content_hash"] == dflt["content_hash"]
print(f"work: {off['samples']} samples after the lattice, {off['vertices']} vertices, {off['edges']} edges "
      f"(roadmaps {'identical' if same else 'DIFFER'}: {off['content_hash']} / {dflt['content_hash']})")
print(f"periodic checkpoints off: {wall_off:.1f} s wall, {len(ck_off)} checkpoints (end of phase, final)")
print(f"defaults (300 s, max_overhead 0.01): {wall_def:.1f} s wall, {len(ck_def)} checkpoints, "
      f"{len(ck_def) - len(ck_off)} of them periodic")
for e in ck_def:
    print(f"  write {e['writes']}: {e['bytes']/1e6:.1f} MB in {e['seconds']:.2f} s ({e['status']})")
overhead = 100 * (wall_def - wall_off) / wall_off
print(f"overhead of the periodic checkpoints at the defaults: {overhead:+.2f} % of build time (goal <= 2 %)")
if out_json:
    json.dump({"seconds_budget": float(budget), "samples": off["samples"], "vertices": off["vertices"],
               "edges": off["edges"], "same_roadmap": same, "wall_off_s": wall_off, "wall_defaults_s": wall_def,
               "checkpoints_off": len(ck_off), "checkpoints_defaults": len(ck_def),
               "writes_defaults": [{"bytes": e["bytes"], "seconds": e["seconds"]} for e in ck_def],
               "overhead_pct": overhead}, open(out_json, "w"), indent=2)
    print(f"wrote {out_json}")
PYEOF
