#!/usr/bin/env bash
# The spanner benchmark of docs/BENCHMARKS.md (not part of the test suite: it takes long).
#   tools/bench_spanner.sh [SEEDS_3D]     default 10 seeds in 2-D and SEEDS_3D (default 10) in 3-D
# Writes docs/bench/{results,spanner}-{2d,3d}.{json,md} and the plots under docs/bench/{2d,3d}.
set -euo pipefail
cd "$(dirname "$0")/.."
SEEDS3=${1:-10}
BOLT=${BOLT:-build/tools/bolt}
"$BOLT" bench --dims 2 --seeds 10 --queries 1000 --ompl-cap 10 \
    --json docs/bench/results-2d.json --markdown docs/bench/spanner-2d.md --plots docs/bench/2d
"$BOLT" bench --dims 3 --seeds "$SEEDS3" --queries 1000 --ompl-cap 10 --no-ablation \
    --json docs/bench/results-3d.json --markdown docs/bench/spanner-3d.md --plots docs/bench/3d
