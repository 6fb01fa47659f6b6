#!/usr/bin/env bash
# Issue 16's memory measurements, into OUT.json (docs/BENCHMARKS.md's block is written from it by
# tools/report_issue16.py):
#   - bolt_bench_memory at 6 joints (10^6 lattice vertices) and 12 (3^12), each part on its own
#   - with FULL=1: peak RSS (GNU time) and content hash of jobs/arm6/arm6-beta.yaml built to
#     completion (3.7 M vertices, 20 M edges; about 10 minutes at 1 thread), and, when
#     BASELINE_BOLT names another bolt binary (an earlier commit), the same build with it, run
#     at the same time so that both see the same machine (without FULL=1, the arm6-beta results
#     already in OUT.json are kept)
#   tools/bench_memory.sh BUILD_DIR OUT.json [THREADS]
set -euo pipefail
BUILD="$1"; OUT="$2"; THREADS="${3:-1}"
SRC="$(cd "$(dirname "$0")/.." && pwd)"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$BUILD/tools/bolt_bench_memory" 6 10 --json >"$TMP/mem6.json"
"$BUILD/tools/bolt_bench_memory" 12 3 --json >"$TMP/mem12.json"
legs=()
if [ "${FULL:-0}" = 1 ]; then
    legs+=("current:$BUILD/tools/bolt")
    [ -n "${BASELINE_BOLT:-}" ] && legs+=("baseline:$BASELINE_BOLT")
    for leg in "${legs[@]}"; do
        name=${leg%%:*}; bin=${leg#*:}
        /usr/bin/time -f '%M %e' -o "$TMP/$name.time" "$bin" build "$SRC/jobs/arm6/arm6-beta.yaml" \
            --out "$TMP/$name.h5" --fresh --threads "$THREADS" --progress none --json >"$TMP/$name.json" &
    done
    wait
fi
/usr/bin/python3 - "$TMP" "$OUT" "$THREADS" "${legs[@]}" <<'PY'
import json, os, sys
tmp, out, threads = sys.argv[1:4]


def commit_of(binary):
    """The commit of the source tree the binary was built in (BUILD/tools/bolt), when it is a git tree."""
    import subprocess
    tree = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(binary))))
    r = subprocess.run(["git", "-C", tree, "describe", "--always", "--dirty"], capture_output=True, text=True)
    return r.stdout.strip() if r.returncode == 0 else "unknown"


res = {"bench_memory": [json.load(open(f"{tmp}/mem6.json")), json.load(open(f"{tmp}/mem12.json"))], "arm6_beta": {}}
if len(sys.argv) == 4 and os.path.exists(out):  # no FULL run: keep the arm6-beta builds measured before
    res["arm6_beta"] = json.load(open(out)).get("arm6_beta", {})
for leg in sys.argv[4:]:
    name = leg.split(":")[0]
    b = json.load(open(f"{tmp}/{name}.json"))
    rss_kb, wall = open(f"{tmp}/{name}.time").read().split()[-2:]
    res["arm6_beta"][name] = {"binary": leg.split(":", 1)[1], "threads": int(threads), "peak_rss_kb": int(rss_kb),
                              "wall_seconds": float(wall), "vertices": b["vertices"], "edges": b["edges"],
                              "status": b["status"], "content_hash": b["content_hash"],
                              "file_bytes": os.path.getsize(f"{tmp}/{name}.h5"), "commit": commit_of(leg.split(":", 1)[1])}
json.dump(res, open(out, "w"), indent=1)
print(json.dumps(res, indent=1))
PY
