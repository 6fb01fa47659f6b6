#!/usr/bin/env bash
# End to end: `bolt export` in every format. GraphML is read back with networkx and CSV with
# Python's csv module, and both are compared with the HDF5 file read by h5py: same vertex and
# edge counts, the very same coordinates and weights (exact float equality), same types. Bad
# input exits 2 with one line naming the file and the field, and leaves no output (nor temp file).
set -u
BOLT="$1"
source "$(dirname "$0")/lib.sh"
SRC="$2"
PY=/usr/bin/python3  # Debian's python3-h5py and python3-networkx are for the system interpreter
T=$(mktemp -d)
trap 'chmod -R u+w "$T"; rm -rf "$T"' EXIT
# expect_bad DESCRIPTION FIELD-SUBSTRING CMD... (the command writes into $OUT, which must stay
# as it was: empty, or holding only the folders a test put there)
expect_bad() {
    local what=$1 needle=$2
    shift 2
    local err rc
    err=$("$@" 2>&1 >/dev/null)
    rc=$?
    if [ $rc -ne 2 ]; then bad "$what: exit $rc, expected 2 ($err)"; return; fi
    if [ "$(printf '%s\n' "$err" | wc -l)" -ne 1 ]; then bad "$what: error is not one line: $err"; return; fi
    case "$err" in *"$needle"*) ;; *) bad "$what: error does not name '$needle': $err"; return ;; esac
    if [ -n "$(find "$OUT" -type f)" ]; then bad "$what: left $(find "$OUT" -type f) behind"; return; fi
    ok
}

"$BOLT" build "$SRC/jobs/default.yaml" --out "$T/r.h5" > /dev/null || bad "build failed"
"$BOLT" export "$T/r.h5" --format graphml --out "$T/r.graphml" > "$T/g.txt" && ok || bad "graphml export failed"
grep -q "wrote $T/r.graphml" "$T/g.txt" && ok || bad "graphml export summary"
"$BOLT" export "$T/r.h5" --format csv --out "$T/r" > /dev/null && ok || bad "csv export failed"
"$BOLT" export "$T/r.h5" --format ompl --out "$T/r.ompl" > /dev/null && ok || bad "ompl export failed"
# OMPL's PlannerDataStorage writes a Boost binary archive; loading it into PRM/LazyPRM is the
# C++ test tests/unit/omplbridge/test_planner_data_file.cpp.
grep -aq "serialization::archive" "$T/r.ompl" && ok || bad "ompl file is not a Boost archive"
ls -a "$T" | grep -q '\.tmp\.' && bad "temp file left behind" || ok

"$PY" - "$T/r.h5" "$T/r.graphml" "$T/r.vertices.csv" "$T/r.edges.csv" <<'PYEOF' && ok || bad "exports differ from the HDF5 file"
import csv, sys
import h5py, networkx as nx, numpy as np
h5, graphml, vcsv, ecsv = sys.argv[1:]
with h5py.File(h5, "r") as f:
    r = f["/roadmap"]
    V = r["vertices"][()]
    E = r["edges"][()].astype(np.int64)
    W = r["edge_weights"][()]
    types = r["vertex_types"][()]
    type_names = r.attrs["vertex_type_names"].decode().split(",")
    cols = [n.decode() for n in r["joint_names"][()]]
    lower, upper = r["lower"][()], r["upper"][()]
    content_hash = r.attrs["content_hash"].decode()
n, d = V.shape
assert len(E) > 0 and n > 0

G = nx.read_graphml(graphml, node_type=int)
assert not G.is_directed()
assert G.number_of_nodes() == n, (G.number_of_nodes(), n)
assert G.number_of_edges() == len(E), (G.number_of_edges(), len(E))
assert G.graph["dimension"] == d and G.graph["content_hash"] == content_hash, G.graph
assert [float(x) for x in G.graph["lower"].split()] == lower.tolist()
assert [float(x) for x in G.graph["upper"].split()] == upper.tolist()
for v, data in G.nodes(data=True):
    assert [data[c] for c in cols] == V[v].tolist(), (v, data, V[v])  # exact, not approximate
    assert data["type"] == type_names[types[v]], (v, data)
for (u, v), w in zip(E, W):
    assert G.has_edge(u, v), (u, v)
    assert G.edges[u, v]["weight"] == w, (u, v, G.edges[u, v]["weight"], w)
# the weights are the L1 lengths of the edges, as in the HDF5 file
assert all(G.edges[u, v]["weight"] == W[i] for i, (u, v) in enumerate(E))
# a shortest path over the exported graph uses the real weights
s, t = int(E[0][0]), int(E[-1][1])
if nx.has_path(G, s, t):
    assert nx.shortest_path_length(G, s, t, weight="weight") >= abs(V[s] - V[t]).sum() - 1e-9

with open(vcsv, newline="") as f:
    rows = list(csv.reader(f))
assert rows[0] == ["id", "type"] + cols, rows[0]
assert len(rows) == n + 1
for i, row in enumerate(rows[1:]):
    assert int(row[0]) == i and row[1] == type_names[types[i]]
    assert [float(x) for x in row[2:]] == V[i].tolist(), (i, row)
with open(ecsv, newline="") as f:
    rows = list(csv.reader(f))
assert rows[0] == ["u", "v", "weight"] and len(rows) == len(E) + 1
for row, (u, v), w in zip(rows[1:], E, W):
    assert (int(row[0]), int(row[1])) == (u, v) and float(row[2]) == w, (row, u, v, w)
print(f"networkx/csv: {n} vertices, {len(E)} edges, all exact")
PYEOF

# bad input: no output, one line naming the file and the field, exit 2
OUT="$T/o"
mkdir -p "$OUT"
expect_bad "missing roadmap" "nope.h5" "$BOLT" export "$T/nope.h5" --format graphml --out "$T/o/x.graphml"
printf 'not hdf5' > "$T/junk.h5"
expect_bad "corrupt roadmap" "junk.h5: file" "$BOLT" export "$T/junk.h5" --format ompl --out "$T/o/x.ompl"
head -c 3000 "$T/r.h5" > "$T/trunc.h5"
expect_bad "truncated roadmap" "trunc.h5" "$BOLT" export "$T/trunc.h5" --format csv --out "$T/o/x"
"$PY" - "$T/r.h5" "$T/flip.h5" <<'PYEOF'
import shutil, sys, h5py
shutil.copy(sys.argv[1], sys.argv[2])
with h5py.File(sys.argv[2], "r+") as f:
    f["/roadmap/vertices"][0, 0] += 1.0  # edited data: the content hash no longer matches
PYEOF
expect_bad "edited roadmap" "file_guard" "$BOLT" export "$T/flip.h5" --format graphml --out "$T/o/x.graphml"
"$PY" "$SRC/tools/h5seal.py" "$T/flip.h5"  # sealed by hand (trusted): the content hash inside still finds it
expect_bad "edited and sealed roadmap" "content_hash" "$BOLT" export "$T/flip.h5" --format graphml --out "$T/o/x.graphml"
expect_bad "unknown format" "--format" "$BOLT" export "$T/r.h5" --format xml --out "$T/o/x.xml"
expect_bad "output folder missing" "--out" "$BOLT" export "$T/r.h5" --format ompl --out "$T/o/no/such/x.ompl"
expect_bad "output is a folder" "--out" "$BOLT" export "$T/r.h5" --format graphml --out "$T/o"
mkdir -p "$T/o/e.edges.csv"
expect_bad "csv edges target is a folder" "e.edges.csv" "$BOLT" export "$T/r.h5" --format csv --out "$T/o/e"
rmdir "$T/o/e.edges.csv"
expect_bad "missing --out" "--out" "$BOLT" export "$T/r.h5" --format ompl
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders
    mkdir -p "$T/o/ro" && chmod a-w "$T/o/ro"
    err=$("$BOLT" export "$T/r.h5" --format graphml --out "$T/o/ro/x.graphml" 2>&1 >/dev/null)
    [ $? -eq 2 ] && [ -z "$(ls -A "$T/o/ro")" ] && case "$err" in *"not writable"*) true ;; *) false ;; esac && ok ||
        bad "read-only folder: $err"
    chmod u+w "$T/o/ro" && rmdir "$T/o/ro"
fi
# a failed export keeps the previous output
cp "$T/r.graphml" "$T/keep.graphml"
"$BOLT" export "$T/junk.h5" --format graphml --out "$T/keep.graphml" 2> /dev/null
cmp -s "$T/r.graphml" "$T/keep.graphml" && ok || bad "failed export changed the old output"

finish export
