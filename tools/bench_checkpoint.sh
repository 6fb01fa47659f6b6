#!/usr/bin/env bash
# Checkpoint cost on a roadmap of more than 1M vertices (issue 5): the 6-DOF arm6-beta lattice
# (jobs/arm6/arm6-beta.yaml) cut to its first TILES tiles. Prints the final checkpoint's write
# time and size, the overhead of periodic checkpoints (measured at a short interval against a
# build that writes only at the end, in the same script, and projected to the default 300 s),
# and the time to resume (load + restore) from the 1M-vertex checkpoint.
# Also the time from SIGTERM to exit (checkpoint written) while that build continues.
#   tools/bench_checkpoint.sh [BOLT] [TILES] [SHORT_INTERVAL] [RESULTS.json]
set -eu
BOLT=${1:-build/tools/bolt}
TILES=${2:-5500}
SHORT=${3:-30}
JSON=${4:-}
SRC=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
sed "s|\.\./\.\./robots|$SRC/robots|" "$SRC/jobs/arm6/arm6-beta.yaml" >"$TMP/job.yaml"
printf 'budget:\n  max_tiles: %s\n' "$TILES" >>"$TMP/job.yaml"
now() { date +%s.%N; }

run() {  # out interval max_overhead -> wall seconds; events in $TMP/$1.err
    local t0 t1
    t0=$(now)
    "$BOLT" build "$TMP/job.yaml" --out "$TMP/$1.h5" --fresh --threads 2 --checkpoint-interval "$2" \
        --checkpoint-max-overhead "$3" --progress lines --json >"$TMP/$1.json" 2>"$TMP/$1.err"
    t1=$(now)
    echo "$t1 - $t0" | bc
}
wall_end=$(run end 0 1)
wall_short=$(run short "$SHORT" 1)        # every SHORT s, however long a write takes
wall_policy=$(run policy "$SHORT" 0.05)   # every SHORT s, stretched to keep writing within 5 %
resume=()
for i in 1 2 3; do
    t0=$(now)
    "$BOLT" build "$TMP/job.yaml" --out "$TMP/end.h5" --progress lines >/dev/null 2>"$TMP/resume$i.err"
    resume+=("$(echo "$(now) - $t0" | bc)")
done
# SIGTERM while the build continues past its budget (2000 more tiles), 10 s after it resumed.
sed "s/max_tiles: $TILES/max_tiles: $((TILES + 2000))/" "$TMP/job.yaml" >"$TMP/more.yaml"
"$BOLT" build "$TMP/more.yaml" --out "$TMP/end.h5" --progress lines >/dev/null 2>"$TMP/term.err" &
pid=$!
until grep -q '"event":"resume"' "$TMP/term.err" 2>/dev/null; do sleep 0.2; done
sleep 10
t0=$(now)
kill -TERM $pid
rc=0
wait $pid || rc=$?
term=$(echo "$(now) - $t0" | bc)
[ $rc -eq 75 ] || echo "warning: SIGTERM exit code $rc, expected 75"
/usr/bin/python3 - "$TMP" "$wall_end" "$wall_short" "$SHORT" "$term" "$JSON" "$wall_policy" "${resume[@]}" <<'PYEOF'
import json, sys, statistics
tmp, wall_end, wall_short, short = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
term, out_json, wall_policy = float(sys.argv[5]), sys.argv[6], float(sys.argv[7])
resumes = sorted(float(x) for x in sys.argv[8:])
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
per = (wall_short - wall_end) / max(1, len(ck_short) - len(ck_end))
print(f"wall cost of one periodic checkpoint: {per:.2f} s (the write itself: {w:.2f} s)")
ck_policy = [e for e in events("policy") if e["event"] == "checkpoint"]
print(f"build with max_overhead 0.05 (interval {short:g} s stretched): {wall_policy:.1f} s wall "
      f"({len(ck_policy)} checkpoints): measured overhead {100*(wall_policy-wall_end)/wall_end:+.1f} %")
print(f"projected overhead at the defaults (300 s, max_overhead 0.01) with this roadmap: "
      f"{100*per/max(300, 100*w):.2f} %")
res = [[e for e in events(f"resume{i}") if e["event"] == "resume"][0] for i in (1, 2, 3)]
inner = sorted(e["read_s"] + e["restore_s"] for e in res)
print(f"resume (read + verify the checkpoint, restore the builder): median {statistics.median(inner):.2f} s of "
      f"{', '.join(f'{x:.2f}' for x in inner)} (read {res[0]['read_s']:.2f} s, restore {res[0]['restore_s']:.2f} s in run 1)")
print(f"whole process (start, load the robot, resume, see the budget is reached, exit): median "
      f"{statistics.median(resumes):.2f} s")
term_ck = [e for e in events("term") if e["event"] == "checkpoint"]
term_v = [e for e in events("term") if e["event"] == "progress"]
print(f"SIGTERM to exit, checkpoint written: {term:.2f} s (last checkpoint {term_ck[-1]['bytes']/1e6:.1f} MB, "
      f"{term_ck[-1]['seconds']:.2f} s; {term_v[-1]['vertices'] if term_v else '?'} vertices)")
results = {
    "vertices": end["vertices"], "edges": end["edges"], "tiles": end["lattice"]["tiles_done"],
    "checkpoint_bytes": last["bytes"], "checkpoint_write_s": w,
    "wall_end_only_s": wall_end, "wall_short_interval_s": wall_short, "short_interval_s": short,
    "checkpoints_short": len(ck_short), "writing_s_short": sum(e["seconds"] for e in ck_short),
    "overhead_short_pct": 100 * (wall_short - wall_end) / wall_end,
    "wall_cost_per_checkpoint_s": per,
    "wall_policy_5pct_s": wall_policy, "checkpoints_policy": len(ck_policy),
    "overhead_policy_5pct_pct": 100 * (wall_policy - wall_end) / wall_end,
    "projected_overhead_defaults_pct": 100 * per / max(300, 100 * w),
    "resume_s": inner, "resume_process_s": resumes, "sigterm_to_exit_s": term,
}
if out_json:
    json.dump(results, open(out_json, "w"), indent=2)
    print(f"wrote {out_json}")
PYEOF
