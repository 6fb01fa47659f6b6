#!/usr/bin/env bash
# The documented h5py snippet (docs/read_roadmap.py) reads a roadmap written by bolt, and what
# it reads agrees with `bolt info`.
set -eu
BOLT="$1"
SRC="$2"
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
PY=/usr/bin/python3  # Debian's python3-h5py is installed for the system interpreter
"$BOLT" build "$SRC/jobs/default.yaml" --out "$T/r.h5" > /dev/null
"$BOLT" info "$T/r.h5" --json > "$T/info.json"
"$PY" "$SRC/docs/read_roadmap.py" "$T/r.h5" > "$T/out.txt"
cat "$T/out.txt"
"$PY" - "$T/r.h5" "$T/info.json" "$SRC/docs" <<'PYEOF'
import json, sys
sys.path.insert(0, sys.argv[3])
from read_roadmap import read_roadmap
v, e, w, t, names, attrs = read_roadmap(sys.argv[1])
info = json.load(open(sys.argv[2]))
assert v.shape == (info["vertices"], 2), v.shape
assert e.shape == (info["edges"], 2), e.shape
assert (e[:, 0] < e[:, 1]).all()
assert len(set(map(tuple, e.tolist()))) == len(e)
import numpy as np
l1 = np.abs(v[e[:, 0].astype(np.int64)] - v[e[:, 1].astype(np.int64)]).sum(axis=1)
assert np.allclose(l1, w, rtol=0, atol=1e-12)
assert names[0] == "lattice" and int(attrs["format_version"]) == 1
print("h5py: 1 passed, 0 failed")
PYEOF
