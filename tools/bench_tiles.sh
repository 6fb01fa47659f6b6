#!/usr/bin/env bash
# Tile-phase benchmark (issue 4): throughput at 1 and 2 threads, and peak RSS from 100 to
# 1000 tiles. Ratios are against the 1-thread / 100-tile runs made by this same script.
#   tools/bench_tiles.sh [BOLT_BINARY]         (MEMORY_ONLY=1: only the peak RSS part)
# Prints a Markdown table; writes build/bench_tiles.json.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BOLT="${1:-$ROOT/build/tools/bolt}"
TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT
OUT="$ROOT/build/bench_tiles.json"

# A copy of a job with a tile budget and no sampling afterwards (absolute paths).
job_with_tiles() {  # SRC N DEST
  sed -e "s#\.\./\.\./robots#$ROOT/robots#g" -e '/^budget:/,/^[a-z]/{/^  max_/d}' -e '/^budget:$/d' "$1" > "$3"
  printf 'budget:\n  max_tiles: %s\n' "$2" >> "$3"
}

run() {  # JOB THREADS -> "seconds points vertices edges motions rss_kb"
  local json
  json=$(/usr/bin/time -f "%M" -o "$TMP/rss" "$BOLT" build "$1" --out "$TMP/r.h5" --fresh --progress none --threads "$2" --json)
  python3 - "$json" "$(cat "$TMP/rss")" <<'PY'
import json, sys
d = json.loads(sys.argv[1]); l = d["lattice"]
print(l["seconds"], l["points"], l["vertices"], l["edges"], l["motions"], sys.argv[2], d["content_hash"])
PY
}

results=()
if [ "${MEMORY_ONLY:-0}" != 1 ]; then
echo "| run | tiles | threads | tile phase s | points/s | vertices/s | edges/s | peak RSS MiB | hash |"
echo "|---|---|---|---|---|---|---|---|---|"
for spec in "arm6:$ROOT/jobs/arm6/arm6.yaml:1000" "dual_arm12:$ROOT/jobs/dual_arm12/dual_arm12-tiles.yaml:1000"; do
  IFS=: read -r name src tiles <<< "$spec"
  job_with_tiles "$src" "$tiles" "$TMP/$name.yaml"
  for t in 1 2; do
    read -r s p v e m rss h <<< "$(run "$TMP/$name.yaml" "$t")"
    printf '| %s | %s | %s | %.2f | %.0f | %.0f | %.0f | %.1f | %s |\n' "$name" "$tiles" "$t" "$s" \
      "$(echo "$p / $s" | bc -l)" "$(echo "$v / $s" | bc -l)" "$(echo "$e / $s" | bc -l)" "$(echo "$rss / 1024" | bc -l)" "$h"
    results+=("{\"run\":\"$name\",\"tiles\":$tiles,\"threads\":$t,\"seconds\":$s,\"points\":$p,\"vertices\":$v,\"edges\":$e,\"motions\":$m,\"rss_kb\":$rss,\"hash\":\"$h\"}")
    eval "sec_${name}_$t=$s"
  done
  eval "echo \"speedup $name 2 threads vs 1: \$(echo \"\$sec_${name}_1 / \$sec_${name}_2\" | bc -l | cut -c1-5)x\""
done
fi
# Memory from 100 to 1000 tiles (12-DOF, 2 threads): merged in memory as they come (direct),
# and spooled to OUT.tiles (lattice.spool: merged when the last tile is in, which a tile budget
# never reaches here).
for mode in direct spool; do
  for tiles in 100 1000; do
    job_with_tiles "$ROOT/jobs/dual_arm12/dual_arm12-tiles.yaml" "$tiles" "$TMP/mem.yaml"
    flag=false
    [ "$mode" = spool ] && flag=true
    sed -i "s/^  spool: .*/  spool: $flag/" "$TMP/mem.yaml"
    read -r s p v e m rss h <<< "$(run "$TMP/mem.yaml" 2)"
    eval "rss_${mode}_$tiles=$rss"
    echo "dual_arm12 $mode $tiles tiles: peak RSS $(echo "$rss / 1024" | bc -l | cut -c1-6) MiB, $v vertices, $e edges, $(printf '%.1f' "$s") s"
    results+=("{\"run\":\"memory-$mode\",\"tiles\":$tiles,\"threads\":2,\"seconds\":$s,\"points\":$p,\"vertices\":$v,\"edges\":$e,\"rss_kb\":$rss}")
  done
  eval "echo \"$mode: peak RSS 1000 / 100 tiles: \$(echo \"\$rss_${mode}_1000 / \$rss_${mode}_100\" | bc -l | cut -c1-5)\""
done
printf '[%s]\n' "$(IFS=,; echo "${results[*]}")" > "$OUT"
echo "wrote $OUT"
