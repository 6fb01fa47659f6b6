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
python3 - "$TMP" "$STAGES" "$OUT" "$BOLT" "$START" "$JOB" "$start_samples" "$THREADS" <<'PY'
import json, math, os, re, sys
tmp, stages, out, binary, start, job, start_samples, threads = sys.argv[1:]
stages = [int(s) for s in stages.split()]
def load(p):
    with open(p) as f:
        return json.load(f)
start_rec = load(os.path.join(tmp, "start.records.json"))
start_status = load(os.path.join(tmp, "start.json"))
QUALITY = ("quality_edge", "quality_path")
prev, rows = start_rec, []
for n in stages:
    b = load(os.path.join(tmp, f"{n}.build.json"))
    rec = load(os.path.join(tmp, f"{n}.records.json"))
    m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(os.path.join(tmp, f"{n}.time.txt")).read())
    ds = rec["samples"] - prev["samples"]
    diff = {k: rec["outcomes"].get(k, 0) - prev["outcomes"].get(k, 0) for k in rec["outcomes"]}
    adds = sum(v for k, v in diff.items() if k != "nothing")
    rows.append({"samples": rec["samples"], "added_samples": ds, "vertices": rec["vertices"], "edges": rec["edges"],
                 "outcomes_since_previous": diff, "additions_per_sample": adds / ds if ds else None,
                 "quality_additions_per_sample": sum(diff.get(k, 0) for k in QUALITY) / ds if ds else None,
                 "records": rec["records"], "records_both_sides": rec["records_both_sides"],
                 "file_bytes": rec["file_bytes"], "peak_rss_bytes": int(m.group(1)) * 1024 if m else None,
                 "sampling_seconds": b.get("sampling_seconds"), "status": b.get("status"),
                 "content_hash": b.get("content_hash"), "max_failures": b.get("max_failures"),
                 "consecutive_failures": b.get("consecutive_failures")})
    prev = rec
# rate ~ c n^-alpha, least squares in logs over the stages' midpoints
pts = [((r["samples"] - r["added_samples"] / 2), r["additions_per_sample"]) for r in rows if r["additions_per_sample"]]
fit = None
if len(pts) >= 2:
    xs = [math.log(x) for x, _ in pts]; ys = [math.log(y) for _, y in pts]
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    alpha = -slope
    mf = rows[-1]["max_failures"] or 15000
    fit = {"alpha": alpha, "max_failures": mf, "samples_at_rate_one_over_m": None}
    if alpha > 0:
        # log(1/M) = my + slope (log n - mx)
        fit["samples_at_rate_one_over_m"] = math.exp(mx + (math.log(1.0 / mf) - my) / slope)
result = {"binary": binary, "start": start, "job": job, "threads": int(threads), "start_samples": int(start_samples),
          "start_sampling_seconds": start_status.get("sampling_seconds"), "start_records": start_rec["records"],
          "start_vertices": start_rec["vertices"], "start_edges": start_rec["edges"], "stages": rows, "fit": fit,
          "verify": load(os.path.join(tmp, "verify.json"))}
with open(out, "w") as f:
    json.dump(result, f, indent=1)
for r in rows:
    print(f"{r['samples']} samples, {r['vertices']} vertices, {r['edges']} edges, additions/sample "
          f"{r['additions_per_sample']:.5f}, records {r['records']}, {r['sampling_seconds']} s")
print("fit:", fit)
v = result["verify"]
print(f"random {v['random']['success_rate']:.4f}, blocked {v['blocked']['success_rate']:.4f}")
PY
