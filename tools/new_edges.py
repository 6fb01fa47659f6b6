#!/usr/bin/env python3
"""What a build added between two of its checkpoints (issue 13: what keeps the quality phase's
rate of additions up): the edges of LATER that EARLIER lacks, their L1 lengths over Delta, the
share that touch a vertex added in between, the types of the older endpoints, and the vertices
added per type. One JSON line on stdout. Needs python3-h5py and numpy.
    /usr/bin/python3 tools/new_edges.py EARLIER.h5 LATER.h5 > OUT.json
"""
import json
import sys

import h5py
import numpy as np

TYPES = ("lattice", "coverage", "connectivity", "interface", "quality")


def load(path):
    with h5py.File(path, "r") as f:
        g = f["roadmap"]
        x = g["vertices"][...]
        cont = g["continuous"][...].astype(bool) if "continuous" in g else np.zeros(x.shape[1], bool)
        return {"x": x, "edges": g["edges"][...].astype(np.int64), "types": g["vertex_types"][...],
                "cont": cont, "delta": float(g.attrs["delta"]), "samples": int(f["checkpoint"].attrs["samples"])}


def main(earlier, later):
    a, b = load(earlier), load(later)
    n0, n1 = len(a["x"]), len(b["x"])
    if n1 < n0 or not np.array_equal(a["x"], b["x"][:n0]):
        sys.exit(f"new_edges: {later} does not continue {earlier} (vertices differ)")
    key = lambda e: np.minimum(e[:, 0], e[:, 1]) * n1 + np.maximum(e[:, 0], e[:, 1])
    new = b["edges"][~np.isin(key(b["edges"]), key(a["edges"]))]
    d = np.abs(b["x"][new[:, 0]] - b["x"][new[:, 1]])
    d[:, b["cont"]] = np.minimum(d[:, b["cont"]], 2 * np.pi - d[:, b["cont"]])
    length = d.sum(1) / b["delta"]
    touches = (new[:, 0] >= n0) | (new[:, 1] >= n0)
    old = new[~touches]
    t = b["types"]
    added = np.bincount(t[n0:], minlength=len(TYPES)) if n1 > n0 else np.zeros(len(TYPES), int)
    out = {"earlier": earlier, "later": later, "samples": [a["samples"], b["samples"]], "vertices": [n0, n1],
           "edges": [len(a["edges"]), len(b["edges"])], "new_edges": int(len(new)),
           "removed_edges": int(np.count_nonzero(~np.isin(key(a["edges"]), key(b["edges"])))),
           "new_edge_length_over_delta_percentiles": {str(p): float(np.percentile(length, p)) for p in (5, 25, 50, 75, 95)}
           if len(new) else {},
           "new_edges_touching_new_vertices": float(touches.mean()) if len(new) else 0.0,
           "new_edges_per_new_vertex": float(touches.sum() / (n1 - n0)) if n1 > n0 else None,
           "new_vertices_by_type": {TYPES[i]: int(added[i]) for i in range(len(TYPES))},
           "old_edges_endpoint_type_share": {TYPES[i]: float(np.mean((t[old[:, 0]] == i) | (t[old[:, 1]] == i)))
                                             for i in range(len(TYPES))} if len(old) else {}}
    print(json.dumps(out))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit("usage: new_edges.py EARLIER.h5 LATER.h5")
    main(sys.argv[1], sys.argv[2])
