#!/bin/bash
# Two bolt binaries (e.g. a build of the commit before a change and one of the change) build the
# same jobs at one thread, alternating, and the content hashes, vertex and edge counts and wall
# times are written to OUT.json: a refactoring that must not change any roadmap shows the same
# hashes; the times are a same-script A/B (each job REPEATS times per binary, default 2, the two
# binaries alternating; the report takes each one's fastest: single runs on this VM varied up to
# 1.4x).
#
#   [REPEATS=2] tools/bench_same_hash.sh BASE_BOLT NEW_BOLT OUT.json [JOB.yaml...]
# Default jobs: the default job, two paper maps (2-D, 3-D), a SPARS2 job and the small arm job.
set -euo pipefail
[[ $# -ge 3 ]] || { echo "usage: $0 BASE_BOLT NEW_BOLT OUT.json [JOB.yaml...]" >&2; exit 2; }
base=$(realpath "$1") new=$(realpath "$2") out=$(realpath -m "$3")
shift 3
cd "$(dirname "$0")/.."
jobs=("$@")
[[ ${#jobs[@]} -gt 0 ]] || jobs=(jobs/default.yaml jobs/paper/level3-2d.yaml jobs/paper/level5-3d.yaml
    jobs/paper/level2-3d-spars2.yaml jobs/arm6/arm6-small.yaml)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
rows=()
for ((r = 0; r < ${REPEATS:-2}; r++)); do
    for job in "${jobs[@]}"; do
        for which in base new; do
            bin=$base
            [[ $which == new ]] && bin=$new
            s=$(date +%s.%N)
            "$bin" build "$job" --out "$tmp/r.h5" --threads 1 > "$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
            e=$(date +%s.%N)
            info=$("$bin" info "$tmp/r.h5" --json)
            rows+=("$(python3 -c 'import json,sys; d=json.loads(sys.argv[4]); print(json.dumps({"job":sys.argv[1],"binary":sys.argv[2],"seconds":float(sys.argv[3]),"content_hash":d["content_hash"],"vertices":d["vertices"],"edges":d["edges"]}))' "$job" "$which" "$(echo "$e - $s" | bc)" "$info")")
            rm -f "$tmp"/r.h5*
            echo "${rows[-1]}" >&2
        done
    done
done
printf '%s\n' "${rows[@]}" | python3 -c '
import json, sys
rows = [json.loads(l) for l in sys.stdin if l.strip()]
json.dump({"command": sys.argv[2], "runs": rows}, open(sys.argv[1], "w"), indent=2)
' "$out" "REPEATS=${REPEATS:-2} tools/bench_same_hash.sh BASE NEW $(realpath --relative-to=. "$out") ${jobs[*]}"
