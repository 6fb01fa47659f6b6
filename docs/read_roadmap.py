#!/usr/bin/env python3
"""Read a Bolt roadmap with h5py (Debian: python3-h5py). Layout: docs/FORMAT.md.

Usage: python3 docs/read_roadmap.py ROADMAP.h5
"""
import sys

import h5py
import numpy as np


def read_roadmap(path):
    with h5py.File(path, "r") as f:
        g = f["roadmap"]
        vertices = g["vertices"][...]          # float64 [N, d]
        edges = g["edges"][...]                # uint64 [E, 2], 0-based, u < v, each edge once
        weights = g["edge_weights"][...]       # float64 [E], L1 lengths
        types = g["vertex_types"][...]         # uint8 [N]
        names = g.attrs["vertex_type_names"]
        if isinstance(names, bytes):
            names = names.decode()
        attrs = {k: g.attrs[k] for k in g.attrs}
    return vertices, edges, weights, types, names.split(","), attrs


if __name__ == "__main__":
    v, e, w, t, names, attrs = read_roadmap(sys.argv[1])
    print(f"{v.shape[0]} vertices in {v.shape[1]}-D, {e.shape[0]} edges, Delta {attrs['delta']:.3f}, t {attrs['stretch']:.3f}")
    for i, n in enumerate(names):
        print(f"  {n}: {int(np.sum(t == i))}")
    l1 = np.abs(v[e[:, 0].astype(np.int64)] - v[e[:, 1].astype(np.int64)]).sum(axis=1)
    print(f"  max |weight - L1 length| = {np.max(np.abs(l1 - w)) if len(w) else 0.0:.3g}")
