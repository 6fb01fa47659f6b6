#!/usr/bin/env bash
# Throughput of a build over MPI ranks (issue 15): the tile phase and the sampling phase at 1 rank
# of 1 thread (one process, no MPI) against 2 ranks of 1 thread (mpirun -np 2 --threads 1), in this
# one script, runs alternating; the same roadmap is checked in every run. Records what the scaling
# model of docs/BENCHMARKS.md needs: rank 0's merge time per tile and commit time per batch, the
# workers' check time per tile and per chunk, bytes per tile and per batch.
#   tools/bench_cluster.sh BOLT JOB SAMPLES OUT.json [REPEATS]
# Tile phase: JOB's whole tile phase. Sampling phase: SAMPLES samples continued from the
# checkpoint at the end of the tile phase (sample_batch 256). REPEATS (default 3): each layout's
# fastest run counts (this VM's speed drifts by up to 25 % over minutes; a slowdown only adds time).
set -euo pipefail
BOLT="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"
JOB="$2"
SAMPLES="$3"
OUT="$4"
REPEATS="${5:-3}"
TMP=$(mktemp -d)
jobdir="$(cd "$(dirname "$JOB")" && pwd)"
staged="$jobdir/.bench-cluster-$$.yaml" # beside the job: its relative paths stay valid
trap 'rm -rf "$TMP" "$staged"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
budget() { # JOB with its budget replaced by max_samples N and parallel.sample_batch 256
    grep -v -e '^budget:' -e '^  max_samples:' -e '^  max_seconds:' -e '^  max_tiles:' \
        -e '^parallel:' -e '^  sample_batch:' -e '^  threads:' -e '^checkpoint:' -e '^  interval:' "$JOB" >"$staged"
    printf 'budget:\n  max_samples: %s\nparallel:\n  sample_batch: 256\ncheckpoint:\n  interval: 0\n' "$1" >>"$staged"
}
run() { # run PHASE LAYOUT FILE: one build, one JSON row on stdout
    local phase=$1 layout=$2 file=$3 s0 s1
    s0=$(date +%s.%N)
    if [ "$layout" = 1x1 ]; then
        "$BOLT" build "$staged" --out "$file" --threads 1 --progress none --json >"$TMP/b.json" 2>"$TMP/b.err"
    else
        mpirun -np 2 --oversubscribe "$BOLT" build "$staged" --out "$file" --threads 1 --progress none --json \
            >"$TMP/b.json" 2>"$TMP/b.err"
    fi || {
        echo "bench_cluster: the $layout build failed:" >&2
        cat "$TMP/b.err" >&2
        exit 1
    }
    s1=$(date +%s.%N)
    /usr/bin/python3 - "$TMP/b.json" "$phase" "$layout" "$s0" "$s1" "$TMP/start.json" <<'PY'
import json, os, sys
b = json.load(open(sys.argv[1]))
phase, layout = sys.argv[2], sys.argv[3]
row = {"phase": phase, "layout": layout, "wall_seconds": float(sys.argv[5]) - float(sys.argv[4]),
       "tiles": b["lattice"]["tiles_done"], "tile_seconds": b["lattice"]["seconds"],
       "samples": b["samples"], "sampling_seconds": b["sampling_seconds"],
       "vertices": b["vertices"], "edges": b["edges"], "content_hash": b["content_hash"],
       "cluster": b.get("cluster")}
if phase == "sampling":
    start = json.load(open(sys.argv[6]))
    row["sampling_seconds"] -= start["sampling_seconds"]
    row["samples"] -= start["samples"]
print(json.dumps(row))
PY
}
: >"$TMP/rows.jsonl"
# The tile phase (and one sample).
budget 1
for rep in $(seq "$REPEATS"); do
    for layout in 1x1 2x1; do
        run tiles "$layout" "$TMP/tiles-$layout.h5" >>"$TMP/rows.jsonl"
        rm -f "$TMP/tiles-$layout.h5.tiles"
        [ "$layout" = 1x1 ] && cp "$TMP/tiles-1x1.h5" "$TMP/start.h5"
        echo "bench_cluster: tiles, run $rep, $layout: $(tail -1 "$TMP/rows.jsonl" | cut -c1-160)"
        rm -f "$TMP/tiles-$layout.h5"
    done
done
"$BOLT" status "$TMP/start.h5" --json >"$TMP/start.json"
start_samples=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/start.json")
budget $((start_samples + SAMPLES))
for rep in $(seq "$REPEATS"); do
    for layout in 1x1 2x1; do
        cp "$TMP/start.h5" "$TMP/run.h5"
        run sampling "$layout" "$TMP/run.h5" >>"$TMP/rows.jsonl"
        echo "bench_cluster: sampling, run $rep, $layout: $(tail -1 "$TMP/rows.jsonl" | cut -c1-160)"
    done
done
/usr/bin/python3 - "$TMP/rows.jsonl" "$OUT" "$JOB" "$SAMPLES" "$REPEATS" <<'PY'
import datetime, json, os, platform, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
res = {"job": sys.argv[3], "samples": int(sys.argv[4]), "repeats": int(sys.argv[5]),
       "command": "tools/bench_cluster.sh build/tools/bolt %s %s %s %s" % (sys.argv[3], sys.argv[4], sys.argv[2], sys.argv[5]),
       "when": datetime.datetime.utcnow().strftime("%Y-%m-%dT%H:%M:%SZ"), "cores": os.cpu_count(),
       "machine": platform.machine(), "runs": rows, "phases": {}}
for phase, key in (("tiles", "tile_seconds"), ("sampling", "sampling_seconds")):
    runs = [r for r in rows if r["phase"] == phase]
    one = min((r for r in runs if r["layout"] == "1x1"), key=lambda r: r[key])
    two = min((r for r in runs if r["layout"] == "2x1"), key=lambda r: r[key])
    res["phases"][phase] = {"seconds_1x1": one[key], "seconds_2x1": two[key], "speedup": one[key] / two[key],
                            "same_roadmap": len({r["content_hash"] for r in runs}) == 1,
                            "pairs": [a[key] / b[key] for a, b in zip([r for r in runs if r["layout"] == "1x1"],
                                                                       [r for r in runs if r["layout"] == "2x1"])],
                            "cluster": two["cluster"], "units": two["tiles"] if phase == "tiles" else two["samples"]}
    print("bench_cluster: %s: 1x1 %.2f s, 2x1 %.2f s: %.2fx (same roadmap: %s)" %
          (phase, one[key], two[key], one[key] / two[key], res["phases"][phase]["same_roadmap"]))
json.dump(res, open(sys.argv[2], "w"), indent=1)
PY
