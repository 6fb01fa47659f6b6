#!/usr/bin/env bash
# The memory of a build in its quality phase (issue 13): the same checkpoint continued by SAMPLES
# samples with a base binary (e.g. a build of the commit before a change) and with BOLT, one after
# the other in this script, each as the job sets its checkpoints (periodic ones by a forked child,
# the last one in the process). Per run: the build process's peak resident set (GNU time), the
# machine's peak used memory above what it used before the run (free, every second: counts the
# checkpoint child too), wall seconds, the file sizes, and the roadmap's content hash; prints the
# ratios base / BOLT and whether the roadmaps are identical. A run the kernel kills for memory is
# recorded as such (exit 137) with its peaks so far.
#   tools/bench_interface_memory.sh BASE_BOLT BOLT JOB START.h5 SAMPLES OUT.json
set -euo pipefail
BASE="$1"; BOLT="$2"; JOB="$3"; START="$4"; SAMPLES="$5"; OUT="$6"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/bench-iface-XXXXXX")
# shellcheck source=tools/anytime_lib.sh
. "$(cd "$(dirname "$0")" && pwd)/anytime_lib.sh"
staged=""
trap 'rm -rf "$TMP" "$staged"' EXIT
"$BOLT" status "$START" --json >"$TMP/start.json"
start_samples=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['samples'])" "$TMP/start.json")
staged="$(stage_job "$JOB" "max_samples: $((start_samples + SAMPLES))" bench-iface-memory)"
: >"$TMP/rows.jsonl"
for which in base new; do
    bin="$BOLT"; [ "$which" = base ] && bin="$BASE"
    rm -f "$TMP/run.h5" "$TMP/run.h5.log"
    cp "$START" "$TMP/run.h5"
    sync
    used0=$(free -b | awk '/Mem:/{print $3}')
    ( while true; do free -b | awk '/Mem:/{print $3}'; sleep 1; done ) >"$TMP/free.txt" &
    sampler=$!
    s0=$(date +%s.%N)
    set +e
    /usr/bin/time -v "$bin" build "$staged" --out "$TMP/run.h5" --progress none --json >"$TMP/b.json" 2>"$TMP/b.err"
    rc=$?
    set -e
    s1=$(date +%s.%N)
    kill "$sampler"; wait "$sampler" 2>/dev/null || true
    log_bytes=0; [ -f "$TMP/run.h5.log" ] && log_bytes=$(stat -c %s "$TMP/run.h5.log")
    python3 - "$TMP/b.json" "$TMP/b.err" "$TMP/free.txt" "$used0" "$s0" "$s1" "$rc" "$which" "$bin" \
        "$(stat -c %s "$TMP/run.h5")" "$log_bytes" >>"$TMP/rows.jsonl" <<'PY'
import json, re, sys
b_path, err, free, used0, s0, s1, rc, which, binary, file_bytes, log_bytes = sys.argv[1:]
text = open(err).read()
m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", text)
used = [int(l) for l in open(free) if l.strip()]
row = {"binary": which, "path": binary, "exit": int(rc), "wall_seconds": float(s1) - float(s0),
       "peak_rss_bytes": int(m.group(1)) * 1024 if m else None,
       "peak_machine_bytes_above_start": (max(used) - int(used0)) if used else None,
       "file_bytes": int(file_bytes), "log_bytes": int(log_bytes)}
try:
    b = json.load(open(b_path))
    row.update({k: b[k] for k in ("content_hash", "vertices", "edges", "samples", "status")})
    row["outcomes"] = b["outcomes"]
except (ValueError, KeyError):
    row["content_hash"] = None  # killed: no report
print(json.dumps(row))
PY
    echo "bench_interface_memory: $which: $(tail -1 "$TMP/rows.jsonl")"
done
python3 - "$TMP/rows.jsonl" "$OUT" "$JOB" "$START" "$start_samples" "$SAMPLES" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
base, new = rows
res = {"job": sys.argv[3], "start": sys.argv[4], "start_samples": int(sys.argv[5]), "samples": int(sys.argv[6]),
       "runs": rows,
       "same_roadmap": base["content_hash"] is not None and base["content_hash"] == new["content_hash"]}
for key in ("peak_rss_bytes", "peak_machine_bytes_above_start", "file_bytes"):
    if base.get(key) and new.get(key):
        res[key.replace("_bytes", "") + "_ratio_base_over_new"] = base[key] / new[key]
json.dump(res, open(sys.argv[2], "w"), indent=2)
print(f"bench_interface_memory: peak RSS base {base['peak_rss_bytes'] / 2**30:.2f} GiB (exit {base['exit']}), "
      f"new {new['peak_rss_bytes'] / 2**30:.2f} GiB (exit {new['exit']}); same roadmap: {res['same_roadmap']}")
PY
