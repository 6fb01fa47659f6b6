#!/usr/bin/env bash
# The anytime curve of a build (issue 13): one build of JOB, stopped at each build time in
# MINUTES (wall-clock build seconds: tile phase + sampling phase), each stop's roadmap kept as
# OUT/NAME-<T>min.h5 and verified with `bolt verify --json` (OUT/NAME-<T>min.verify.json).
# The stages are one build continued with larger budgets (a continued build ends exactly as one
# started with the larger budget): first the tile phase alone, then both phases up to T x 60 s
# in all (budget.max_total_seconds: budget.max_seconds is each run's own allowance, so stages
# given max_seconds would add up).
#   tools/anytime.sh BOLT JOB OUT "5 15 30 60 120" [verify flags...]
set -euo pipefail
BOLT="$1"; JOB="$2"; OUT="$3"; MINUTES="$4"; shift 4
mkdir -p "$OUT"
name="$(basename "$JOB" .yaml)"
ck="$OUT/$name.h5"
source "$(dirname "$0")/anytime_lib.sh"
staged="$(stage_job "$JOB" "max_samples: 1")"
trap 'rm -f "$staged"' EXIT
"$BOLT" build "$staged" --out "$ck" --progress none --json > "$OUT/$name-tiles.build.json"
lattice_s=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['lattice']['seconds'])" "$OUT/$name-tiles.build.json")
echo "anytime: tile phase $lattice_s s"
for T in $MINUTES; do
    budget=$(python3 -c "import sys; print(float(sys.argv[1]) * 60)" "$T")
    stage_job "$JOB" "max_total_seconds: $budget" > /dev/null
    set +e
    "$BOLT" build "$staged" --out "$ck" --progress none --json > "$OUT/$name-${T}min.build.json"
    rc=$?
    set -e
    [ $rc -eq 0 ] || { echo "anytime: build exited $rc at $T min" >&2; exit $rc; }
    cp "$ck" "$OUT/$name-${T}min.h5"
    "$BOLT" verify "$OUT/$name-${T}min.h5" "$JOB" --json "$@" > "$OUT/$name-${T}min.verify.json"
    python3 - "$OUT/$name-${T}min.build.json" "$OUT/$name-${T}min.verify.json" "$T" <<'PY'
import json, sys
b = json.load(open(sys.argv[1])); v = json.load(open(sys.argv[2]))
print(f"anytime: {sys.argv[3]} min: {b['status']}, {b['vertices']} vertices, {b['edges']} edges, "
      f"samples {b['samples']}, coverage {v['coverage']:.3f}, random {v['random']['success_rate']:.4f}, "
      f"blocked {v['blocked']['success_rate']:.4f} ({v['blocked']['queries']}), "
      f"blocked p50 {v['blocked']['bolt_p50_ms']:.2f} ms vs rrt {v['blocked']['rrt_p50_ms']:.2f} ms")
PY
    if grep -q '"status": "complete"' "$OUT/$name-${T}min.build.json"; then
        echo "anytime: terminated (M failures)"
        break
    fi
done
