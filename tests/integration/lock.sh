#!/usr/bin/env bash
# End-to-end: one writer per output file (issue 17). A second `bolt build` with the same --out
# while the first runs is refused at once (exit 2, one line naming the file and the running
# build) and leaves the first undisturbed; a build killed with -9 leaves no lock behind.
# Usage: lock.sh BOLT SOURCE_DIR
set -u
BOLT=$1
source "$(dirname "$0")/lib.sh"
SRC=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null; rm -rf "$TMP"' EXIT

{
    arm6_job lock
    cat <<'JOB'
budget:
  max_seconds: 60
seed: 3
JOB
} >"$TMP/job.yaml"
sed -i 's/max_failures: 300/max_failures: 1000000/; s/coverage_failures: 150/coverage_failures: 500000/' "$TMP/job.yaml"
OUT="$TMP/a.h5"
LOCK="$TMP/.a.h5.lock"

wait_for_lock() {  # until the lock file names a pid (the build holds it), at most 30 s
    for _ in $(seq 300); do
        grep -q '^pid ' "$LOCK" 2>/dev/null && return 0
        sleep 0.1
    done
    return 1
}

"$BOLT" build "$TMP/job.yaml" --out "$OUT" --progress none >/dev/null 2>"$TMP/first.err" &
first=$!
wait_for_lock && ok || bad "the first build never took its lock"
start=$(date +%s.%N)
expect_refused "a second writer" "is being written by another build (pid $first" \
    "$BOLT" build "$TMP/job.yaml" --out "$OUT" --progress none
python3 -c "import sys; sys.exit(0 if float(sys.argv[2]) - float(sys.argv[1]) < 5 else 1)" "$start" "$(date +%s.%N)" &&
    ok || bad "the refusal was not at once"
grep -qF "$OUT" "$TMP/refused.err" && ok || bad "the refusal does not name the file: $(cat "$TMP/refused.err")"
# Also with --fresh: nothing of the first build's file is touched.
expect_refused "a second writer with --fresh" "is being written by another build" \
    "$BOLT" build "$TMP/job.yaml" --out "$OUT" --fresh --progress none
kill -0 $first 2>/dev/null && ok || bad "the first build did not survive the second"
# The first ends as it would have: SIGTERM -> checkpoint and exit 75, a readable file.
kill -TERM $first
wait $first
rc=$?
[ $rc -eq 75 ] && ok || bad "first build exit $rc after SIGTERM: $(cat "$TMP/first.err")"
"$BOLT" status "$OUT" >/dev/null 2>&1 && ok || bad "the first build's checkpoint is unreadable"

# kill -9 leaves no lock: the next build resumes.
"$BOLT" build "$TMP/job.yaml" --out "$OUT" --progress none >/dev/null 2>"$TMP/second.err" &
second=$!
wait_for_lock && sleep 1 && ok || bad "the resumed build never took its lock"
kill -9 $second
wait $second 2>/dev/null
"$BOLT" build "$TMP/job.yaml" --out "$OUT" --progress none >/dev/null 2>"$TMP/third.err" &
third=$!
sleep 2
kill -TERM $third
wait $third
rc=$?
[ $rc -eq 75 ] && ! grep -q "being written" "$TMP/third.err" && ok ||
    bad "a build after kill -9 of the holder: exit $rc: $(cat "$TMP/third.err")"
# Another output beside it is not locked by this one.
"$BOLT" build "$SRC/jobs/default.yaml" --out "$TMP/b.h5" --progress none >/dev/null 2>"$TMP/err" && ok ||
    bad "another output: $(cat "$TMP/err")"
finish lock
