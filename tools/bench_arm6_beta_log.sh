#!/usr/bin/env bash
# Issue 16, incremental checkpoints: jobs/arm6/arm6-beta.yaml (3.7 M vertices, 20 M edges) built to
# completion at the default checkpoint settings (every 300 s; after the first full checkpoint the
# periodic ones are records of OUT.log), 1 thread: peak RSS (GNU time), wall time, content hash and
# every checkpoint event, into OUT.json (tools/report_issue16.py reads every arm6-beta-log*.json
# beside memory.json). Further arguments go to bolt build (e.g. --checkpoint-interval 60
# --checkpoint-max-overhead 1: a checkpoint every minute, records through the tile phase).
# 8-12 minutes. Usage: tools/bench_arm6_beta_log.sh BUILD OUT.json [BOLT BUILD ARGS...]
set -euo pipefail
BUILD=$(cd "$1" && pwd)
OUT=$2
shift 2
SRC=$(cd "$(dirname "$0")/.." && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
/usr/bin/time -f '%M %e' -o "$TMP/time" "$BUILD/tools/bolt" build "$SRC/jobs/arm6/arm6-beta.yaml" --out "$TMP/b.h5" \
    --fresh --threads 1 --progress lines --json "$@" >"$TMP/out.json" 2>"$TMP/err.log"
/usr/bin/python3 - "$TMP" "$OUT" "$(git -C "$SRC" describe --always --dirty)" "$*" <<'PY'
import json, sys
tmp, out, commit, args = sys.argv[1:5]
rss_kb, wall = open(f"{tmp}/time").read().split()
final = json.load(open(f"{tmp}/out.json"))
events = [json.loads(l) for l in open(f"{tmp}/err.log") if l.startswith("{")]
cks = [{k: e.get(k) for k in ("writes", "seconds", "bytes", "phase", "status", "incremental")}
       for e in events if e["event"] == "checkpoint"]
json.dump({"job": "jobs/arm6/arm6-beta.yaml", "threads": 1, "args": args, "commit": commit, "peak_rss_bytes": int(rss_kb) * 1024,
           "wall_seconds": float(wall), "vertices": final["vertices"], "edges": final["edges"],
           "content_hash": final["content_hash"], "checkpoints": cks}, open(out, "w"), indent=1)
print(open(out).read())
PY
