#!/usr/bin/env bash
# The A* weight's trade-off on one roadmap (BoltPlannerOptions::searchWeight, issue 13):
# tools/bench_planner_settings.sh with one setting per W in WEIGHTS, `--search-weight W
# --quick-weight 1` (the exact search alone, at weight W), REPEATS rounds, alternating, the same
# query pairs (the job's seed) every time. Writes OUT.json: every run's figures and per weight
# the median over its runs of the blocked p50 / p95, the mean search and smoothing times,
# RRTConnect's blocked p50 (the same code at every weight: the machine's control), and the
# solved counts, raw and smoothed path ratios and paths within the (weighted) stretch bound,
# which do not change between runs of one weight.
#   tools/bench_search_weight.sh BOLT ROADMAP JOB OUT.json "1 1.5 2" [REPEATS] [verify flags...]
set -euo pipefail
BOLT="$1"; ROADMAP="$2"; JOB="$3"; OUT="$4"; WEIGHTS="$5"; REPEATS="${6:-3}"
shift $(( $# < 6 ? $# : 6 ))
here="$(cd "$(dirname "$0")" && pwd)"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
settings=""
for w in $WEIGHTS; do settings+="${settings:+;}$w=--search-weight $w --quick-weight 1"; done
"$here/bench_planner_settings.sh" "$BOLT" "$ROADMAP" "$JOB" "$TMP/settings.json" "$settings" "$REPEATS" "$@"
python3 - "$TMP/settings.json" "$OUT" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rows = s["settings"]
doc = {"bolt": s["bolt"], "roadmap": s["roadmap"], "job": s["job"], "repeats": s["repeats"],
       "verify_flags": s["verify_flags"], "weights": [float(r["label"]) for r in rows],
       "runs": {r["label"]: r["runs"] for r in rows}, "median": {r["label"]: r["median"] for r in rows}}
json.dump(doc, open(sys.argv[2], "w"), indent=2, sort_keys=True)
PY
