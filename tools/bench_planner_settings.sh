#!/usr/bin/env bash
# The Bolt planner's settings against each other on one roadmap (issue 13): `bolt verify ROADMAP
# JOB --json FLAGS` for each labelled setting, REPEATS rounds, the settings' order reversed every
# other round, the same query pairs (the job's seed) every time. SETTINGS is a ';'-separated
# list of LABEL=FLAGS, e.g. "exact=--quick-weight 1;quick 2=--quick-weight 2". Writes OUT.json:
# every run's figures (tools/verify_figures.py) and per setting the median over its runs (the
# times vary between runs; solved counts, path ratios and bound counts do not).
#   tools/bench_planner_settings.sh BOLT ROADMAP JOB OUT.json "SETTINGS" [REPEATS] [verify flags...]
set -euo pipefail
BOLT="$1"; ROADMAP="$2"; JOB="$3"; OUT="$4"; SETTINGS="$5"; REPEATS="${6:-3}"
shift $(( $# < 6 ? $# : 6 ))
[ -x "$BOLT" ] || { echo "bench_planner_settings: $BOLT: not an executable" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
IFS=';' read -r -a sets <<<"$SETTINGS"
for r in $(seq 1 "$REPEATS"); do
    idx=(); for (( i=0; i<${#sets[@]}; i++ )); do idx+=("$i"); done
    if (( r % 2 == 0 )); then
        idx=(); for (( i=${#sets[@]}-1; i>=0; i-- )); do idx+=("$i"); done
    fi
    for i in "${idx[@]}"; do
        label="${sets[i]%%=*}"; flags="${sets[i]#*=}"
        read -r -a fl <<<"$flags"
        "$BOLT" verify "$ROADMAP" "$JOB" --json "${fl[@]}" "$@" > "$TMP/s$i-$r.json"
        python3 -c "import json,sys; b=json.load(open(sys.argv[1]))['blocked']; print('bench_planner_settings: run', sys.argv[2], sys.argv[3], 'blocked p50', round(b['bolt_p50_ms'],3), 'ms, rrt p50', round(b['rrt_p50_ms'],3), 'ms')" \
            "$TMP/s$i-$r.json" "$r" "$label"
    done
done
python3 - "$TMP" "$REPEATS" "$BOLT" "$ROADMAP" "$JOB" "$OUT" "$*" "$(dirname "$0")" "${sets[@]}" <<'PY'
import json, os, statistics, sys
tmp, repeats, bolt, roadmap, job, out, extra, here = sys.argv[1:9]
sets = sys.argv[9:]
sys.path.insert(0, os.path.abspath(here))
from verify_figures import figures
rows = []
for i, s in enumerate(sets):
    label, flags = s.split("=", 1)
    runs = [figures(json.load(open(os.path.join(tmp, f"s{i}-{r}.json")))) for r in range(1, int(repeats) + 1)]
    med = {k: statistics.median(f[k] for f in runs) for k in runs[0]}
    rows.append({"label": label, "flags": flags, "runs": runs, "median": med})
doc = {"bolt": bolt, "roadmap": roadmap, "job": job, "repeats": int(repeats), "verify_flags": extra, "settings": rows}
json.dump(doc, open(out, "w"), indent=2, sort_keys=True)
for row in rows:
    m = row["median"]
    print(f"bench_planner_settings: {row['label']}: blocked p50 {m['blocked_p50_ms']:.3f} ms (rrt {m['rrt_blocked_p50_ms']:.3f}), "
          f"search {m['blocked_search_mean_ms']:.3f} + smoothing {m['blocked_simplify_mean_ms']:.3f} ms mean, "
          f"solved {m['blocked_solved']:.0f}/{m['blocked_queries']:.0f} blocked, within bound {m['blocked_within_bound']:.0f}, "
          f"raw {m['blocked_mean_raw_ratio']:.3f} (worst {m['blocked_worst_raw_ratio']:.3f}), smoothed {m['blocked_mean_smoothed_ratio']:.4f}")
PY
