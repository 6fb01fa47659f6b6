#!/usr/bin/env bash
# The checkpoint log of a long build, two binaries from one checkpoint (issue 13: in the quality
# phase the log grew to 25 GB beside an 8.5 GB checkpoint). Each binary continues its own copy of
# START.h5 by SAMPLES samples at once, one thread each, with periodic checkpoints every INTERVAL
# seconds (stretched by checkpoint.max_overhead as in any build); OUT.h5.log and OUT.h5 are
# polled every 10 s. Writes OUT.json: per binary every checkpoint event (full or a log record,
# its bytes), the polled sizes, the largest log and its ratio to the checkpoint beside it, and
# the final content hash (the same work: the same roadmap).
#   tools/bench_checkpoint_log.sh BASE_BOLT NEW_BOLT JOB START.h5 SAMPLES INTERVAL OUT.json
set -euo pipefail
BASE="$1"; NEW="$2"; JOB="$3"; START="$4"; SAMPLES="$5"; INTERVAL="$6"; OUT="$7"
for b in "$BASE" "$NEW"; do [ -x "$b" ] || { echo "bench_checkpoint_log: $b: not an executable" >&2; exit 2; }; done
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/anytime_lib.sh"
start_samples=$("$NEW" status "$START" --json | python3 -c "import json,sys; print(json.load(sys.stdin)['samples'])")
TMP=$(mktemp -d)
st=$(stage_job "$JOB" "max_samples: $((start_samples + SAMPLES))" ckptlog 1)
trap 'rm -rf "$TMP"; rm -f "$st"' EXIT
run() {  # label binary
    mkdir -p "$TMP/$1"
    cp "$START" "$TMP/$1/ck.h5"
    "$2" build "$st" --out "$TMP/$1/ck.h5" --checkpoint-interval "$INTERVAL" --progress lines --json \
        >"$TMP/$1/build.json" 2>"$TMP/$1/progress.jsonl"
}
run base "$BASE" & pb=$!
run new "$NEW" & pn=$!
t0=$(date +%s)
while kill -0 $pb 2>/dev/null || kill -0 $pn 2>/dev/null; do
    for l in base new; do
        printf '%s %s %s %s\n' "$l" "$(( $(date +%s) - t0 ))" "$(stat -c %s "$TMP/$l/ck.h5" 2>/dev/null || echo 0)" \
            "$(stat -c %s "$TMP/$l/ck.h5.log" 2>/dev/null || echo 0)" >>"$TMP/sizes.txt"
    done
    sleep 10
done
wait $pb; wait $pn
python3 - "$TMP" "$OUT" "$BASE" "$NEW" "$JOB" "$START" "$start_samples" "$SAMPLES" "$INTERVAL" <<'PY'
import json, os, sys
tmp, out, base, new, job, start, start_samples, samples, interval = sys.argv[1:]
doc = {"base": base, "new": new, "job": job, "start": start, "start_samples": int(start_samples),
       "samples": int(samples), "interval": float(interval), "runs": {}}
sizes = [l.split() for l in open(os.path.join(tmp, "sizes.txt"))]
for label in ("base", "new"):
    events = []
    for line in open(os.path.join(tmp, label, "progress.jsonl")):
        try:
            e = json.loads(line)
        except ValueError:
            continue
        if e.get("event") == "checkpoint":
            events.append({"bytes": e.get("bytes"), "incremental": bool(e.get("incremental")), "phase": e.get("phase"),
                           "seconds": e.get("seconds"), "status": e.get("status")})
    polled = [{"t": int(t), "out_bytes": int(o), "log_bytes": int(g)} for l, t, o, g in sizes if l == label]
    worst = max(polled, key=lambda p: p["log_bytes"]) if polled else {"log_bytes": 0, "out_bytes": 0}
    summary = json.load(open(os.path.join(tmp, label, "build.json")))
    doc["runs"][label] = {"events": events, "polled": polled, "full_writes": sum(not e["incremental"] for e in events),
                          "records": sum(e["incremental"] for e in events),
                          "max_log_bytes": worst["log_bytes"], "out_bytes_then": worst["out_bytes"],
                          "max_log_over_out": worst["log_bytes"] / worst["out_bytes"] if worst["out_bytes"] else None,
                          "content_hash": summary.get("content_hash"), "samples": summary.get("samples"),
                          "status": summary.get("status")}
doc["same_roadmap"] = doc["runs"]["base"]["content_hash"] == doc["runs"]["new"]["content_hash"]
json.dump(doc, open(out, "w"), indent=2, sort_keys=True)
for label, r in doc["runs"].items():
    print(f"bench_checkpoint_log: {label}: {r['full_writes']} full writes, {r['records']} log records, largest log "
          f"{r['max_log_bytes'] / 2**20:.0f} MiB beside {r['out_bytes_then'] / 2**20:.0f} MiB, hash {r['content_hash']}")
PY
