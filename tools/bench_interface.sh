#!/usr/bin/env bash
# The quality criterion's interface data at 6 joints (issue 13): jobs/arm6/arm6-small.yaml as it
# is (the quality criterion never switches on within its 20000-sample budget) against the same
# job with delayed_quality off (quality on from the first sample): sampling time, peak RSS
# (GNU time), interface records per vertex (h5py on the checkpoint). One thread, same process
# conditions; writes OUT.json.
#   tools/bench_interface.sh BOLT OUT.json
set -euo pipefail
BOLT="$1"; OUT="$2"
SRC="$(cd "$(dirname "$0")/.." && pwd)"
TMP=$(mktemp -d)
q="$SRC/jobs/arm6/.bench-interface-$$.yaml"
trap 'rm -rf "$TMP" "$q"' EXIT
sed 's/^  switches:/  switches:\n    delayed_quality: false/' "$SRC/jobs/arm6/arm6-small.yaml" >"$q"
for leg in delayed:"$SRC/jobs/arm6/arm6-small.yaml" from_start:"$q"; do
    name=${leg%%:*}; job=${leg#*:}
    /usr/bin/time -f '%M' -o "$TMP/$name.rss" "$BOLT" build "$job" --out "$TMP/$name.h5" --fresh --threads 1 \
        --progress none --json >"$TMP/$name.json"
done
/usr/bin/python3 - "$TMP" "$OUT" <<'PY'
import collections, json, sys, h5py
tmp, out = sys.argv[1:]
res = {}
for name in ("delayed", "from_start"):
    b = json.load(open(f"{tmp}/{name}.json"))
    with h5py.File(f"{tmp}/{name}.h5", "r") as f:
        ids = f["checkpoint/interface_ids"][...]
        n = f["roadmap/vertices"].shape[0]
    per = collections.Counter(int(v) for v in ids[:, 0]) if len(ids) else {}
    res[name] = {"vertices": b["vertices"], "edges": b["edges"], "samples": b["samples"],
                 "sampling_seconds": b["sampling_seconds"], "peak_rss_kb": int(open(f"{tmp}/{name}.rss").read().split()[-1]),
                 "interface_records": int(len(ids)), "records_per_vertex": len(ids) / n,
                 "max_records_per_vertex": max(per.values()) if per else 0,
                 "quality_edges": b["outcomes"]["quality_edge"], "quality_paths": b["outcomes"]["quality_path"]}
d, q = res["delayed"], res["from_start"]
res["sampling_time_ratio"] = q["sampling_seconds"] / d["sampling_seconds"]
res["rss_bytes_per_record"] = (q["peak_rss_kb"] - d["peak_rss_kb"]) * 1024 / max(1, q["interface_records"])
json.dump(res, open(out, "w"), indent=1)
print(json.dumps(res, indent=1))
PY
