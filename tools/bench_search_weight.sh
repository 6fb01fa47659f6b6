#!/usr/bin/env bash
# The A* weight's trade-off on one roadmap (BoltPlannerOptions::searchWeight, issue 13):
# `bolt verify ROADMAP JOB --json --search-weight W` for each W in WEIGHTS, REPEATS rounds, the
# weights' order reversed every other round, the same query pairs (the job's seed) every time.
# Writes OUT.json: every run's figures and per weight the median over its runs of the blocked
# p50 / p95, the mean search and smoothing times, RRTConnect's blocked p50 (the same code at
# every weight: the machine's control), and the solved counts, raw and smoothed path ratios and
# paths within the (weighted) stretch bound, which do not change between runs of one weight.
#   tools/bench_search_weight.sh BOLT ROADMAP JOB OUT.json "1 1.5 2" [REPEATS] [verify flags...]
set -euo pipefail
BOLT="$1"; ROADMAP="$2"; JOB="$3"; OUT="$4"; WEIGHTS="$5"; REPEATS="${6:-3}"
shift $(( $# < 6 ? $# : 6 ))
[ -x "$BOLT" ] || { echo "bench_search_weight: $BOLT: not an executable" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
read -r -a ws <<<"$WEIGHTS"
for r in $(seq 1 "$REPEATS"); do
    order=("${ws[@]}")
    if (( r % 2 == 0 )); then
        order=(); for (( i=${#ws[@]}-1; i>=0; i-- )); do order+=("${ws[i]}"); done
    fi
    for w in "${order[@]}"; do
        "$BOLT" verify "$ROADMAP" "$JOB" --json --search-weight "$w" "$@" > "$TMP/w$w-$r.json"
        python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['blocked']; print('bench_search_weight: run', sys.argv[2], 'weight', sys.argv[3], 'blocked p50', round(b['bolt_p50_ms'],3), 'ms, rrt p50', round(b['rrt_p50_ms'],3), 'ms')" \
            "$TMP/w$w-$r.json" "$r" "$w"
    done
done
python3 - "$TMP" "$REPEATS" "$BOLT" "$ROADMAP" "$JOB" "$OUT" "$*" "${ws[@]}" <<'PY'
import json, os, statistics, sys
tmp, repeats, bolt, roadmap, job, out, flags = sys.argv[1:8]
weights = sys.argv[8:]
def fig(v):
    b, r = v["blocked"], v["random"]
    return {"blocked_p50_ms": b["bolt_p50_ms"], "blocked_p95_ms": b["bolt_p95_ms"],
            "blocked_search_mean_ms": b["bolt_mean_ms"]["search"],
            "blocked_simplify_mean_ms": b["bolt_mean_ms"]["simplify"],
            "rrt_blocked_p50_ms": b["rrt_p50_ms"], "random_p50_ms": r["bolt_p50_ms"],
            "blocked_solved": b["solved"], "blocked_queries": b["queries"], "blocked_with_reference": b["with_reference"],
            "random_solved": r["solved"], "random_queries": r["queries"],
            "blocked_mean_raw_ratio": b["mean_raw_ratio"], "blocked_worst_raw_ratio": b["worst_raw_ratio"],
            "blocked_mean_smoothed_ratio": b["mean_smoothed_ratio"], "random_mean_smoothed_ratio": r["mean_smoothed_ratio"],
            "blocked_within_bound": b["within_bound"], "blocked_solved_with_reference": b["solved_with_reference"],
            "recheck_failed": b["recheck_failed"] + r["recheck_failed"], "search_weight": v["search_weight"]}
per = {w: [fig(json.load(open(os.path.join(tmp, f"w{w}-{r}.json")))) for r in range(1, int(repeats) + 1)]
       for w in weights}
med = {w: {k: statistics.median(f[k] for f in fs) for k in fs[0]} for w, fs in per.items()}
doc = {"bolt": bolt, "roadmap": roadmap, "job": job, "repeats": int(repeats), "verify_flags": flags,
       "weights": [float(w) for w in weights], "runs": per, "median": med}
json.dump(doc, open(out, "w"), indent=2, sort_keys=True)
for w in weights:
    m = med[w]
    print(f"bench_search_weight: weight {w}: blocked p50 {m['blocked_p50_ms']:.3f} ms (rrt {m['rrt_blocked_p50_ms']:.3f}), "
          f"search mean {m['blocked_search_mean_ms']:.3f} ms, solved {m['blocked_solved']:.0f}/{m['blocked_queries']:.0f} "
          f"blocked, raw {m['blocked_mean_raw_ratio']:.3f} (worst {m['blocked_worst_raw_ratio']:.3f}), "
          f"smoothed {m['blocked_mean_smoothed_ratio']:.4f}")
PY
