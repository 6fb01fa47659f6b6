#!/usr/bin/env bash
# Query time of two bolt binaries on one roadmap: `bolt verify ROADMAP JOB --json` with each,
# alternating (base first, then the other way round), REPEATS times each, the same query pairs
# (the job's seed). Writes OUT.json: every run's blocked and random figures, and per binary the
# median over its runs of the Bolt planner's blocked p50 / p95, of its mean search and smoothing
# times, and of RRTConnect's blocked p50 (the same code in both binaries: the machine's control).
# The ratios printed are base / new (above 1: the new binary is faster).
#   tools/bench_verify_ab.sh BASE_BOLT NEW_BOLT ROADMAP JOB OUT.json [REPEATS] [verify flags...]
# e.g. the flags "--reference-runs 1 --time-limit 0.5 --coverage-samples 10" for shorter runs
# (the pairs no planner solves then cost 0.5 s each instead of 3 x 2 s).
set -euo pipefail
BASE="$1"; NEW="$2"; ROADMAP="$3"; JOB="$4"; OUT="$5"; REPEATS="${6:-3}"
shift $(( $# < 6 ? $# : 6 ))
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for bin in "$BASE" "$NEW"; do
    [ -x "$bin" ] || { echo "bench_verify_ab: $bin: not an executable" >&2; exit 2; }
done
for r in $(seq 1 "$REPEATS"); do
    order=("base:$BASE" "new:$NEW")
    (( r % 2 == 0 )) && order=("new:$NEW" "base:$BASE")
    for entry in "${order[@]}"; do
        name="${entry%%:*}"; bin="${entry#*:}"
        "$bin" verify "$ROADMAP" "$JOB" --json "$@" > "$TMP/$name-$r.json"
        python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['blocked']; print('bench_verify_ab: run', sys.argv[2], sys.argv[3], 'blocked p50', round(b['bolt_p50_ms'],3), 'ms, rrt p50', round(b['rrt_p50_ms'],3), 'ms')" \
            "$TMP/$name-$r.json" "$r" "$name"
    done
done
python3 - "$TMP" "$REPEATS" "$BASE" "$NEW" "$ROADMAP" "$JOB" "$OUT" "$*" <<'PY'
import json, os, statistics, sys
tmp, repeats, base, new, roadmap, job, out, flags = sys.argv[1:9]
runs = {"base": [], "new": []}
for name in runs:
    for r in range(1, int(repeats) + 1):
        runs[name].append(json.load(open(os.path.join(tmp, f"{name}-{r}.json"))))
def fig(v):
    b = v["blocked"]
    return {"blocked_p50_ms": b["bolt_p50_ms"], "blocked_p95_ms": b["bolt_p95_ms"],
            "blocked_search_mean_ms": b["bolt_mean_ms"]["search"],
            "blocked_simplify_mean_ms": b["bolt_mean_ms"]["simplify"], "blocked_solved": b["solved"],
            "blocked_queries": b["queries"], "blocked_mean_smoothed_ratio": b["mean_smoothed_ratio"],
            "rrt_blocked_p50_ms": b["rrt_p50_ms"], "random_p50_ms": v["random"]["bolt_p50_ms"],
            "random_solved": v["random"]["solved"]}
per = {name: [fig(v) for v in vs] for name, vs in runs.items()}
med = {name: {k: statistics.median(f[k] for f in fs) for k in fs[0]} for name, fs in per.items()}
ratio = {k: (med["base"][k] / med["new"][k] if med["new"][k] else None)
         for k in ("blocked_p50_ms", "blocked_p95_ms", "blocked_search_mean_ms", "blocked_simplify_mean_ms",
                   "rrt_blocked_p50_ms", "random_p50_ms")}
doc = {"base": base, "new": new, "roadmap": roadmap, "job": job, "repeats": int(repeats), "verify_flags": flags,
       "runs": per, "median": med, "base_over_new": ratio}
json.dump(doc, open(out, "w"), indent=2, sort_keys=True)
for k, x in ratio.items():
    print(f"bench_verify_ab: {k}: base {med['base'][k]:.3f}, new {med['new'][k]:.3f}, base/new {x:.3f}")
PY
