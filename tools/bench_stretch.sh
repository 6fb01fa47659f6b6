#!/usr/bin/env bash
# The stretch trade-off (issue 13): for t in {1.5, 2, 3} and the computed t of the maps, the
# roadmap's vertices, edges and path lengths against the reference, on the paper's level3 and
# level5 maps (2-D and 3-D, grid-Dijkstra optimum) and on the UR5 in its work cell (a build of a
# fixed number of samples, so the roadmap does not depend on the machine's speed; verified with
# bolt verify against the straight motion or the best RRTConnect run).
#   tools/bench_stretch.sh BOLT OUT.json [UR5_SAMPLES]    (UR5 part needs ../shared; 0 skips it)
# MAPS="level3-2d level5-2d" (environment) picks the maps; MAPS="" runs the UR5 part alone.
set -euo pipefail
BOLT="$1"; OUT="$2"; UR5_SAMPLES="${3:-400000}"
SRC="$(cd "$(dirname "$0")/.." && pwd)"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
: >"$TMP/rows.jsonl"
row() {  # KIND NAME T JOB ROADMAP VERIFY_JSON BUILD_JSON
    python3 - "$@" >>"$TMP/rows.jsonl" <<'PY'
import json, sys
kind, name, t, job, h5, vj, bj = sys.argv[1:]
v, b = json.load(open(vj)), json.load(open(bj))
r = {"kind": kind, "space": name, "t": t, "t_value": b["stretch"], "vertices": b["vertices"], "edges": b["edges"],
     "build_seconds": b["seconds"], "status": b["status"], "samples": b["samples"]}
if kind == "map":
    r.update(success=v["success_rate"], raw_ratio=v["mean_raw_ratio"], smoothed_ratio=v["mean_smoothed_ratio"],
             within_bound=v["within_bound"] / max(1, v["solved"]))
else:
    for s in ("random", "blocked"):
        g = v[s]
        r[s] = {k: g[k] for k in ("queries", "solved", "solvable_success_rate", "mean_raw_ratio",
                                   "mean_smoothed_ratio", "within_bound", "with_reference", "bolt_p50_ms")}
print(json.dumps(r))
PY
}
set_stretch() {  # JOB T: the job with algorithm.stretch set to T
    if grep -q '^  stretch:' "$1"; then sed "s/^  stretch: .*/  stretch: $2/" "$1"
    else sed "s/^algorithm:/algorithm:\n  stretch: $2/" "$1"; fi
}
for map in ${MAPS-level3-2d level5-2d level3-3d level5-3d}; do
    for t in 1.5 2 3 auto; do
        job="$SRC/jobs/paper/.stretch-$map-$t.yaml"
        set_stretch "$SRC/jobs/paper/$map.yaml" "$t" >"$job"
        "$BOLT" build "$job" --out "$TMP/m.h5" --fresh --progress none --json >"$TMP/b.json"
        "$BOLT" verify "$TMP/m.h5" "$job" --json >"$TMP/v.json"
        rm -f "$job"
        row map "$map" "$t" "$job" "$TMP/m.h5" "$TMP/v.json" "$TMP/b.json"
        echo "bench_stretch: $map t=$t: $(tail -1 "$TMP/rows.jsonl")"
    done
done
UR5="$SRC/jobs/shared/ur5-cell.yaml"
if [ "$UR5_SAMPLES" != 0 ] && [ -e "$SRC/../shared/robots/ur5" ]; then
    for t in 1.5 2 3; do
        job="$SRC/jobs/shared/.stretch-ur5-$t.yaml"
        set_stretch "$UR5" "$t" >"$job"
        printf 'budget:\n  max_samples: %s\n' "$UR5_SAMPLES" >>"$job"
        "$BOLT" build "$job" --out "$TMP/u.h5" --fresh --progress none --json >"$TMP/b.json"
        "$BOLT" verify "$TMP/u.h5" "$job" --queries 300 --blocked 60 --reference-runs 2 --coverage-samples 200 \
            --time-limit 0.5 --json >"$TMP/v.json"
        rm -f "$job"
        row arm ur5-cell "$t" "$job" "$TMP/u.h5" "$TMP/v.json" "$TMP/b.json"
        echo "bench_stretch: ur5 t=$t: $(tail -1 "$TMP/rows.jsonl")"
    done
else
    echo "bench_stretch: UR5 part skipped (../shared/robots/ur5 absent or UR5_SAMPLES=0)"
fi
python3 -c "import json,sys; json.dump([json.loads(l) for l in open(sys.argv[1])], open(sys.argv[2],'w'), indent=1)" \
    "$TMP/rows.jsonl" "$OUT"
echo "bench_stretch: wrote $OUT"
