#!/usr/bin/env python3
"""The quality criterion's interface records in a checkpoint, against what they could grow to
(issue 13), with the build's counts: per vertex v, the representatives its records name (r or r' of a record (v, r, r'),
stored with r < r'), the records over the pairs of those (one record per pair is the most
the named representatives allow), and the records whose pair is settled for q = 1 to 3 (they keep
bare sides: docs/STRETCH.md). One JSON line on stdout. Needs python3-h5py and numpy.
    /usr/bin/python3 tools/interface_records.py CHECKPOINT.h5 > OUT.json
"""
import json
import os
import sys

import h5py
import numpy as np


def settled_summary(x, cont, v, r, rp, chunk=1 << 20):
    """Per quality stretch q: the fraction of records whose pair is settled, |r v| + |v r'| <= q |r r'|
    (SpannerBuilder::settledPair: such a pair can never ask for an addition), and percentiles of
    the ratio (|r v| + |v r'|) / |r r'|, in the roadmap's L1 metric (the shorter arc on continuous
    joints)."""
    def l1(a, b):
        dd = np.abs(x[a] - x[b])
        dd[:, cont] = np.minimum(dd[:, cont], 2 * np.pi - dd[:, cont])
        return dd.sum(1)
    ratios = []
    for i in range(0, len(v), chunk):
        s = slice(i, i + chunk)
        ratios.append((l1(r[s], v[s]) + l1(v[s], rp[s])) / l1(r[s], rp[s]))
    ratio = np.concatenate(ratios) if ratios else np.zeros(0)
    qs = (1.0, 1.5, 2.0, 3.0)
    return {"settled_fraction": {f"{q:g}": float(np.mean(ratio <= q)) if len(ratio) else 0.0 for q in qs},
            "ratio_percentiles": {str(p): float(np.percentile(ratio, p)) for p in (5, 25, 50, 75, 95)} if len(ratio) else {}}


def summary(path):
    with h5py.File(path, "r") as f:
        c = f["checkpoint"]
        ids = c["interface_ids"][...].astype(np.int64)  # [I, 3]: v, r, r'
        # bit 0: side A set, bit 1: side B set; from format 4 bit 2: A bare, bit 3: B bare (no points)
        flags = c["interface_flags"][...]
        point_rows = int(c["interface_points"].shape[0])
        n = int(f["roadmap/vertices"].shape[0])
        edges = int(f["roadmap/edges"].shape[0])
        samples = int(c.attrs["samples"])
        seconds = float(c.attrs["lattice_seconds"]) + float(c.attrs["sampling_seconds"])
        names = c.attrs["outcome_names"]
        names = (names.decode() if isinstance(names, bytes) else str(names)).split(",")
        outcomes = dict(zip(names, (int(x) for x in c["outcomes"][...])))
        x = f["roadmap/vertices"][...]
        cont = f["roadmap/continuous"][...].astype(bool) if "continuous" in f["roadmap"] else np.zeros(x.shape[1], bool)
    v, r, rp = ids[:, 0], ids[:, 1], ids[:, 2]
    settled = settled_summary(x, cont, v, r, rp)
    named = np.unique(np.concatenate([v * n + r, v * n + rp]))  # distinct (v, representative)
    per_v = np.bincount(named // n, minlength=n)
    pairs = int((per_v * (per_v - 1) // 2).sum())
    with_records = per_v > 0
    return {"file": path, "file_bytes": os.path.getsize(path), "build_seconds": seconds, "samples": samples,
            "vertices": n, "edges": edges, "outcomes": outcomes, "records": int(len(v)),
            "records_both_sides": int(np.count_nonzero((flags & 3) == 3)),
            "records_bare": int(np.count_nonzero((flags & 12) != 0)), "point_rows": point_rows,
            "vertices_with_records": int(np.count_nonzero(with_records)),
            "named_per_vertex_mean": float(per_v[with_records].mean()) if with_records.any() else 0.0,
            "named_per_vertex_p50": float(np.median(per_v[with_records])) if with_records.any() else 0.0,
            "named_per_vertex_max": int(per_v.max()) if n else 0,
            "pairs_of_named": pairs, "records_over_pairs_of_named": len(v) / pairs if pairs else 0.0,
            "settled": settled}


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: interface_records.py CHECKPOINT.h5")
    print(json.dumps(summary(sys.argv[1])))
