#!/usr/bin/env bash
# Sampling-phase throughput at 1 and 2 threads (issue 13): the same checkpoint continued by SAMPLES
# random samples at each thread count (and each parallel.sample_batch in BATCHES), in this one
# script; prints the 2-thread speedup of the sampling phase (its own seconds, as the build reports
# them: loading and writing the file are not part of it; wall times are recorded beside them) and
# whether the roadmaps are identical.
#   tools/bench_sampling.sh BOLT JOB SAMPLES OUT.json [START.h5] [BATCHES] [REPEATS]
# START.h5: a checkpoint of JOB to continue (default: JOB's tile phase, built first).
# REPEATS (default 3): 1- and 2-thread runs alternate this many times and each thread count's
# fastest run counts (this VM's speed drifts by up to 25 % over minutes; a slowdown only adds time).
# BASE_BOLT=OTHER_BOLT (optional): each repeat also runs that binary (e.g. a build of the commit
# before a change) at 1 thread on the same checkpoint; prints the 1-thread ratio base / BOLT and
# whether all roadmaps are identical.
set -euo pipefail
BOLT="$1"; JOB="$2"; SAMPLES="$3"; OUT="$4"; START="${5:-}"; BATCHES="${6:-64}"; REPEATS="${7:-3}"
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
"$BOLT" status "$START" --json >"$TMP/start.json"
start_samples=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/start.json")
: >"$TMP/rows.jsonl"
for batch in $BATCHES; do
  for rep in $(seq "$REPEATS"); do
    for t in 1 2 ${BASE_BOLT:+base}; do
        cp "$START" "$TMP/run.h5"
        budget $((start_samples + SAMPLES)) "$batch"
        bin="$BOLT" which=new threads=$t
        [ "$t" = base ] && bin="$BASE_BOLT" which=base threads=1
        s0=$(date +%s.%N)
        "$bin" build "$staged" --out "$TMP/run.h5" --threads "$threads" --progress none --json >"$TMP/b.json" 2>"$TMP/b.err" || { echo "bench_sampling: the build failed:"; cat "$TMP/b.err"; exit 1; }
        s1=$(date +%s.%N)
        python3 - "$TMP/b.json" "$threads" "$batch" "$s0" "$s1" "$SAMPLES" "$TMP/start.json" "$which" >>"$TMP/rows.jsonl" <<'PY'
import json, sys
b = json.load(open(sys.argv[1])); t, batch = int(sys.argv[2]), int(sys.argv[3])
wall = float(sys.argv[5]) - float(sys.argv[4])
sampling = b["sampling_seconds"] - json.load(open(sys.argv[7]))["sampling_seconds"]
print(json.dumps({"threads": t, "sample_batch": batch, "samples": int(sys.argv[6]), "wall_seconds": wall,
                  "sampling_seconds": sampling, "vertices": b["vertices"], "edges": b["edges"],
                  "content_hash": b["content_hash"], "binary": sys.argv[8]}))
PY
        echo "bench_sampling: batch $batch, run $rep, $which, $threads thread(s): $(tail -1 "$TMP/rows.jsonl")"
    done
  done
done
python3 - "$TMP/rows.jsonl" "$OUT" "$JOB" "$START" "$start_samples" "${BASE_BOLT:-}" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
res = {"job": sys.argv[3], "start": sys.argv[4], "start_samples": int(sys.argv[5]), "runs": rows, "speedups": []}
if sys.argv[6]:
    res["base_bolt"] = sys.argv[6]
for b in sorted({r["sample_batch"] for r in rows}):
    everything = [r for r in rows if r["sample_batch"] == b]
    runs = [r for r in everything if r["binary"] == "new"]
    one = min((r for r in runs if r["threads"] == 1), key=lambda r: r["sampling_seconds"])
    two = min((r for r in runs if r["threads"] == 2), key=lambda r: r["sampling_seconds"])
    s = one["sampling_seconds"] / two["sampling_seconds"]
    w = min(r["wall_seconds"] for r in runs if r["threads"] == 1) / min(r["wall_seconds"] for r in runs if r["threads"] == 2)
    same = len({r["content_hash"] for r in everything}) == 1
    row = {"sample_batch": b, "speedup": s, "wall_speedup": w, "same_hash": same,
           "repeats": sum(1 for r in runs if r["threads"] == 1),
           "one_thread_seconds": one["sampling_seconds"], "two_threads_seconds": two["sampling_seconds"]}
    print(f"bench_sampling: batch {b}: sampling phase 2 threads {s:.2f}x faster than 1 (wall {w:.2f}x), same roadmap: {same}")
    base = [r for r in everything if r["binary"] == "base"]
    if base:
        row["base_one_thread_seconds"] = min(r["sampling_seconds"] for r in base)
        row["base_ratio"] = row["base_one_thread_seconds"] / one["sampling_seconds"]
        print(f"bench_sampling: batch {b}: 1 thread, base {row['base_one_thread_seconds']:.2f} s against "
              f"{one['sampling_seconds']:.2f} s: {row['base_ratio']:.2f}x")
    res["speedups"].append(row)
json.dump(res, open(sys.argv[2], "w"), indent=1)
PY
