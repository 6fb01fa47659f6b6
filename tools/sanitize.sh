#!/usr/bin/env bash
# Sanitizer runs (issue 17), called by .ci/run after the test suite:
#   tools/sanitize.sh asan   the unit tests (bolt_unit_tests, bolt_robot_tests) under
#                            AddressSanitizer + UndefinedBehaviorSanitizer
#   tools/sanitize.sh tsan   the parallel tests (tiles, sampling, executor, checker, planner)
#                            under ThreadSanitizer
# Each builds its own folder (BOLT_SANITIZE_BUILD_DIR, default build-asan / build-tsan) with
# -DBOLT_SANITIZE; every finding is fatal, so a finding fails the run. Suppressions, each with
# its reason, are in tools/sanitizers/. The asan folder is tools/fuzz.sh's: clang with
# -DBOLT_FUZZ=ON (ASan + UBSan plus the fuzzer's coverage counters), one build for both.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-}"
JOBS="${BOLT_JOBS:-$(nproc)}"
case "$mode" in
    asan) flags="address,undefined" ;;
    tsan) flags="thread" ;;
    *) echo "usage: tools/sanitize.sh asan|tsan" >&2; exit 2 ;;
esac
BUILD="${BOLT_SANITIZE_BUILD_DIR:-build-$mode}"
supp="$(pwd)/tools/sanitizers"
if [ "$mode" = asan ]; then
    command -v clang++ >/dev/null || { echo "sanitize: needs clang (tools/bootstrap.sh test installs it)" >&2; exit 2; }
    cmake -S . -B "$BUILD" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DBOLT_WERROR=ON -DBOLT_FUZZ=ON >/dev/null
else
    cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBOLT_WERROR=ON -DBOLT_SANITIZE="$flags" >/dev/null
fi
cmake --build "$BUILD" -j "$JOBS" --target bolt_unit_tests bolt_robot_tests
# The tests find the tools they run (none of these do) and the data relative to the source tree.
# Each test binary runs as 4 x JOBS gtest shards (GTEST_TOTAL_SHARDS), JOBS at a time over both
# binaries, so that both cores stay busy although most tests use one thread and a few take
# minutes here; a shard's output is shown when it fails.
LOGS="$BUILD/sanitize-logs"
rm -rf "$LOGS"
mkdir -p "$LOGS"
SHARDS=$((4 * JOBS))
sharded() {  # NAME BINARY [gtest args...]
    local name=$1 bin=$2 k
    shift 2
    for ((k = 0; k < SHARDS; k++)); do
        while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
        (
            rc=0
            GTEST_TOTAL_SHARDS=$SHARDS GTEST_SHARD_INDEX=$k "$bin" --gtest_brief=1 "$@" >"$LOGS/$name.$k.log" 2>&1 || rc=$?
            echo $rc >"$LOGS/$name.$k.rc"
        ) &
    done
}
case "$mode" in
    asan)
        export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"
        export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
        export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$supp/ubsan.supp"
        sharded unit "$BUILD/tests/bolt_unit_tests"
        # Not under ASan: ArmSpanner.Bolt3DofArmIsASpannerOfADensePrmStar (a dense PRM* reference,
        # 15 s in the plain build, over 15 minutes in this instrumented one). Its code (collision
        # checks, the PRM reference, the spanner) runs in the other tests here; TSan runs it.
        sharded robot "$BUILD/tests/bolt_robot_tests" --gtest_filter='-ArmSpanner.Bolt3DofArmIsASpannerOfADensePrmStar'
        ;;
    tsan)
        export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
        # The tests that run work on more than one thread.
        sharded unit "$BUILD/tests/bolt_unit_tests" \
            --gtest_filter='Executor.*:Build.TwoThreads*:Build.TheParallel*:Resume.*:Lattice*:TileSpool*:CheckpointedBuild.*:BoltPlanner.*:Cluster.*'
        sharded robot "$BUILD/tests/bolt_robot_tests" \
            --gtest_filter='ArmSpace.ManyThreadsAgreeWithOne:Collision.TwoThreadsGiveTheSameAnswersAsOne:ArmSpanner.*'
        ;;
esac
wait
failed=0
for f in "$LOGS"/*.rc; do
    if [ "$(cat "$f")" != 0 ]; then
        log=${f%.rc}.log
        echo "sanitize: $mode: $(basename "${f%.rc}") FAILED (exit $(cat "$f")):" >&2
        tail -n 60 "$log" >&2
        failed=1
    fi
done
[ $failed -eq 0 ] || exit 1
grep -h "tests from .* ran\|PASSED" "$LOGS"/*.log
echo "sanitize: $mode clean"
