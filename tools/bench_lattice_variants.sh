#!/usr/bin/env bash
# Where a 6-joint roadmap's vertices come from (issue 13): one job built to SAMPLES samples as it
# is (from 4 joints without lattice edges: the body-centred lattice), with the cubic lattice
# thinned at Delta (lattice.pattern: cubic, lattice.thin auto = 1), thinned at 2 Delta
# (lattice.thin: 2) and without the lattice (algorithm.switches.lattice: false), two builds at a
# time, one thread each (builds are the same for every thread count); each roadmap then verified
# (`bolt verify --json` with VERIFY flags). Writes OUT.json: each variant's build summary
# (vertices by type, edges, outcomes, content hash) and verification.
#   tools/bench_lattice_variants.sh BOLT JOB SAMPLES OUT.json [verify flags...]
set -euo pipefail
BOLT="$1"; JOB="$2"; SAMPLES="$3"; OUT="$4"
shift 4
[ -x "$BOLT" ] || { echo "bench_lattice_variants: $BOLT: not an executable" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
source "$here/anytime_lib.sh"
TMP=$(mktemp -d)
staged=()
trap 'rm -rf "$TMP"; rm -f "${staged[@]}"' EXIT
# The three variants, each a copy of JOB beside it (relative paths stay valid).
base=$(stage_job "$JOB" "max_samples: $SAMPLES" lv-centred 1); staged+=("$base")
grep -q '^lattice:' "$base" || { echo "bench_lattice_variants: $JOB: needs a lattice section (thin: auto)" >&2; exit 2; }
grep -q '^  pattern:' "$base" && { echo "bench_lattice_variants: $JOB: sets lattice.pattern (the variants set it)" >&2; exit 2; }
thin1=$(stage_job "$JOB" "max_samples: $SAMPLES" lv-thin1 1); staged+=("$thin1")
sed -i 's/^lattice:/lattice:\n  pattern: cubic/' "$thin1"
thin2=$(stage_job "$JOB" "max_samples: $SAMPLES" lv-thin2 1); staged+=("$thin2")
sed -i -e 's/^  thin: .*/  thin: 2/' -e 's/^lattice:/lattice:\n  pattern: cubic/' "$thin2"
grep -q '^  thin: 2' "$thin2" || { echo "bench_lattice_variants: $JOB: lattice.thin not set in the job" >&2; exit 2; }
none=$(stage_job "$JOB" "max_samples: $SAMPLES" lv-none 1); staged+=("$none")
grep -v -e '^lattice:' -e '^  thin: ' "$base" | sed '/^  coverage_failures:/a\  switches:\n    lattice: false' >"$none"
grep -q '^    lattice: false' "$none" || { echo "bench_lattice_variants: $JOB: no algorithm.coverage_failures line to put the switch after" >&2; exit 2; }
run() {  # label job
    "$BOLT" build "$2" --out "$TMP/$1.h5" --fresh --progress none --json >"$TMP/$1.build.json" 2>"$TMP/$1.err"
    echo "bench_lattice_variants: $1 built $(date -u +%H:%M:%S)" >&2
}
run centred "$base" & p1=$!
run thin1 "$thin1" & p2=$!
wait $p1; wait $p2
run thin2 "$thin2" & p1=$!
run none "$none" & p2=$!
wait $p1; wait $p2
for v in centred thin1 thin2 none; do
    "$BOLT" verify "$TMP/$v.h5" "$JOB" --json "$@" >"$TMP/$v.verify.json"
done
python3 - "$TMP" "$OUT" "$BOLT" "$JOB" "$SAMPLES" "$*" <<'PY'
import json, os, sys
tmp, out, bolt, job, samples, flags = sys.argv[1:]
names = {"centred": "body-centred lattice (the default)", "thin1": "cubic lattice thinned at Delta",
         "thin2": "cubic lattice thinned at 2 Delta", "none": "no lattice"}
rows = []
for v in ("centred", "thin1", "thin2", "none"):
    b = json.load(open(os.path.join(tmp, v + ".build.json")))
    ver = json.load(open(os.path.join(tmp, v + ".verify.json")))
    rows.append({"variant": names[v], "build": b, "verify": ver})
json.dump({"bolt": bolt, "job": job, "samples": int(samples), "verify_flags": flags, "variants": rows},
          open(out, "w"), indent=2, sort_keys=True)
for r in rows:
    b, ver = r["build"], r["verify"]
    t = b["vertex_types"]
    print(f"bench_lattice_variants: {r['variant']}: {b['vertices']} vertices (lattice {t['lattice']}, coverage "
          f"{t['coverage']}), {b['edges']} edges, coverage {ver['coverage']:.3f}, blocked solved "
          f"{ver['blocked']['solved']}/{ver['blocked']['queries']}")
PY
