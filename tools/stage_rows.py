"""One row per stage of a checkpoint continued through sample stages (tools/anytime_continue.sh,
tools/bench_quality_stretch.sh): from each stage's build JSON (PREFIX-N.build.json or N.build.json),
tools/interface_records.py summary (.records.json) and GNU time output (.time.txt) in a folder, the
additions per sample since the stage before (all, and the quality criterion's), the outcomes, the
interface records, the file size and the peak resident set."""
import json
import os
import re

QUALITY = ("quality_edge", "quality_path")


def load(path):
    with open(path) as f:
        return json.load(f)


def stage_rows(folder, stages, start_records, prefix=""):
    prev, rows = start_records, []
    for n in stages:
        base = os.path.join(folder, f"{prefix}{n}")
        b, rec = load(base + ".build.json"), load(base + ".records.json")
        m = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(base + ".time.txt").read())
        ds = rec["samples"] - prev["samples"]
        diff = {k: rec["outcomes"].get(k, 0) - prev["outcomes"].get(k, 0) for k in rec["outcomes"]}
        adds = sum(v for k, v in diff.items() if k != "nothing")
        rows.append({"samples": rec["samples"], "added_samples": ds, "vertices": rec["vertices"], "edges": rec["edges"],
                     "outcomes_since_previous": diff, "additions_per_sample": adds / ds if ds else None,
                     "quality_additions_per_sample": sum(diff.get(k, 0) for k in QUALITY) / ds if ds else None,
                     "records": rec["records"], "records_both_sides": rec["records_both_sides"],
                     "records_bare": rec.get("records_bare"), "named_per_vertex_mean": rec["named_per_vertex_mean"],
                     "file_bytes": rec["file_bytes"], "peak_rss_bytes": int(m.group(1)) * 1024 if m else None,
                     "sampling_seconds": b.get("sampling_seconds"), "status": b.get("status"),
                     "content_hash": b.get("content_hash"), "quality_stretch": b.get("quality_stretch"),
                     "max_failures": b.get("max_failures"), "consecutive_failures": b.get("consecutive_failures")})
        prev = rec
    return rows


def load_start(folder):
    """The start's tools/interface_records.py summary and `bolt status --json`, as the scripts save them."""
    return load(os.path.join(folder, "start.records.json")), load(os.path.join(folder, "start.json"))
