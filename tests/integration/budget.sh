#!/usr/bin/env bash
# End-to-end: budget.max_seconds is the wall-clock time of one run (issue 16). A build with
# max_seconds 60 exits within 65 s, fresh or resumed, and the resumed run gets the whole
# allowance again (it used to count per phase and add up over resumes, so a resubmitted job got
# none); budget.max_total_seconds caps both phases over all runs. Takes about 2 minutes.
# Usage: budget.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

{
    arm6_job budget
    cat <<'JOB'
budget:
  max_seconds: 60
seed: 3
JOB
} >"$TMP/job.yaml"
# Never complete: only the budget ends these builds.
sed -i 's/max_failures: 300/max_failures: 1000000000/; s/coverage_failures: 150/coverage_failures: 1000000000/' "$TMP/job.yaml"
sed 's/max_seconds: 60/max_total_seconds: 100/' "$TMP/job.yaml" >"$TMP/total.yaml"
OUT="$TMP/a.h5"
field() { python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
run() { # run NAME JOB: one build into OUT; sets rc and wall (seconds)
    local s
    s=$(date +%s.%N)
    "$BOLT" build "$2" --out "$OUT" --progress none --json >"$TMP/$1.json" 2>"$TMP/$1.err"
    rc=$?
    wall=$(python3 -c 'import sys; print(f"{float(sys.argv[2]) - float(sys.argv[1]):.1f}")' "$s" "$(date +%s.%N)")
    "$BOLT" status "$OUT" --json >"$TMP/$1.status" 2>/dev/null
    echo "$1: exit $rc after $wall s: $(field "$TMP/$1.status" build_status), $(field "$TMP/$1.status" samples) samples"
}
within() { python3 -c 'import sys; sys.exit(0 if float(sys.argv[2]) <= float(sys.argv[1]) <= float(sys.argv[3]) else 1)' "$@"; }

run fresh "$TMP/job.yaml"
[ "$rc" -eq 0 ] && [ "$(field "$TMP/fresh.status" build_status)" = "budget reached" ] && ok ||
    bad "fresh build: exit $rc, $(cat "$TMP/fresh.err")"
within "$wall" 55 65 && ok || bad "fresh build: $wall s with max_seconds 60 (want 55 to 65)"
first=$(field "$TMP/fresh.status" samples)

run resumed "$TMP/job.yaml"
[ "$rc" -eq 0 ] && [ "$(field "$TMP/resumed.status" build_status)" = "budget reached" ] && ok ||
    bad "resumed build: exit $rc, $(cat "$TMP/resumed.err")"
within "$wall" 55 65 && ok || bad "resumed build: $wall s with max_seconds 60 (want 55 to 65: the allowance afresh)"
second=$(field "$TMP/resumed.status" samples)
[ "$second" -gt "$first" ] && ok || bad "the resumed build made no progress ($first -> $second samples)"

# Over 100 s of both phases already: max_total_seconds 100 stops the next run at once.
run total "$TMP/total.yaml"
[ "$rc" -eq 0 ] && [ "$(field "$TMP/total.status" build_status)" = "budget reached" ] && ok ||
    bad "max_total_seconds: exit $rc, $(cat "$TMP/total.err")"
within "$wall" 0 15 && ok || bad "max_total_seconds 100 after 120 s of building: ran $wall s"
[ "$(field "$TMP/total.status" samples)" -le $((second + 64)) ] && ok ||
    bad "max_total_seconds: went on from $second to $(field "$TMP/total.status" samples) samples"
finish budget
