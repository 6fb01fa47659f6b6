#!/usr/bin/env bash
# The anytime curve of a composite roadmap (issue 13): one build per part job, each stopped at
# each build time in MINUTES (per part: the composite's build time is the sum over its parts),
# the parts composed with `bolt compose` against the whole robot's JOB and verified with
# `bolt verify --json`. Files: OUT/NAME-<T>min.h5 (the composite), OUT/NAME-<T>min.verify.json,
# OUT/NAME-<T>min.compose.json and each part's OUT/<part>-<T>min.build.json. Each part's build is
# continued with larger budgets, as tools/anytime.sh does (first the tile phase alone, then both
# phases up to T x 60 s in all, budget.max_total_seconds).
#   tools/anytime_composite.sh BOLT JOB OUT "5 15 30" PART_JOB PART_JOB [...] [-- verify flags...]
set -euo pipefail
BOLT="$1"; JOB="$2"; OUT="$3"; MINUTES="$4"; shift 4
PARTS=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do PARTS+=("$1"); shift; done
[ $# -gt 0 ] && shift
[ ${#PARTS[@]} -ge 2 ] || { echo "anytime_composite: give at least two part jobs" >&2; exit 2; }
mkdir -p "$OUT"
name="$(basename "$JOB" .yaml)-composite"
staged=()
trap 'rm -f "${staged[@]}"' EXIT
declare -A tiles_s
source "$(dirname "$0")/anytime_lib.sh"
for part in "${PARTS[@]}"; do
    p="$(basename "$part" .yaml)"
    st="$(stage_job "$part" "max_samples: 1")"; staged+=("$st")
    "$BOLT" build "$st" --out "$OUT/$p.h5" --progress none --json > "$OUT/$p-tiles.build.json"
    tiles_s[$p]=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['lattice']['seconds'])" "$OUT/$p-tiles.build.json")
    echo "anytime_composite: $p tile phase ${tiles_s[$p]} s"
done
for T in $MINUTES; do
    files=()
    for part in "${PARTS[@]}"; do
        p="$(basename "$part" .yaml)"
        budget=$(python3 -c "import sys; print(float(sys.argv[1]) * 60)" "$T")
        st="$(stage_job "$part" "max_total_seconds: $budget")"; staged+=("$st")
        set +e
        "$BOLT" build "$st" --out "$OUT/$p.h5" --progress none --json > "$OUT/$p-${T}min.build.json"
        rc=$?
        set -e
        [ $rc -eq 0 ] || { echo "anytime_composite: $p exited $rc at $T min" >&2; exit $rc; }
        cp "$OUT/$p.h5" "$OUT/$p-${T}min.h5"
        files+=("$OUT/$p-${T}min.h5")
    done
    "$BOLT" compose "$JOB" "${files[@]}" --out "$OUT/$name-${T}min.h5" --json > "$OUT/$name-${T}min.compose.json"
    "$BOLT" verify "$OUT/$name-${T}min.h5" "$JOB" --json "$@" > "$OUT/$name-${T}min.verify.json"
    python3 - "$OUT/$name-${T}min.verify.json" "$T" "${#PARTS[@]}" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
print(f"anytime_composite: {sys.argv[2]} min per part ({float(sys.argv[2]) * int(sys.argv[3]):g} min in all): "
      f"{v['vertices']} vertices, {v['edges']} edges, coverage {v['coverage']:.3f}, "
      f"random {v['random']['success_rate']:.4f}, blocked {v['blocked']['success_rate']:.4f} "
      f"({v['blocked']['queries']}), blocked p50 {v['blocked']['bolt_p50_ms']:.2f} ms vs rrt "
      f"{v['blocked']['rrt_p50_ms']:.2f} ms")
PY
done
