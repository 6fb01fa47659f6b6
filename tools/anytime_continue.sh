#!/usr/bin/env bash
# The anytime curve of a long build continued from one of its checkpoints (issue 13: the quality
# phase, reached only after hours): BOLT continues a copy of START.h5 through the stages (samples
# added to START's count, e.g. "2000000 4000000"), THREADS threads. Per stage: the build's JSON,
# tools/interface_records.py on the stage's checkpoint, GNU time's peak resident set; after the
# last stage `bolt verify ROADMAP JOB --json VERIFY_FLAGS`. Writes OUT.json: the stages with the
# additions per sample since the previous stage (per outcome too), and a power-law fit of that
# rate against the samples (rate ~ n^-alpha over the stages' midpoints) with the sample count at
# which it would reach 1 / max_failures, or none when the rate does not fall.
#   tools/anytime_continue.sh BOLT JOB START.h5 "STAGES" THREADS OUT.json [VERIFY_FLAGS...]
# The additions and roadmaps do not depend on the thread count or the machine's load; the
# seconds do (state what else ran).
set -euo pipefail
BOLT="$1"; JOB="$2"; START="$3"; STAGES="$4"; THREADS="$5"; OUT="$6"; shift 6
VERIFY=("$@")
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=tools/anytime_lib.sh
. "$here/anytime_lib.sh"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/anytime-continue-XXXXXX")
st=""
trap 'rm -f "$st"; rm -rf "$TMP"' EXIT
"$BOLT" status "$START" --json >"$TMP/start.json"
start_samples=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/start.json")
/usr/bin/python3 "$here/interface_records.py" "$START" >"$TMP/start.records.json"
cp "$START" "$TMP/roadmap.h5"
for n in $STAGES; do
    st="$(stage_job "$JOB" "max_samples: $((start_samples + n))" continue "$THREADS")"
    /usr/bin/time -v "$BOLT" build "$st" --out "$TMP/roadmap.h5" --progress none --json \
        >"$TMP/$n.build.json" 2>"$TMP/$n.time.txt"
    /usr/bin/python3 "$here/interface_records.py" "$TMP/roadmap.h5" >"$TMP/$n.records.json"
    rm -f "$st"
    echo "stage +$n done $(date -u +%H:%M:%S)" >&2
done
"$BOLT" verify "$TMP/roadmap.h5" "$JOB" --json "${VERIFY[@]}" >"$TMP/verify.json"
python3 - "$TMP" "$STAGES" "$OUT" "$BOLT" "$START" "$JOB" "$start_samples" "$THREADS" "$here" <<'PY'
import json, math, os, sys
tmp, stages, out, binary, start, job, start_samples, threads, here = sys.argv[1:]
sys.path.insert(0, here)
from stage_rows import load, load_start, stage_rows
start_rec, start_status = load_start(tmp)
stages = [int(s) for s in stages.split()]
rows = stage_rows(tmp, stages, start_rec)
# rate ~ c n^-alpha, least squares in logs over the stages' midpoints
pts = [((r["samples"] - r["added_samples"] / 2), r["additions_per_sample"]) for r in rows if r["additions_per_sample"]]
fit = None
if len(pts) >= 2:
    xs = [math.log(x) for x, _ in pts]; ys = [math.log(y) for _, y in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sum((x - mx) ** 2 for x in xs)
    mf = rows[-1]["max_failures"] or 15000
    fit = {"alpha": -slope, "max_failures": mf, "samples_at_rate_one_over_m": None}
    if slope < 0:  # log(1/M) = my + slope (log n - mx)
        fit["samples_at_rate_one_over_m"] = math.exp(mx + (math.log(1.0 / mf) - my) / slope)
result = {"binary": binary, "start": start, "job": job, "threads": int(threads), "start_samples": int(start_samples),
          "start_sampling_seconds": start_status.get("sampling_seconds"), "start_records": start_rec["records"],
          "start_summary": start_rec, "start_vertices": start_rec["vertices"], "start_edges": start_rec["edges"],
          "stages": rows, "fit": fit, "verify": load(os.path.join(tmp, "verify.json"))}
with open(out, "w") as f:
    json.dump(result, f, indent=1)
for r in rows:
    print(f"{r['samples']} samples, {r['vertices']} vertices, {r['edges']} edges, additions/sample "
          f"{r['additions_per_sample']:.5f}, records {r['records']}, {r['sampling_seconds']} s")
print("fit:", fit)
v = result["verify"]
print(f"random {v['random']['success_rate']:.4f}, blocked {v['blocked']['success_rate']:.4f}")
PY
