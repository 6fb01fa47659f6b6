#!/usr/bin/env bash
# One-command set-up on a fresh Debian bookworm machine (see README):
#   tools/bootstrap.sh run    install what is missing, build, run the default job
#   tools/bootstrap.sh test   install what is missing, build, run every test: the suite (ctest),
#                             then the unit tests under ASan+UBSan and the parallel ones under
#                             TSan (tools/sanitize.sh), then every fuzz target for
#                             BOLT_FUZZ_SECONDS (default 30; tools/fuzz.sh)
#   tools/bootstrap.sh test --plain   the suite only
# Idempotent: installs only missing packages, reuses the build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
mode="${1:-run}"
plain=0
[ "${2:-}" = --plain ] && plain=1
BUILD="${BOLT_BUILD_DIR:-build}"
JOBS="${BOLT_JOBS:-$(nproc)}"

missing=()
while read -r pkg; do
    case "$pkg" in ''|'#'*) continue ;; esac
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done < <(cat tools/deps.txt; [ "$mode" = test ] && [ $plain -eq 0 ] && cat tools/deps-test.txt)
if [ ${#missing[@]} -gt 0 ]; then
    echo "bootstrap: installing ${missing[*]}"
    SUDO=""
    [ "$(id -u)" -ne 0 ] && SUDO="sudo"
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The test set-up (CI) builds with warnings as errors; the run set-up does not insist.
WERROR=OFF
[ "$mode" = test ] && WERROR=ON
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBOLT_WERROR=$WERROR
cmake --build "$BUILD" -j "$JOBS"

case "$mode" in
    run)
        "$BUILD/tools/bolt" run jobs/default.yaml --out-dir out
        ;;
    test)
        ctest --test-dir "$BUILD" -j "$JOBS" --output-on-failure --timeout 1200
        if [ $plain -eq 0 ]; then
            tools/sanitize.sh asan
            tools/sanitize.sh tsan
            tools/fuzz.sh "${BOLT_FUZZ_SECONDS:-30}"
        fi
        ;;
    *)
        echo "usage: tools/bootstrap.sh run|test" >&2
        exit 2
        ;;
esac
