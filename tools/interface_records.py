#!/usr/bin/env python3
"""The quality criterion's interface records in a checkpoint, against what they could grow to
(issue 13), with the build's counts: per vertex v, the representatives its records name (r or r' of a record (v, r, r'),
stored with r < r'), and the records over the pairs of those (one record per pair is the most
the named representatives allow). One JSON line on stdout. Needs python3-h5py and numpy.
    /usr/bin/python3 tools/interface_records.py CHECKPOINT.h5 > OUT.json
"""
import json
import os
import sys

import h5py
import numpy as np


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
    v, r, rp = ids[:, 0], ids[:, 1], ids[:, 2]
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
            "pairs_of_named": pairs, "records_over_pairs_of_named": len(v) / pairs if pairs else 0.0}


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: interface_records.py CHECKPOINT.h5")
    print(json.dumps(summary(sys.argv[1])))
