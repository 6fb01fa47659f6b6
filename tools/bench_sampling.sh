#!/usr/bin/env bash
# Sampling-phase throughput at 1 and 2 threads (issue 13): the same checkpoint continued by SAMPLES
# random samples at each thread count (and each parallel.sample_batch in BATCHES), in this one
# script; prints samples per second, the 2-thread speedup and whether the roadmaps are identical.
#   tools/bench_sampling.sh BOLT JOB SAMPLES OUT.json [START.h5] [BATCHES]
# START.h5: a checkpoint of JOB to continue (default: JOB's tile phase, built first).
set -euo pipefail
BOLT="$1"; JOB="$2"; SAMPLES="$3"; OUT="$4"; START="${5:-}"; BATCHES="${6:-64}"
TMP=$(mktemp -d)
jobdir="$(cd "$(dirname "$JOB")" && pwd)"
staged="$jobdir/.bench-sampling-$$.yaml"   # beside the job: its relative paths stay valid
trap 'rm -rf "$TMP" "$staged"' EXIT
budget() {  # JOB with its budget replaced by max_samples N and parallel.sample_batch B
    grep -v -e '^budget:' -e '^  max_samples:' -e '^  max_seconds:' -e '^  max_tiles:' \
        -e '^parallel:' -e '^  sample_batch:' -e '^  threads:' "$JOB" >"$staged"
    printf 'budget:\n  max_samples: %s\nparallel:\n  sample_batch: %s\n' "$1" "$2" >>"$staged"
}
if [ -z "$START" ]; then
    budget 1 64
    "$BOLT" build "$staged" --out "$TMP/start.h5" --progress none >/dev/null
    START="$TMP/start.h5"
fi
start_samples=$("$BOLT" status "$START" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['samples'])")
: >"$TMP/rows.jsonl"
for batch in $BATCHES; do
    for t in 1 2; do
        cp "$START" "$TMP/run.h5"
        budget $((start_samples + SAMPLES)) "$batch"
        s0=$(date +%s.%N)
        "$BOLT" build "$staged" --out "$TMP/run.h5" --threads "$t" --progress none --json >"$TMP/b.json" 2>/dev/null
        s1=$(date +%s.%N)
        python3 - "$TMP/b.json" "$t" "$batch" "$s0" "$s1" "$SAMPLES" >>"$TMP/rows.jsonl" <<'PY'
import json, sys
b = json.load(open(sys.argv[1])); t, batch = int(sys.argv[2]), int(sys.argv[3])
wall = float(sys.argv[5]) - float(sys.argv[4])
print(json.dumps({"threads": t, "sample_batch": batch, "samples": int(sys.argv[6]), "wall_seconds": wall,
                  "vertices": b["vertices"], "edges": b["edges"], "content_hash": b["content_hash"]}))
PY
        echo "bench_sampling: batch $batch, $t thread(s): $(tail -1 "$TMP/rows.jsonl")"
    done
done
python3 - "$TMP/rows.jsonl" "$OUT" "$JOB" "$START" "$start_samples" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
res = {"job": sys.argv[3], "start": sys.argv[4], "start_samples": int(sys.argv[5]), "runs": rows, "speedups": []}
for b in sorted({r["sample_batch"] for r in rows}):
    one = next(r for r in rows if r["sample_batch"] == b and r["threads"] == 1)
    two = next(r for r in rows if r["sample_batch"] == b and r["threads"] == 2)
    s = one["wall_seconds"] / two["wall_seconds"]
    res["speedups"].append({"sample_batch": b, "speedup": s, "same_hash": one["content_hash"] == two["content_hash"]})
    print(f"bench_sampling: batch {b}: 2 threads {s:.2f}x faster than 1, same roadmap: {one['content_hash'] == two['content_hash']}")
json.dump(res, open(sys.argv[2], "w"), indent=1)
PY
