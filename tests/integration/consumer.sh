#!/usr/bin/env bash
# Bolt as an installed library (issue 14): install the build into a fresh prefix, configure and
# build tests/consumer (a project outside the tree, find_package(bolt)) against that prefix
# alone, and plan a query on a roadmap the installed `bolt` wrote.
# Usage: consumer.sh BUILD_DIR SOURCE_DIR
set -u
BUILD=$(cd "$1" && pwd)
SRC=$(cd "$2" && pwd)
BOLT=unused
source "$(dirname "$0")/lib.sh"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

cmake --install "$BUILD" --prefix "$TMP/prefix" >"$TMP/install.log" 2>&1 && ok || bad "install: $(tail -5 "$TMP/install.log")"
[ -f "$TMP/prefix/lib/cmake/bolt/bolt-config.cmake" ] && [ -x "$TMP/prefix/bin/bolt" ] && ok || bad "installed tree incomplete"
# The application layer's headers are not installed.
[ ! -e "$TMP/prefix/include/bolt/run" ] && [ -f "$TMP/prefix/include/bolt/storage/roadmap_file.hpp" ] && ok ||
    bad "installed headers"
cmake -S "$SRC/tests/consumer" -B "$TMP/cb" -DCMAKE_PREFIX_PATH="$TMP/prefix" -DCMAKE_BUILD_TYPE=Release \
    >"$TMP/configure.log" 2>&1 && ok || bad "configure: $(grep -A5 'CMake Error' "$TMP/configure.log" | head -8)"
cmake --build "$TMP/cb" >"$TMP/build.log" 2>&1 && ok || bad "build: $(tail -8 "$TMP/build.log")"
# Nothing of the consumer's build points into Bolt's build tree (its build files, compile and
# link lines; the installed libraries' debug info names the folder they were compiled in).
if grep -rqF --include='*.make' --include='*.txt' --include='*.cmake' --include='*.d' -- "$BUILD" "$TMP/cb"; then
    bad "the consumer uses Bolt's build tree: $(grep -rlF --include='*.make' --include='*.txt' --include='*.cmake' \
        --include='*.d' -- "$BUILD" "$TMP/cb" | head -3)"
else ok; fi
"$TMP/prefix/bin/bolt" build "$SRC/jobs/default.yaml" --out "$TMP/d.h5" --progress none >/dev/null 2>"$TMP/err" && ok ||
    bad "installed bolt build: $(cat "$TMP/err")"
"$TMP/cb/plan_on_roadmap" "$TMP/d.h5" "$SRC/robots/maps/paper/level3.ppm" 2 2 47 47 >"$TMP/out" 2>&1 &&
    grep -q '^solved: ' "$TMP/out" && ok || bad "consumer query: $(cat "$TMP/out")"
"$TMP/cb/plan_on_roadmap" "$TMP/missing.h5" "$SRC/robots/maps/paper/level3.ppm" 2 2 47 47 >"$TMP/out" 2>&1
[ $? -eq 2 ] && grep -q "missing.h5" "$TMP/out" && ok || bad "consumer on a missing file: $(cat "$TMP/out")"
finish consumer
