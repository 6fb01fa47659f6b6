#!/usr/bin/env bash
# The quality phase continued from one checkpoint by two binaries (issue 13: a change to the
# quality criterion, e.g. a base build of the commit before it against BOLT): each continues its
# own copy of START.h5 through the stages (samples added to START's count, e.g. "500000 1000000"),
# both at once, one thread each (additions per sample, records and roadmaps do not depend on the
# thread count or on the machine's load; the seconds do, and are shared-machine figures). Per
# stage: the build's JSON, tools/interface_records.py on the stage's checkpoint, GNU time's peak
# resident set; after the last stage `bolt verify ROADMAP JOB --json VERIFY_FLAGS` on each roadmap
# (both at once). Writes OUT.json: per binary, the stages with the additions per sample since the
# previous stage (the quality criterion's edges and paths apart), and the verification.
#   tools/bench_quality_stretch.sh BASE_BOLT BOLT JOB START.h5 "STAGES" OUT.json [VERIFY_FLAGS...]
# JOB is a robot job (the summary reads bolt verify's arm report: random and blocked pairs).
set -euo pipefail
BASE="$1"; BOLT="$2"; JOB="$3"; START="$4"; STAGES="$5"; OUT="$6"; shift 6
TMP=$(mktemp -d "${TMPDIR:-/tmp}/bench-qstretch-XXXXXX")
here="$(cd "$(dirname "$0")" && pwd)"
# shellcheck source=tools/anytime_lib.sh
. "$here/anytime_lib.sh"
jobdir="$(cd "$(dirname "$JOB")" && pwd)"
trap 'rm -f "$jobdir"/.qstretch-base-*-$$.yaml "$jobdir"/.qstretch-new-*-$$.yaml; rm -rf "$TMP"' EXIT
"$BOLT" status "$START" --json >"$TMP/start.json"
start_samples=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/start.json")
/usr/bin/python3 "$here/interface_records.py" "$START" >"$TMP/start.records.json"
run_one() {  # label binary
    local label="$1" bin="$2" st n
    cp "$START" "$TMP/$label.h5"
    for n in $STAGES; do
        st="$(stage_job "$JOB" "max_samples: $((start_samples + n))" "qstretch-$label" 1)"
        /usr/bin/time -v "$bin" build "$st" --out "$TMP/$label.h5" --progress none --json \
            >"$TMP/$label-$n.build.json" 2>"$TMP/$label-$n.time.txt"
        /usr/bin/python3 "$here/interface_records.py" "$TMP/$label.h5" >"$TMP/$label-$n.records.json"
        rm -f "$st"
    done
    "$bin" verify "$TMP/$label.h5" "$JOB" --json "${VERIFY[@]}" >"$TMP/$label.verify.json"
}
VERIFY=("$@")
run_one base "$BASE" & pb=$!
run_one new "$BOLT" & pn=$!
wait $pb; wait $pn
python3 - "$TMP" "$STAGES" "$OUT" "$BASE" "$BOLT" "$START" "$JOB" "$start_samples" "$here" <<'PY'
import json, os, sys
tmp, stages, out, base, new, start, job, start_samples, here = sys.argv[1:]
sys.path.insert(0, here)
from stage_rows import load, load_start, stage_rows
start_rec, start_status = load_start(tmp)
stages = [int(s) for s in stages.split()]
result = {"start": start, "job": job, "start_samples": int(start_samples),
          "start_sampling_seconds": start_status.get("sampling_seconds"),
          "start_records": start_rec["records"], "start_summary": start_rec, "start_vertices": start_rec["vertices"],
          "start_edges": start_rec["edges"], "runs": {}}
for label, binary in (("base", base), ("new", new)):
    rows = stage_rows(tmp, stages, start_rec, prefix=label + "-")
    v = load(os.path.join(tmp, f"{label}.verify.json"))
    result["runs"][label] = {"binary": binary, "stages": rows, "verify": v}
with open(out, "w") as f:
    json.dump(result, f, indent=1)
for label, r in result["runs"].items():
    for s in r["stages"]:
        print(f"{label}: {s['samples']} samples, {s['vertices']} vertices, {s['edges']} edges, "
              f"additions/sample {s['additions_per_sample']:.4f} (quality {s['quality_additions_per_sample']:.4f}), "
              f"records {s['records']}")
    vv = r["verify"]
    print(f"{label}: random {vv['random']['success_rate']:.4f}, blocked {vv['blocked']['success_rate']:.4f}, "
          f"blocked p50 {vv['blocked']['bolt_p50_ms']:.2f} ms")
PY
